#include "cosim/coupler/fluid_step_policy.hpp"

#include <algorithm>
#include <cmath>

namespace cosim::coupler {
namespace {

/// A time as a DEM step index, rounded down/up; a time within 1e-9 steps of a step counts as that step (so
/// window edges that are sums of DEM steps in exact arithmetic land on them despite round-off).
std::uint64_t step_floor(double t, double dt) {
  return t <= 0.0 ? 0 : static_cast<std::uint64_t>(std::floor(t / dt + 1e-9));
}
std::uint64_t step_ceil(double t, double dt) {
  return t <= 0.0 ? 0 : static_cast<std::uint64_t>(std::ceil(t / dt - 1e-9));
}

}  // namespace

FluidStepPolicy::FluidStepPolicy(const scenario::Scenario& scenario, double dt)
    : dt_(dt),
      every_(static_cast<std::uint64_t>(scenario.coupling.every)),
      every_in_pulse_(static_cast<std::uint64_t>(scenario.coupling.every_in_pulse)),
      pulse_lead_(scenario.coupling.pulse_lead),
      pulse_tail_(scenario.coupling.pulse_tail),
      frame_interval_(scenario.output.interval),
      load_tolerance_(scenario.coupling.load_tolerance) {
  if (scenario.tapping && every_in_pulse_ < every_) tapping_ = scenario.tapping;
}

std::optional<StepWindow> FluidStepPolicy::window_at_or_after(std::uint64_t n) const {
  if (!tapping_) return std::nullopt;
  const auto& tap = *tapping_;
  const auto window = [&](std::int64_t i) {
    const double pulse_start = tap.start + static_cast<double>(i) * tap.period;
    return StepWindow{step_floor(pulse_start - pulse_lead_, dt_),
                      step_ceil(pulse_start + tap.duration + pulse_tail_, dt_)};
  };
  // Pulse i's window ends at t_i + duration + tail: the first with end > t_n is at or after this estimate.
  const double t = static_cast<double>(n) * dt_;
  std::int64_t i = std::max<std::int64_t>(
      0, static_cast<std::int64_t>(std::floor((t - tap.start - tap.duration - pulse_tail_) / tap.period)) - 1);
  for (;; ++i) {
    if (tap.count && i >= *tap.count) return std::nullopt;
    const auto w = window(i);
    if (w.end > n) return w;
  }
}

std::optional<std::uint64_t> FluidStepPolicy::next_edge(std::uint64_t n) const {
  std::optional<std::uint64_t> edge;
  const auto take = [&](std::uint64_t e) {
    if (e > n && (!edge || e < *edge)) edge = e;
  };
  if (const auto w = window_at_or_after(n)) take(w->begin > n ? w->begin : w->end);
  // Output frames: the state within half a step of each multiple of output.interval (run_recorder.cpp).
  const auto m0 = static_cast<std::uint64_t>(std::floor(static_cast<double>(n) * dt_ / frame_interval_));
  for (std::uint64_t m = m0; m <= m0 + 2; ++m)
    take(static_cast<std::uint64_t>(std::llround(static_cast<double>(m) * frame_interval_ / dt_)));
  return edge;
}

std::uint64_t FluidStepPolicy::rung_at_or_below(std::uint64_t span) const {
  if (span >= every_) return every_;
  std::uint64_t rung = every_in_pulse_;
  while (2 * rung <= span && 2 * rung < every_) rung *= 2;
  return rung;
}

std::uint64_t FluidStepPolicy::rung_at_or_above(std::uint64_t span) const {
  const std::uint64_t below = rung_at_or_below(span);
  return below >= span ? below : rung_above(below);
}

std::uint64_t FluidStepPolicy::rung_above(std::uint64_t rung) const { return std::min(every_, 2 * rung); }

std::uint64_t FluidStepPolicy::controlled_span(std::uint64_t previous_span, std::optional<double> load_change) const {
  if (previous_span == 0 || !load_change) return every_in_pulse_;  // the impulsive start: unknown error
  const double e = *load_change;
  const auto predicted = [&](std::uint64_t span) {  // held loads: the error grows linearly with the span
    return e * static_cast<double>(span) / static_cast<double>(previous_span);
  };
  const std::uint64_t base = rung_at_or_above(previous_span);
  if (predicted(base) > load_tolerance_) {  // shrink to the largest rung within ε
    std::uint64_t rung = base;
    while (rung > every_in_pulse_ && predicted(rung) > load_tolerance_) rung = rung_at_or_below(rung - 1);
    return rung;
  }
  const std::uint64_t up = rung_above(base);
  return up > base && predicted(up) <= kGrowthMargin * load_tolerance_ ? up : base;
}

std::uint64_t FluidStepPolicy::span_after(std::uint64_t n, std::uint64_t previous_span,
                                          std::optional<double> load_change) const {
  std::uint64_t cap = every_;
  bool in_window = false;
  if (const auto w = window_at_or_after(n)) {
    if (w->begin <= n) {
      cap = every_in_pulse_;
      in_window = true;
    } else {
      // Ramp down: the largest k_in·2^m <= (e + k_in)/2, so that halving spans still fit before the window.
      const std::uint64_t e = w->begin - n;
      std::uint64_t down = every_in_pulse_;
      while (4 * down <= e + every_in_pulse_) down *= 2;
      cap = std::min(cap, down);
    }
  }
  if (controlled() && !in_window) cap = std::min(cap, controlled_span(previous_span, load_change));
  if (previous_span > 0) cap = std::min(cap, kMaxStepRatio * previous_span);  // ramp up: ratio <= 2
  cap = std::max<std::uint64_t>(cap, 1);
  if (const auto edge = next_edge(n)) {
    const std::uint64_t d = *edge - n;                // > 0
    const std::uint64_t pieces = (d + cap - 1) / cap;  // the fewest spans <= cap that tile d
    return d / pieces;  // so the spans to the edge are floor(d/pieces) then ceil(d/pieces): they differ by <= 1
  }
  return cap;
}

}  // namespace cosim::coupler
