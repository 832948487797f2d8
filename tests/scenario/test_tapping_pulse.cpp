// The tapping pulse law (paper Sec. 6) at times where its value is known in closed form.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "cosim/scenario/tapping_pulse.hpp"

namespace cosim::scenario {
namespace {

Tapping two_pulses(PulseShape shape) {
  Tapping t;
  t.amplitude = 0.2;
  t.duration = 1.0e-3;
  t.period = 0.4;
  t.start = 0.1;
  t.count = 2;
  t.shape = shape;
  return t;
}

TEST(TappingPulse, HalfSineTrain) {
  const Tapping t = two_pulses(PulseShape::half_sine);
  EXPECT_EQ(pulse_velocity(t, 0.05), 0.0);                                          // before the first pulse
  EXPECT_NEAR(pulse_velocity(t, 0.1 + 0.5e-3), 0.2, 1e-12);                         // peak at mid-pulse
  EXPECT_NEAR(pulse_velocity(t, 0.1 + 0.25e-3), 0.2 * std::sin(std::numbers::pi / 4), 1e-12);
  EXPECT_EQ(pulse_velocity(t, 0.1 + 2e-3), 0.0);                                    // between pulses
  EXPECT_NEAR(pulse_velocity(t, 0.5 + 0.5e-3), 0.2, 1e-12);                         // second pulse
  EXPECT_EQ(pulse_velocity(t, 0.9 + 0.5e-3), 0.0);                                  // count = 2: no third
}

TEST(TappingPulse, RectangleAndUnlimitedCount) {
  Tapping t = two_pulses(PulseShape::rectangle);
  t.count.reset();
  EXPECT_EQ(pulse_velocity(t, 0.1 + 0.9e-3), 0.2);
  EXPECT_EQ(pulse_velocity(t, 0.1 + 1.0e-3), 0.0);                                  // the end is open
  EXPECT_EQ(pulse_velocity(t, 40.1 + 0.5e-3), 0.2);                                 // the 101st pulse
}

}  // namespace
}  // namespace cosim::scenario
