// The fluid-step policy (fluid_step_policy.hpp, docs/coupling.md "The fluid-step policy"): the chain of fluid
// solves it makes, walked from t = 0 as the coupler walks it. Asserted: inside each pulse window every fluid step
// spans every_in_pulse DEM steps; every window start, window end and output frame is a solve step (no fluid step
// straddles one), so each is an exact sum of DEM steps; no step grows by more than 2× (zero-stability of
// variable-step BDF2 needs r < 1 + √2); between pulses the span reaches `every`; the chain depends on nothing but
// the last solve and its span (a restart recomputes it).
#include "cosim/coupler/fluid_step_policy.hpp"
#include "cosim/scenario/loader.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>
#include <vector>

namespace cosim::coupler {
namespace {

// dt = 1e-5 s; pulses of 1 ms every 20 ms from 5 ms (3 of them); frames every 2.5 ms.
const std::string kScenario = R"(time: {end: 0.07, dt: 1.0e-5}
box: {width: 0.06, height: 0.2}
material: {density: 5000, young: 1.0e6}
tapping: {walls: bottom, amplitude: 0.5, duration: 1.0e-3, period: 0.02, start: 0.005, count: 3}
output: {interval: 2.5e-3}
particles:
  list:
    - {vertices: [[-0.001, -0.001], [0.001, -0.001], [0.001, 0.001], [-0.001, 0.001]], position: [0.03, 0.01]}
)";
constexpr double kDt = 1e-5;

scenario::Scenario scenario_with(const std::string& coupling) {
  return scenario::parse_scenario(kScenario + coupling, "policy.yaml");
}

/// The solve steps from 0 up to (and including the first past) `last`, and each step's span.
std::vector<std::uint64_t> chain(const FluidStepPolicy& policy, std::uint64_t last) {
  std::vector<std::uint64_t> solves{0};
  std::uint64_t span = policy.first_span();
  while (solves.back() <= last) {
    span = policy.span_after(solves.back(), span);
    solves.push_back(solves.back() + span);
  }
  return solves;
}

TEST(FluidStepPolicy, WindowsAtInPulseStepsRampsAtMostTwofoldAndNoStepStraddlesAnEdge) {
  const auto s = scenario_with("coupling: {every: 12, every_in_pulse: 1, pulse_lead: 1.0e-4, pulse_tail: 1.0e-3}\n");
  const FluidStepPolicy policy(s, kDt);
  const auto solves = chain(policy, 7000);
  const std::set<std::uint64_t> at(solves.begin(), solves.end());

  // Windows: [t_i − lead, t_i + duration + tail) in DEM steps, t_i = 5, 25, 45 ms.
  const std::vector<std::pair<std::uint64_t, std::uint64_t>> windows = {{490, 700}, {2490, 2700}, {4490, 4700}};
  for (std::size_t i = 0; i < windows.size(); ++i) {
    const auto [begin, end] = windows[i];
    const auto w = policy.window_at_or_after(begin);
    ASSERT_TRUE(w);
    EXPECT_EQ(w->begin, begin);
    EXPECT_EQ(w->end, end);
    EXPECT_EQ(policy.window_at_or_after(end - 1)->begin, begin);  // the window containing a step
    for (std::uint64_t n = begin; n <= end; ++n) EXPECT_TRUE(at.count(n)) << "no solve at step " << n;
    // Exact times: the window edges are these sums of DEM steps, to round-off of the pulse times.
    const double pulse = 0.005 + 0.02 * static_cast<double>(i);
    EXPECT_NEAR(static_cast<double>(begin) * kDt, pulse - 1e-4, 1e-12);
    EXPECT_NEAR(static_cast<double>(end) * kDt, pulse + 1e-3 + 1e-3, 1e-12);
  }
  EXPECT_FALSE(policy.window_at_or_after(4700));  // count: 3
  // Output frames at multiples of 2.5 ms (250 steps) are solve steps.
  for (std::uint64_t f = 0; f <= 7000; f += 250) EXPECT_TRUE(at.count(f)) << "frame step " << f;

  std::uint64_t longest = 0;
  for (std::size_t j = 1; j + 1 < solves.size(); ++j) {
    const std::uint64_t before = solves[j] - solves[j - 1], after = solves[j + 1] - solves[j];
    EXPECT_LE(after, FluidStepPolicy::kMaxStepRatio * before) << "step ratio > 2 at the solve at step " << solves[j];
    EXPECT_LE(after, 12u);
    longest = std::max(longest, after);
    // After the first ramp, between frames 750 and 2250 (250 = 21 spans, 11 or 12 steps each): every 12, split.
    if (solves[j] >= 750 && solves[j] < 2250) {
      EXPECT_TRUE(after == 11 || after == 12) << after << " at " << solves[j];
    }
  }
  // The ramp out of the first window: 1, then 2, 4 (then cut at the frame step 750).
  EXPECT_TRUE(at.count(700) && at.count(702) && at.count(706)) << "ramp 1 -> 2 -> 4 after the window";
  EXPECT_FALSE(at.count(701));
  EXPECT_EQ(longest, 12u);
}

TEST(FluidStepPolicy, TheChainIsAFunctionOfTheLastSolveAndItsSpanOnly) {
  const auto s = scenario_with("coupling: {every: 10, every_in_pulse: 2, pulse_tail: 5.0e-4}\n");
  const FluidStepPolicy policy(s, kDt), again(s, kDt);
  const auto solves = chain(policy, 5000);
  for (std::size_t j = 1; j + 1 < solves.size(); ++j)
    EXPECT_EQ(again.span_after(solves[j], solves[j] - solves[j - 1]), solves[j + 1] - solves[j]);
  // Inside a window (5 ms .. 6.5 ms, no lead) the span is every_in_pulse.
  for (std::size_t j = 0; j + 1 < solves.size(); ++j)
    if (solves[j] >= 500 && solves[j] < 650) { EXPECT_EQ(solves[j + 1] - solves[j], 2u) << "at " << solves[j]; }
}

TEST(FluidStepPolicy, WithoutTappingOrWithEqualStepsEverySpanIsEveryButAtFrames) {
  for (const std::string extra : {"", "every_in_pulse: 8, "}) {
    auto s = scenario_with("coupling: {" + extra + "every: 8}\n");
    if (extra.empty()) s.tapping.reset();
    const FluidStepPolicy policy(s, kDt);
    EXPECT_FALSE(policy.window_at_or_after(0));
    const auto solves = chain(policy, 2000);
    // Frames every 250 steps: 250 = 32 spans of 7 or 8 (6·7 + 26·8), and every frame is a solve.
    const std::set<std::uint64_t> at(solves.begin(), solves.end());
    for (std::uint64_t f = 0; f <= 2000; f += 250) EXPECT_TRUE(at.count(f));
    for (std::size_t j = 0; j + 1 < solves.size(); ++j) {
      EXPECT_LE(solves[j + 1] - solves[j], 8u) << "at " << solves[j];
      EXPECT_GE(solves[j + 1] - solves[j], 7u) << "at " << solves[j];
    }
  }
}

}  // namespace
}  // namespace cosim::coupler
