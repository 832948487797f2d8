// output::in_output_window: the dense-output window and its repeats (output.window, output.window_period).
#include "cosim/output/output_window.hpp"

#include <gtest/gtest.h>

namespace cosim::output {
namespace {

TEST(OutputWindow, OnceWithoutAPeriod) {
  EXPECT_FALSE(in_output_window(0.0999, 0.1, 0.2, 0.0, 0.0));
  EXPECT_TRUE(in_output_window(0.1, 0.1, 0.2, 0.0, 0.0));
  EXPECT_TRUE(in_output_window(0.2, 0.1, 0.2, 0.0, 0.0));
  EXPECT_FALSE(in_output_window(0.2001, 0.1, 0.2, 0.0, 0.0));
  EXPECT_FALSE(in_output_window(1.15, 0.1, 0.2, 0.0, 0.0));  // no repeat
}

TEST(OutputWindow, RepeatsEveryPeriod) {
  // [0.1, 0.2] every 1.0 s: [1.1, 1.2], [2.1, 2.2], ...; nothing in between, nothing before the first.
  for (const double t : {0.1, 0.15, 0.2, 1.1, 1.15, 1.2, 7.1, 7.2}) EXPECT_TRUE(in_output_window(t, 0.1, 0.2, 1.0, 0.0)) << t;
  for (const double t : {0.0, 0.05, 0.25, 1.0, 1.25, 6.9}) EXPECT_FALSE(in_output_window(t, 0.1, 0.2, 1.0, 0.0)) << t;
}

TEST(OutputWindow, TheToleranceWidensEveryRepeatOnBothSides) {
  // A DEM time accumulated in steps lands within round-off of an edge: half a step either side counts.
  const double half_step = 5e-6;
  EXPECT_TRUE(in_output_window(2.008 - 4e-6, 0.008, 0.03, 0.4, half_step));   // just before the 6th repeat
  EXPECT_TRUE(in_output_window(2.03 + 4e-6, 0.008, 0.03, 0.4, half_step));    // just after it
  EXPECT_FALSE(in_output_window(2.008 - 6e-6, 0.008, 0.03, 0.4, half_step));
  EXPECT_FALSE(in_output_window(2.03 + 6e-6, 0.008, 0.03, 0.4, half_step));
  EXPECT_TRUE(in_output_window(0.008 - 4e-6, 0.008, 0.03, 0.4, half_step));   // the first, from below
}

TEST(OutputWindow, ManyRepeatsStayOnTheirEdges) {
  // Repeat k of [0.008, 0.03] every 0.4 s for k up to 10^4 (4,000 s of tapping): edges k·0.4 + 0.008 and + 0.03.
  for (int k = 0; k <= 10000; k += 997) {
    const double t0 = 0.008 + 0.4 * k, t1 = 0.03 + 0.4 * k;
    EXPECT_TRUE(in_output_window(t0, 0.008, 0.03, 0.4, 1e-9)) << k;
    EXPECT_TRUE(in_output_window(t1, 0.008, 0.03, 0.4, 1e-9)) << k;
    EXPECT_FALSE(in_output_window(t0 - 1e-6, 0.008, 0.03, 0.4, 1e-9)) << k;
    EXPECT_FALSE(in_output_window(t1 + 1e-6, 0.008, 0.03, 0.4, 1e-9)) << k;
  }
}

}  // namespace
}  // namespace cosim::output
