// The fluid's cumulative energy terms in a coupled run (docs/output.md "The energy budget"), J/m: the trapezoid rule
// over the accepted fluid solves of the instantaneous integrals each fluid reply carries (cosim.proto FluidEnergy).
// A plain value: part of the coupler's state and of its checkpoint.
#pragma once

#include "cosim/wire/messages.hpp"

#include <optional>

namespace cosim::coupler {

struct FluidEnergyLedger {
  double kinetic = 0.0;            ///< ∫ ½ρ|u|² at the last solve, J/m
  double dissipation = 0.0;        ///< cumulative ∫∫ 2μ D:D, J/m
  double gravity_work = 0.0;       ///< cumulative ∫∫ ρ g·u, J/m
  double time = 0.0;               ///< of the last solve, s
  double dissipation_rate = 0.0;   ///< at the last solve, W/m
  double gravity_power = 0.0;      ///< at the last solve, W/m
  friend bool operator==(const FluidEnergyLedger&, const FluidEnergyLedger&) = default;
};

/// The ledger after an accepted fluid solve at `time` with the integrals `energy`; `ledger` empty: the first solve
/// (nothing accumulated yet). The rates are integrated by the trapezoid rule between consecutive solves.
/// @post the result's time == time.
FluidEnergyLedger after_fluid_solve(const std::optional<FluidEnergyLedger>& ledger, double time,
                                    const wire::FluidEnergy& energy);

/// The ledger carried on from its last solve to `time` (a state between solves: the DEM runs ahead of the fluid by
/// up to one fluid span) at the last solve's rates; the kinetic energy stays the last solve's. Without it the
/// cumulative terms would lag the DEM's by a span, a first-order error in dt; with it the error is the rectangle
/// rule's over less than one span, O(span²), and is not carried into the next solve's values.
/// @pre time >= ledger.time
FluidEnergyLedger carried_to(const FluidEnergyLedger& ledger, double time);

}  // namespace cosim::coupler
