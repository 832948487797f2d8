#include "cosim/coupler/fluid_energy_ledger.hpp"

namespace cosim::coupler {

FluidEnergyLedger after_fluid_solve(const std::optional<FluidEnergyLedger>& ledger, double time,
                                    const wire::FluidEnergy& energy) {
  FluidEnergyLedger next;
  if (ledger) {
    next = *ledger;
    const double half = 0.5 * (time - ledger->time);
    next.dissipation += half * (ledger->dissipation_rate + energy.dissipation_rate);
    next.gravity_work += half * (ledger->gravity_power + energy.gravity_power);
  }
  next.kinetic = energy.kinetic;
  next.time = time;
  next.dissipation_rate = energy.dissipation_rate;
  next.gravity_power = energy.gravity_power;
  return next;
}

FluidEnergyLedger carried_to(const FluidEnergyLedger& ledger, double time) {
  FluidEnergyLedger next = ledger;
  const double span = time - ledger.time;
  next.dissipation += span * ledger.dissipation_rate;
  next.gravity_work += span * ledger.gravity_power;
  next.time = time;
  return next;
}

}  // namespace cosim::coupler
