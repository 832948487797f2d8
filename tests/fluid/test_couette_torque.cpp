// Circular Couette flow between a rotating inner cylinder (radius R1, angular velocity ω) and a fixed outer one
// (R2): u_θ = A r + B/r with A = −ω R1²/(R2² − R1²), B = ω R1² R2²/(R2² − R1²). The torque on the inner
// cylinder per unit depth is T = −4π μ B (opposing the rotation), the net force zero. Both circles are
// isoparametric; the test checks the torque of the boundary integral (eqs. (6)–(8)) and of the residual, and
// their convergence under refinement.
#include <gtest/gtest.h>

#include <cmath>

#include "cosim/fluid/navier_stokes_solver.hpp"

namespace cosim::fluid {
namespace {

constexpr double kR1 = 0.5, kR2 = 1.0, kOmega = 2.0, kMu = 0.5;

geometry::Polygon circle(double r, int sides) {
  geometry::Polygon p;
  for (int k = 0; k < sides; ++k) p.emplace_back(r * std::cos(2 * M_PI * k / sides), r * std::sin(2 * M_PI * k / sides));
  return p;
}

SurfaceForces couette_forces(int sides) {
  Domain domain;
  domain.outer = circle(kR2, 2 * sides);
  domain.outer_markers.assign(domain.outer.size(), 1);
  domain.holes = {circle(kR1, sides)};
  domain.hole_markers = {2};
  MeshSizing sizing;
  sizing.max_edge = 2 * M_PI * kR1 / sides;
  TaylorHoodSpace space(generate_mesh(domain, sizing),
                        {CircularBoundary{1, {0, 0}, kR2}, CircularBoundary{2, {0, 0}, kR1}});
  NavierStokesProblem p;
  p.density = 1;
  p.viscosity = kMu;
  p.boundary_conditions = {{1, RigidBodyMotion{}}, {2, RigidBodyMotion{{0, 0}, kOmega, {0, 0}}}};
  NavierStokesSolver solver(std::move(space), p);
  solver.solve_steady();
  return solver.surface_forces(2, {0, 0});
}

TEST(CouetteFlow, TorqueOnTheRotatingCylinder) {
  const double b = kOmega * kR1 * kR1 * kR2 * kR2 / (kR2 * kR2 - kR1 * kR1);
  const double exact = -4 * M_PI * kMu * b;
  const SurfaceForces coarse = couette_forces(32), fine = couette_forces(64);
  const double err_coarse = std::abs(coarse.torque_boundary_integral() - exact) / std::abs(exact);
  const double err_fine = std::abs(fine.torque_boundary_integral() - exact) / std::abs(exact);
  const double res_coarse = std::abs(coarse.torque_residual - exact) / std::abs(exact);
  const double res_fine = std::abs(fine.torque_residual - exact) / std::abs(exact);
  std::printf("  torque rel. errors: boundary %.3e -> %.3e, residual %.3e -> %.3e\n", err_coarse, err_fine, res_coarse,
              res_fine);
  // Boundary integral of the P2 stress: O(h²) on the curved boundary, i.e. about 4× per halving (asserted as
  // > 2.5: the CGAL meshes are not nested). The residual form converges faster (O(h⁴) for smooth solutions;
  // asserted as at least O(h²)) and is the more accurate. A polygonal boundary would leave an O(h²) geometric
  // error of 1 − cos(π/64) ≈ 1.2e-3 in the radius-cubed torque at 64 sides; both must be below it.
  EXPECT_GT(err_coarse / err_fine, 2.5);
  EXPECT_GT(res_coarse / res_fine, 4.0);
  EXPECT_LT(err_fine, 1.2e-3);
  EXPECT_LT(res_fine, 1e-4);
  EXPECT_LT(res_fine, err_fine);
  // Pressure is p(r) only: it exerts no torque; the viscous part carries it all. No net force.
  EXPECT_LT(std::abs(fine.torque_pressure), 1e-10 + 1e-3 * std::abs(exact));
  EXPECT_LT(fine.boundary_integral().norm(), 1e-3 * std::abs(exact) / kR1);
  EXPECT_LT(fine.residual.norm(), 1e-3 * std::abs(exact) / kR1);
}

}  // namespace
}  // namespace cosim::fluid
