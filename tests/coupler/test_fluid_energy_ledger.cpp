// The coupler's fluid energy ledger: the trapezoid rule over the solves, exact for rates linear in time.
#include "cosim/coupler/fluid_energy_ledger.hpp"

#include <gtest/gtest.h>

namespace cosim::coupler {
namespace {

TEST(FluidEnergyLedger, IntegratesRatesLinearInTimeExactlyOverUnequalSpans) {
  // dissipation rate 2 + 3t W/m, gravity power −1 + 0.5t W/m, from t = 0.1 s; kinetic energy as sent.
  std::optional<FluidEnergyLedger> ledger = FluidEnergyLedger{0.0, 0.0, 0.0, 0.1, 2.3, -0.95};
  for (const double t : {0.15, 0.35, 0.4, 0.9})
    ledger = after_fluid_solve(ledger, t, wire::FluidEnergy{t * t, 2 + 3 * t, -1 + 0.5 * t});
  // ∫₀.₁⁰.⁹ (2 + 3t) dt = 1.6 + 1.5(0.81 − 0.01) = 2.8; ∫ (−1 + 0.5t) dt = −0.8 + 0.25·0.8 = −0.6.
  EXPECT_NEAR(ledger->dissipation, 2.8, 1e-14);
  EXPECT_NEAR(ledger->gravity_work, -0.6, 1e-14);
  EXPECT_DOUBLE_EQ(ledger->kinetic, 0.9 * 0.9);
  EXPECT_EQ(ledger->time, 0.9);
}

TEST(FluidEnergyLedger, TheFirstSolveAccumulatesNothing) {
  const FluidEnergyLedger first = after_fluid_solve(std::nullopt, 0.5, wire::FluidEnergy{1.0, 2.0, 3.0});
  EXPECT_EQ(first.dissipation, 0.0);
  EXPECT_EQ(first.gravity_work, 0.0);
  EXPECT_EQ(first.kinetic, 1.0);
  EXPECT_EQ(first.dissipation_rate, 2.0);
}

TEST(FluidEnergyLedger, IsCarriedToALaterTimeAtTheLastSolvesRates) {
  const FluidEnergyLedger l = carried_to(FluidEnergyLedger{1.0, 2.0, -3.0, 0.5, 4.0, -0.5}, 0.75);
  EXPECT_EQ(l.dissipation, 2.0 + 0.25 * 4.0);
  EXPECT_EQ(l.gravity_work, -3.0 - 0.25 * 0.5);
  EXPECT_EQ(l.kinetic, 1.0);
  EXPECT_EQ(l.time, 0.75);
}

}  // namespace
}  // namespace cosim::coupler
