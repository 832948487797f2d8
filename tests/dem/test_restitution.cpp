// A square dropped flat onto the floor (no gravity, no friction): a face contact is a linear spring–dashpot,
// k = Y·a/l and c = γ·sqrt(Y·m)·a/l with l = a/2 (wall, eqs. (1)–(2)), so ζ = c/(2·sqrt(k·m)) = (γ/2)·sqrt(a/l).
// Because the total normal force is clamped at zero (no attraction, Sec. 2), the particle leaves when
// k·δ + c·δ' = 0, before δ = 0; the closed form for this case (Schwager & Pöschel, Granular Matter 2007):
//   ω = ω0·sqrt(1 − ζ²), β = ζ·ω0, ω·t_c = π − atan(2βω/(ω² − β²)),
//   e = e^{−β·t_c}·(β/ω·sin ω·t_c − cos ω·t_c)   (for ζ < 1/√2).
#include "support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace cosim::dem {
namespace {

double restitution_closed_form(double zeta, double omega0) {
  const double beta = zeta * omega0, omega = omega0 * std::sqrt(1 - zeta * zeta);
  const double tc = (std::numbers::pi - std::atan(2 * beta * omega / (omega * omega - beta * beta))) / omega;
  return std::exp(-beta * tc) * (beta / omega * std::sin(omega * tc) - std::cos(omega * tc));
}

double measured_restitution(double damping, double dt, AreaRate rate = AreaRate::analytic) {
  const double a = 0.01, v0 = 0.01;
  Material material = testing::frictionless(damping);
  material.area_rate = rate;
  Parameters params = testing::free_space(material, dt);
  params.box = {1.0, 1.0, false};
  Particle p = make_particle(testing::square(a), params.material.density, {0.5, a / 2 + 1e-7}, 0.0, {0.0, -v0});
  Simulation sim({p}, params);
  bool touched = false;
  for (int k = 0; k < 200000; ++k) {
    sim.step();
    if (sim.contact_count() > 0) touched = true;
    if (touched && sim.contact_count() == 0 && sim.particles()[0].velocity.y() > 0) break;
  }
  EXPECT_TRUE(touched);
  return sim.particles()[0].velocity.y() / v0;
}

TEST(Restitution, SquareOnFloorMatchesTheClampedSpringDashpot) {
  const double a = 0.01, m = 5000 * a * a, k = 1e6 * a / (a / 2);
  const double omega0 = std::sqrt(k / m);
  const double dt = 0.002 / omega0;  // 1,500 steps per contact
  for (const double gamma : {0.05, 0.2, 0.5, 0.9}) {
    const double zeta = gamma / 2 * std::sqrt(2.0);
    const double expected = restitution_closed_form(zeta, omega0);
    const double e = measured_restitution(gamma, dt);
    EXPECT_NEAR(e, expected, 0.01 * expected) << "gamma = " << gamma << ", zeta = " << zeta;
    const double e_backward = measured_restitution(gamma, dt, AreaRate::backward_difference);
    EXPECT_NEAR(e_backward, expected, 0.01 * expected) << "backward difference, gamma = " << gamma;
    std::printf("gamma %.2f zeta %.4f closed form %.5f analytic %.5f backward %.5f\n", gamma, zeta, expected, e, e_backward);
  }
}

TEST(Restitution, NoDampingIsElastic) {
  const double omega0 = std::sqrt(2e6 / 0.5);
  EXPECT_NEAR(measured_restitution(0.0, 0.002 / omega0), 1.0, 1e-4);
}

}  // namespace
}  // namespace cosim::dem
