#include "cosim/scenario/tapping_pulse.hpp"

#include <cmath>
#include <numbers>

namespace cosim::scenario {

double pulse_velocity(const Tapping& tapping, double t) {
  const double since_start = t - tapping.start;
  if (since_start < 0.0) return 0.0;
  const double k = std::floor(since_start / tapping.period);
  if (tapping.count && k >= static_cast<double>(*tapping.count)) return 0.0;
  const double tau = since_start - k * tapping.period;
  if (tau >= tapping.duration) return 0.0;
  switch (tapping.shape) {
    case PulseShape::half_sine: return tapping.amplitude * std::sin(std::numbers::pi * tau / tapping.duration);
    case PulseShape::rectangle: return tapping.amplitude;
  }
  return 0.0;
}

}  // namespace cosim::scenario
