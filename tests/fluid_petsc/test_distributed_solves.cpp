// The fluid's PETSc linear solvers against UMFPACK, run by CTest under `mpiexec -n 1` and `-n 2` (every rank runs
// this program; the model is replicated, the linear algebra distributed: distributed_linear_algebra.hpp).
//
// What is known in advance:
//  - MUMPS and UMFPACK are both backward-stable LU factorizations of the same matrices, so Schäfer–Turek 2D-1's
//    c_D, c_L and Δp agree to round-off amplified by the conditioning: 1e-10 relative (c_L, 525× smaller than
//    c_D, relative to c_D: an absolute error of the force), the contract of a direct solve.
//  - The field split stops each linear solve at a relative residual of 1e-10. Over ten semi-implicit steps its
//    state must agree with UMFPACK's far below the discretization error (≈ 1e-2 at level 0): we ask 1e-6 of
//    max |x|, four orders below it.
//  - Its Schur approximation −B diag(A)⁻¹Bᵀ is spectrally equivalent to the Schur complement when the mass
//    term ρ a0/Δt dominates the velocity block (time steps of the pore flow), and its velocity and Schur
//    blocks get algebraic multigrid, which is mesh-independent. A fourfold refinement of h at fixed Δt shifts
//    the block toward its viscous part, so the count may grow, but far less than the 4× of a mesh-dependent
//    preconditioner (Jacobi, ILU: ∝ 1/h): we ask at most 2×.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "cosim/fluid/benchmarks.hpp"
#include "cosim/fluid/distributed_linear_algebra.hpp"

namespace cosim::fluid {
namespace {

std::map<std::string, double> dfg_2d1(int level, LinearSolverKind kind) {
  BenchmarkOptions options;
  options.level = level;
  options.linear_solver = kind;
  std::map<std::string, double> values;
  for (const auto& q : run_dfg_2d1(options).quantities) values[q.name] = q.value;
  return values;
}

struct TimeSteps {
  std::vector<double> state;  ///< the solution after the last step
  int linear_solves = 0, krylov_iterations = 0;
};

/// Ten semi-implicit steps of Δt = 1 ms of Schäfer–Turek 2D-2 from rest (an impulsive start at Re = 100).
TimeSteps dfg_2d2_start(int level, LinearSolverKind kind) {
  BenchmarkOptions options;
  options.level = level;
  options.end_time = 0.01;
  options.time_step = 1e-3;
  options.linearization = Linearization::SemiImplicit;
  options.linear_solver = kind;
  TimeSteps run;
  options.observer = [&run](const NavierStokesSolver& solver, const std::vector<int>&) {
    run.state.assign(solver.solution().begin(), solver.solution().end());
  };
  const BenchmarkResult result = run_dfg_2d2(options);
  run.linear_solves = result.newton_iterations;
  run.krylov_iterations = result.krylov_iterations;
  return run;
}

double max_abs(const std::vector<double>& v) {
  double m = 0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}

double max_abs_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double m = 0;
  for (std::size_t i = 0; i < a.size(); ++i) m = std::max(m, std::abs(a[i] - b[i]));
  return m;
}

TEST(DistributedSolves, MumpsGivesUmfpacksDfg2d1ToRoundOff) {
  ASSERT_TRUE(built_with_petsc());
  const auto serial = dfg_2d1(0, LinearSolverKind::Umfpack);
  const auto mumps = dfg_2d1(0, LinearSolverKind::PetscMumps);
  const double cd = serial.at("cd");
  for (const std::string name : {"cd", "cl", "dp"})
    EXPECT_LE(std::abs(mumps.at(name) - serial.at(name)), 1e-10 * std::abs(name == "cl" ? cd : serial.at(name)))
        << name << ": MUMPS " << mumps.at(name) << ", UMFPACK " << serial.at(name);
}

TEST(DistributedSolves, FieldSplitGivesUmfpacksTimeStepsToTheSolverTolerance) {
  const TimeSteps serial = dfg_2d2_start(0, LinearSolverKind::Umfpack);
  const TimeSteps split = dfg_2d2_start(0, LinearSolverKind::PetscFieldSplit);
  ASSERT_EQ(split.state.size(), serial.state.size());
  ASSERT_FALSE(serial.state.empty());
  const double scale = max_abs(serial.state);
  EXPECT_LE(max_abs_difference(split.state, serial.state), 1e-6 * scale);
  EXPECT_GT(split.krylov_iterations, 0);
  std::printf("max |x_split - x_umfpack| / max |x| = %.2e\n", max_abs_difference(split.state, serial.state) / scale);
}

TEST(DistributedSolves, FieldSplitIterationsStayBoundedUnderRefinement) {
  const TimeSteps coarse = dfg_2d2_start(0, LinearSolverKind::PetscFieldSplit);
  const TimeSteps fine = dfg_2d2_start(2, LinearSolverKind::PetscFieldSplit);
  const double per_solve_coarse = double(coarse.krylov_iterations) / coarse.linear_solves;
  const double per_solve_fine = double(fine.krylov_iterations) / fine.linear_solves;
  std::printf("FGMRES iterations per linear solve: level 0 %.1f, level 2 %.1f\n", per_solve_coarse, per_solve_fine);
  EXPECT_LE(per_solve_fine, 2.0 * per_solve_coarse);
}

}  // namespace
}  // namespace cosim::fluid

int main(int argc, char** argv) {
  cosim::fluid::DistributedSession mpi(argc, argv);
  ::testing::InitGoogleTest(&argc, argv);
  // Only rank 0 prints GoogleTest's report; every rank runs every test (the solves are collective).
  if (mpi.rank() != 0) {
    auto& listeners = ::testing::UnitTest::GetInstance()->listeners();
    delete listeners.Release(listeners.default_result_printer());
  }
  return RUN_ALL_TESTS();
}
