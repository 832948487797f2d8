// The solver's contract: errors for bad input, the symbolic factorization kept across numeric ones, Newton's
// quadratic convergence.
#include <gtest/gtest.h>

#include <cmath>

#include "cosim/fluid/navier_stokes_solver.hpp"
#include "cosim/fluid/structured_mesh.hpp"
#include "sparse_lu.hpp"

namespace cosim::fluid {
namespace {

NavierStokesProblem cavity_problem(double viscosity) {
  NavierStokesProblem p;
  p.density = 1;
  p.viscosity = viscosity;
  const RigidBodyMotion wall{};
  p.boundary_conditions = {{1, wall}, {2, wall}, {4, wall},
                           {3, VelocityDirichlet{[](const Eigen::Vector2d&, double) { return Eigen::Vector2d(1, 0); }}}};
  return p;
}

TEST(NavierStokesSolver, RejectsMissingAndUnknownMarkers) {
  const TaylorHoodSpace space(structured_rectangle_mesh({0, 0}, {1, 1}, 2, 2));
  NavierStokesProblem p = cavity_problem(1);
  p.boundary_conditions.erase(2);
  try {
    NavierStokesSolver solver(space, p);
    FAIL() << "expected an exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("marker 2"), std::string::npos) << e.what();
  }
  p = cavity_problem(1);
  p.boundary_conditions[9] = TractionFree{};
  EXPECT_THROW(NavierStokesSolver(space, p), std::invalid_argument);
}

TEST(NavierStokesSolver, RejectsBadStepsAndPatternChanges) {
  NavierStokesSolver solver(TaylorHoodSpace(structured_rectangle_mesh({0, 0}, {1, 1}, 2, 2)), cavity_problem(1));
  EXPECT_THROW(solver.advance(0.0), std::invalid_argument);
  MeshVelocity wrong(3, Eigen::Vector2d::Zero());
  EXPECT_THROW(solver.advance(0.1, &wrong), std::invalid_argument);
  EXPECT_THROW(solver.set_boundary_condition(2, TractionFree{}), std::invalid_argument);
  EXPECT_NO_THROW(solver.set_boundary_condition(2, RigidBodyMotion{{0.0, 0.0}, 1.0, {0.5, 0.5}}));
}

TEST(NavierStokesSolver, NewtonConvergesQuadratically) {
  // Cavity at Re = 100 from rest: once in the basin, each residual is at most C·(previous)².
  NavierStokesSolver solver(TaylorHoodSpace(structured_rectangle_mesh({0, 0}, {1, 1}, 8, 8)), cavity_problem(0.01));
  const StepReport report = solver.solve_steady();
  ASSERT_TRUE(report.converged);
  const auto& r = report.residual_norms;
  ASSERT_GE(r.size(), 4u);
  EXPECT_LT(r.back(), 1e-10);
  // The last two contractions: quadratic (r_{k+1} / r_k² bounded while r_k / r_{k−1} → 0).
  const std::size_t n = r.size();
  EXPECT_LT(r[n - 2] / r[n - 3], 0.1);
  EXPECT_LT(r[n - 1] / r[n - 2], r[n - 2] / r[n - 3]);
}

TEST(SparseLu, SolvesAndKeepsTheSymbolicAnalysis) {
  // [[4, 1, 0], [1, 3, 1], [0, 1, 2]] in CSC.
  SparseLu lu(3, {0, 2, 5, 7}, {0, 1, 0, 1, 2, 1, 2});
  std::vector<double> values{4, 1, 1, 3, 1, 1, 2}, x(3);
  lu.factor(values);
  lu.solve(std::vector<double>{5, 5, 3}, x);  // solution (1, 1, 1)
  for (double xi : x) EXPECT_NEAR(xi, 1.0, 1e-14);
  for (double& v : values) v *= 2;
  lu.factor(values);
  lu.solve(std::vector<double>{5, 5, 3}, x);
  for (double xi : x) EXPECT_NEAR(xi, 0.5, 1e-14);
  EXPECT_EQ(lu.symbolic_analyses(), 1);
}

TEST(SparseLu, ReportsASingularMatrix) {
  SparseLu lu(2, {0, 2, 4}, {0, 1, 0, 1});
  EXPECT_THROW(lu.factor(std::vector<double>{1, 2, 2, 4}), std::runtime_error);
}

}  // namespace
}  // namespace cosim::fluid
