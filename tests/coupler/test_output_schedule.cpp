// Output cadence: the initial state, then the first state at or after every multiple of the interval, and every
// state inside the window.
#include "cosim/coupler/run_recorder.hpp"

#include <gtest/gtest.h>

namespace cosim::coupler {
namespace {

TEST(OutputSchedule, WritesTheFirstStateAtOrAfterEachMultipleOfTheInterval) {
  scenario::Output o;
  o.interval = 1e-3;
  OutputSchedule s(o);
  const double dt = 3e-4;
  std::vector<int> written;
  for (int n = 0; n <= 20; ++n) {
    const double t = n * dt;
    if (s.due(t)) {
      written.push_back(n);
      s.written(t);
    }
  }
  // t = 0, then the first n with n*0.3 ms >= 1, 2, 3, 4, 5, 6 ms: n = 4, 7, 10, 14, 17, 20.
  EXPECT_EQ(written, (std::vector<int>{0, 4, 7, 10, 14, 17, 20}));
}

TEST(OutputSchedule, WritesEveryStateInsideTheWindow) {
  scenario::Output o;
  o.interval = 1.0;
  o.window = scenario::TimeWindow{0.3, 0.5};
  OutputSchedule s(o);
  int count = 0;
  for (int n = 0; n <= 10; ++n) {
    const double t = 0.1 * n;
    if (s.due(t)) {
      ++count;
      s.written(t);
    }
  }
  // t = 0, 0.3, 0.4, 0.5 (the window, the 0.1 grid makes 0.3 = 0.30000000000000004 > 0.3), 1.0.
  EXPECT_EQ(count, 5);
}

}  // namespace
}  // namespace cosim::coupler
