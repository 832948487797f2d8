// The flow's energy integrals (flow_energy.hpp) against numbers known in advance:
//  - exact values on quadratic fields, which P2 represents exactly (Poiseuille; a rigid rotation has no
//    dissipation);
//  - steady Stokes flow past a core moving rigidly in a closed box: the dissipation ∫2μ D:D equals minus the
//    power of the fluid's load on the core, −(F·V + T ω). With the residual (reaction) loads this is the discrete
//    equation tested with the solution itself: uᵀK u = uᵀr, the pressure term uᵀC p vanishes with Cᵀu = 0 and
//    the walls at rest take no power; so it holds to the solver's tolerance;
//  - a flow decaying in a closed box at rest (BDF2, eq. (5)): KE(T) − KE(0) + ∫₀ᵀ ∫2μ D:D dt = 0, with the
//    dissipation integrated by the trapezoid rule over the steps. Both BDF2 and the trapezoid rule are second
//    order, so the budget's error falls at order 2 under dt refinement (checked on dt, dt/2, dt/4).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "cosim/fluid/flow_energy.hpp"
#include "cosim/fluid/navier_stokes_solver.hpp"
#include "cosim/fluid/project_divergence_free.hpp"
#include "cosim/fluid/structured_mesh.hpp"

namespace cosim::fluid {
namespace {

std::vector<Eigen::Vector2d> nodal(const TaylorHoodSpace& space, Eigen::Vector2d (*field)(const Eigen::Vector2d&)) {
  std::vector<Eigen::Vector2d> u;
  for (const auto& x : space.p2_nodes()) u.push_back(field(x));
  return u;
}

constexpr double kL = 0.02, kH = 0.01, kU = 0.03, kOmega = 4.0;
Eigen::Vector2d poiseuille(const Eigen::Vector2d& x) { return {kU * 4 * x.y() * (kH - x.y()) / (kH * kH), 0}; }
Eigen::Vector2d rotation(const Eigen::Vector2d& x) {
  return kOmega * Eigen::Vector2d(-(x.y() - kH / 2), x.x() - kL / 2);
}

TEST(FlowEnergy, IsExactOnQuadraticFields) {
  const TaylorHoodSpace space(structured_rectangle_mesh({0, 0}, {kL, kH}, 8, 4));
  const double rho = 1000, mu = 1e-3;
  const Eigen::Vector2d g(0.5, -9.81);
  const FlowEnergy p = flow_energy(space, nodal(space, poiseuille), rho, mu, g);
  // u = U 4y(H − y)/H²: per unit length ∫₀ᴴ u² dy = 8U²H/15, ∫₀ᴴ u'² dy = 16U²/(3H), ∫₀ᴴ u dy = 2UH/3;
  // 2μ D:D = μ u'² for a shear flow.
  EXPECT_NEAR(p.kinetic, 0.5 * rho * kL * 8 * kU * kU * kH / 15, 1e-13 * p.kinetic);
  EXPECT_NEAR(p.dissipation_rate, mu * kL * 16 * kU * kU / (3 * kH), 1e-13 * p.dissipation_rate);
  EXPECT_NEAR(p.gravity_power, rho * g.x() * kL * 2 * kU * kH / 3, 1e-13 * std::abs(p.gravity_power));

  const FlowEnergy r = flow_energy(space, nodal(space, rotation), rho, mu, g);
  // ∫ r² over the rectangle about its centre: L H (L² + H²)/12; no strain; ∫u = 0 about the centroid.
  const double scale = mu * kOmega * kOmega * kL * kH;
  EXPECT_NEAR(r.kinetic, 0.5 * rho * kOmega * kOmega * kL * kH * (kL * kL + kH * kH) / 12, 1e-13 * r.kinetic);
  EXPECT_LT(std::abs(r.dissipation_rate), 1e-13 * scale);
  EXPECT_LT(std::abs(r.gravity_power), 1e-13 * rho * g.norm() * kOmega * kL * kL * kH);
}

constexpr int kHole = 10;

/// Steady Stokes (ρ = 0) in a closed 20 × 10 mm box around a pentagonal core moving with V and ω.
TEST(FlowEnergy, SteadyStokesDissipationIsMinusThePowerOfTheLoadOnTheCore) {
  Domain d;
  d.outer = {{0, 0}, {kL, 0}, {kL, kH}, {0, kH}};
  d.outer_markers = {1, 2, 3, 4};
  const Eigen::Vector2d centre(0.009, 0.0055);
  for (int k = 0; k < 5; ++k) {
    const double a = 0.3 + 2 * M_PI * k / 5;
    d.holes.resize(1);
    d.holes[0].push_back(centre + 0.002 * Eigen::Vector2d(std::cos(a), std::sin(a)));
  }
  d.hole_markers = {kHole};
  NavierStokesProblem p;
  p.density = 0;
  p.viscosity = 1e-3;
  p.viscous_form = ViscousForm::TrueStress;
  const auto at_rest = VelocityDirichlet{[](const Eigen::Vector2d&, double) { return Eigen::Vector2d(0, 0); }};
  for (int m : {1, 2, 3, 4}) p.boundary_conditions[m] = at_rest;
  const RigidBodyMotion motion{{0.01, -0.004}, 3.0, centre};
  p.boundary_conditions[kHole] = motion;
  NavierStokesSolver solver(TaylorHoodSpace(generate_mesh(d, {.max_edge = 1e-3})), p);
  const StepReport report = solver.solve_steady();
  ASSERT_TRUE(report.converged);
  const FlowState state = solver.state();
  const FlowEnergy e = flow_energy(solver.space(), state.velocity, 0, p.viscosity, {0, 0});
  const SurfaceForces f = solver.surface_forces(kHole, centre);
  const double power = f.residual.dot(motion.velocity) + f.torque_residual * motion.angular_velocity;
  const double integral_power =
      f.boundary_integral().dot(motion.velocity) + f.torque_boundary_integral() * motion.angular_velocity;
  // uᵀr − uᵀK u is the solution dotted with the residual of the free rows: ≤ ‖x‖₂ ‖R‖₂ (Cauchy–Schwarz), plus the
  // round-off of sums of terms of size `dissipation` (1e-12 of it).
  const std::span<const double> x = solver.solution();
  double norm = 0;
  for (const double v : x) norm += v * v;
  const double bound = std::sqrt(norm) * report.residual_norms.back() + 1e-12 * e.dissipation_rate;
  std::printf("  dissipation %.10e W/m, -power of the residual load %.10e (difference %.2e, bound %.2e), of the "
              "traction integral %.10e\n",
              e.dissipation_rate, -power, std::abs(e.dissipation_rate + power), bound, -integral_power);
  EXPECT_GT(e.dissipation_rate, 0);
  EXPECT_LT(std::abs(e.dissipation_rate + power), bound);
}

constexpr double kBox = 0.01, kRho = 1000, kMu = 0.1, kU0 = 1e-3, kEnd = 0.02;
// The stream function ψ = U₀ (L/π) sin²(πx/L) sin²(πy/L): u = ∂ψ/∂y, v = −∂ψ/∂x vanish on the walls.
Eigen::Vector2d swirl(const Eigen::Vector2d& x) {
  const double k = M_PI / kBox, sx = std::sin(k * x.x()), sy = std::sin(k * x.y());
  return kU0 * Eigen::Vector2d(sx * sx * 2 * sy * std::cos(k * x.y()), -sy * sy * 2 * sx * std::cos(k * x.x()));
}

struct Budget {
  double kinetic_start = 0, kinetic_end = 0, dissipated = 0;
  double error() const { return kinetic_end - kinetic_start + dissipated; }
};

/// Decays the swirl (projected onto the discretely divergence-free fields) in a box at rest to kEnd.
Budget decay(int steps) {
  NavierStokesProblem p;
  p.density = kRho;
  p.viscosity = kMu;
  p.viscous_form = ViscousForm::TrueStress;
  for (int m : {1, 2, 3, 4})
    p.boundary_conditions[m] = VelocityDirichlet{[](const Eigen::Vector2d&, double) { return Eigen::Vector2d(0, 0); }};
  const TaylorHoodSpace space(structured_rectangle_mesh({0, 0}, {kBox, kBox}, 8, 8));
  FlowState initial;
  initial.velocity = project_divergence_free(space, nodal(space, swirl), p.boundary_conditions);
  initial.pressure.assign(static_cast<std::size_t>(space.vertex_count()), 0.0);
  NavierStokesSolver solver(space, p);
  solver.set_state(initial);
  const double dt = kEnd / steps;
  const auto energy = [&] { return flow_energy(solver.space(), solver.state().velocity, kRho, kMu, {0, 0}); };
  FlowEnergy previous = energy();
  Budget b;
  b.kinetic_start = previous.kinetic;
  for (int n = 0; n < steps; ++n) {
    solver.advance(dt);
    const FlowEnergy now = energy();
    b.dissipated += 0.5 * dt * (previous.dissipation_rate + now.dissipation_rate);
    previous = now;
  }
  b.kinetic_end = previous.kinetic;
  return b;
}

TEST(FlowEnergy, DecayingFlowLosesItsKineticEnergyByItsDissipationAtSecondOrder) {
  const Budget coarse = decay(10), medium = decay(20), fine = decay(40);
  for (const Budget& b : {coarse, medium, fine})
    std::printf("  KE %.6e -> %.6e J/m, dissipated %.6e J/m, budget error %.3e J/m\n", b.kinetic_start, b.kinetic_end,
                b.dissipated, b.error());
  // The flow must have lost most of its energy, or the test would check little.
  EXPECT_LT(fine.kinetic_end, 0.5 * fine.kinetic_start);
  const double order_coarse = std::log2(std::abs(coarse.error() / medium.error()));
  const double order_fine = std::log2(std::abs(medium.error() / fine.error()));
  std::printf("  observed orders %.3f, %.3f\n", order_coarse, order_fine);
  EXPECT_GT(order_fine, 1.8);
  EXPECT_LT(order_fine, 2.2);
}

}  // namespace
}  // namespace cosim::fluid
