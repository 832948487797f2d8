// Output cadence, the rule of `dem run`: the initial state, then the first state within half a step of or after
// each output time, and every state inside the window (widened by half a step).
#include "cosim/coupler/run_recorder.hpp"

#include <gtest/gtest.h>

namespace cosim::coupler {
namespace {

TEST(OutputSchedule, WritesTheFirstStateWithinHalfAStepOfOrAfterEachOutputTime) {
  scenario::Output o;
  o.interval = 1e-3;
  const double dt = 3e-4;
  OutputSchedule s(o, 0.0, dt);
  std::vector<int> written;
  for (int n = 0; n <= 20; ++n) {
    const double t = n * dt;
    if (s.due(t)) {
      written.push_back(n);
      s.written(t);
    }
  }
  // t = 0, then the first n with n·0.3 ms >= (1, 2, 3, 4, 5, 6 ms) - 0.15 ms: n = 3, 7, 10, 13, 17, 20.
  EXPECT_EQ(written, (std::vector<int>{0, 3, 7, 10, 13, 17, 20}));
}

TEST(OutputSchedule, WritesEveryStateInsideTheWindow) {
  scenario::Output o;
  o.interval = 1.0;
  o.window = scenario::TimeWindow{0.3, 0.5};
  OutputSchedule s(o, 0.0, 0.1);
  int count = 0;
  for (int n = 0; n <= 10; ++n) {
    const double t = 0.1 * n;
    if (s.due(t)) {
      ++count;
      s.written(t);
    }
  }
  // t = 0, 0.3, 0.4, 0.5 (the window), 1.0.
  EXPECT_EQ(count, 5);
}

TEST(OutputSchedule, WritesEveryStateInsideEachRepeatOfAPeriodicWindow) {
  // output.window_period: the window [0.2, 0.3] again every 1.0 s ([1.2, 1.3], [2.2, 2.3]); steps of 0.05 s.
  scenario::Output o;
  o.interval = 10.0;
  o.window = scenario::TimeWindow{0.2, 0.3, 1.0};
  const double dt = 0.05;
  OutputSchedule s(o, 0.0, dt);
  std::vector<int> written;
  for (int n = 0; n <= 50; ++n) {
    if (s.due(n * dt)) {
      written.push_back(n);
      s.written(n * dt);
    }
  }
  EXPECT_EQ(written, (std::vector<int>{0, 4, 5, 6, 24, 25, 26, 44, 45, 46}));
}

}  // namespace
}  // namespace cosim::coupler
