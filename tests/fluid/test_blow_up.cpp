// The blow-up check of NavierStokesSolver::advance (docs/fluid.md, "Blow-up check"): a non-finite state, or a
// speed above blow_up_speed_factor · U_ref (U_ref: the largest boundary speed, sqrt(|g| L), sqrt(|f|/ρ L)),
// throws FlowBlowUp with the time of the step; a physical run at the same settings is not stopped.
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "cosim/fluid/navier_stokes_solver.hpp"
#include "cosim/fluid/structured_mesh.hpp"

namespace cosim::fluid {
namespace {

constexpr double kLidSpeed = 1.0;  // m/s: the only boundary speed, so U_ref = 1 m/s (no gravity, no body force)

/// Unit cavity (cells × cells) with a lid at kLidSpeed; ρ = 1 kg/m³, μ in Pa·s.
NavierStokesSolver cavity(double viscosity, Linearization linearization, int cells) {
  NavierStokesProblem problem;
  problem.density = 1;
  problem.viscosity = viscosity;
  const RigidBodyMotion wall{};
  problem.boundary_conditions = {{1, wall}, {2, wall}, {4, wall},
                                 {3, VelocityDirichlet{[](const Eigen::Vector2d&, double) {
                                    return Eigen::Vector2d(kLidSpeed, 0);
                                  }}}};
  SolverOptions options;
  options.linearization = linearization;
  return NavierStokesSolver(TaylorHoodSpace(structured_rectangle_mesh({0, 0}, {1, 1}, cells, cells)), std::move(problem),
                            options);
}

double max_speed(const NavierStokesSolver& solver) {
  double s = 0;
  for (const auto& u : solver.state().velocity) s = std::max(s, u.norm());
  return s;
}

// Re = 1e6 and a convective CFL of 16 (Δt = 1 s, h = 1/16 m): the extrapolated convection of the semi-implicit
// step amplifies the flow step after step; the check stops it once |u| > 10 · 1 m/s, at a step time n·Δt.
TEST(BlowUp, SemiImplicitExplosionIsStoppedAboveTenTimesTheLidSpeed) {
  NavierStokesSolver solver = cavity(1e-6, Linearization::SemiImplicit, 16);
  const double dt = 1.0;
  double fastest_accepted = 0;
  for (int n = 1; n <= 200; ++n) {
    try {
      solver.advance(dt);
    } catch (const FlowBlowUp& e) {
      EXPECT_DOUBLE_EQ(e.time(), n * dt);
      EXPECT_DOUBLE_EQ(e.speed_limit(), 10 * kLidSpeed);
      if (std::isfinite(e.max_speed())) {
        EXPECT_GT(e.max_speed(), 10 * kLidSpeed);
      }
      EXPECT_NE(std::string(e.what()).find("flow blow-up at t = " + std::to_string(n) + " s"), std::string::npos) << e.what();
      EXPECT_LE(fastest_accepted, 10 * kLidSpeed);
      std::printf("step %d: %s\n", n, e.what());
      return;
    }
    fastest_accepted = std::max(fastest_accepted, max_speed(solver));
  }
  FAIL() << "no blow-up in 200 steps of the unstable run (fastest |u| " << fastest_accepted << " m/s)";
}

// The cavity at Re = 100 and CFL 0.16 (8 × 8 cells, Δt = 0.02 s) is physical: no stop in 20 steps, |u| ≤ the lid speed
// (a driven cavity's speed stays below its lid's; 2 % for the discrete solution).
TEST(BlowUp, PhysicalRunIsNotStopped) {
  for (Linearization linearization : {Linearization::SemiImplicit, Linearization::Newton}) {
    NavierStokesSolver solver = cavity(1e-2, linearization, 8);
    for (int n = 0; n < 20; ++n) ASSERT_NO_THROW(solver.advance(0.02)) << "step " << n + 1;
    EXPECT_LE(max_speed(solver), 1.02 * kLidSpeed);
  }
}

// A non-finite state (here: given as the initial condition) is reported before it reaches the matrix.
TEST(BlowUp, NonFiniteStateIsStopped) {
  for (Linearization linearization : {Linearization::SemiImplicit, Linearization::Newton}) {
    NavierStokesSolver solver = cavity(1e-2, linearization, 8);
    FlowState state = solver.state();
    state.velocity[state.velocity.size() / 2].x() = std::numeric_limits<double>::quiet_NaN();
    solver.set_state(state);
    try {
      solver.advance(0.02);
      ADD_FAILURE() << "a NaN state was not stopped";
    } catch (const FlowBlowUp& e) {
      EXPECT_DOUBLE_EQ(e.time(), 0.02);
      EXPECT_TRUE(std::isnan(e.max_speed()));
      EXPECT_NE(std::string(e.what()).find("non-finite"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace cosim::fluid
