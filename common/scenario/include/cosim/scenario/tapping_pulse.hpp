#pragma once
// The tapping pulse train of a scenario's `tapping` section (paper Sec. 6): the walls keep their position, only
// their (dummy) surface velocity is set. One law for every solver, so dry, fluid-only and coupled runs tap alike.

#include "cosim/scenario/scenario.hpp"

namespace cosim::scenario {

/// Vertical (+y) wall velocity at time t, m/s: with τ the time since the start of the current pulse,
/// amplitude·sin(π τ / duration) (half-sine) or amplitude (rectangle) while τ < duration, else 0.
/// Pulses start at start + k·period for k = 0, 1, ... (k < count when count is given); none before start.
double pulse_velocity(const Tapping& tapping, double t);

}  // namespace cosim::scenario
