// The standard fluid benchmarks behind `fluid bench NAME`: each builds its mesh and problem, solves,
// and returns the measured quantities next to their reference values (../shared/reference/benchmarks.md).
//
//   poiseuille   channel flow, exact in P2–P1                          (level: mesh refinement)
//   hydrostatic  fluid at rest under gravity around polygonal holes    (forces = ρ g area)
//   kovasznay    Re = 40 exact solution, convergence orders on levels L−2, L−1, L
//   cavity       lid-driven cavity Re = 100 against Ghia, Ghia & Shin (1982)
//   dfg-2d1      Schäfer–Turek 2D-1 (Re = 20, steady)
//   dfg-2d2      Schäfer–Turek 2D-2 (Re = 100, periodic shedding)
//   dfg-2d3      Schäfer–Turek 2D-3 (U(t) = 1.5 sin(πt/8), t ∈ [0, 8])
#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "cosim/fluid/navier_stokes_solver.hpp"

namespace cosim::fluid {

/// One measured quantity. `relative_error` is |value − reference| / scale, with scale = |reference| by default
/// (`scale` = 0), or |value − reference| when the reference is 0 (an absolute error, e.g. a velocity that must
/// vanish). The cavity uses scale = lid velocity (profile values near zero have no useful relative error).
struct BenchmarkQuantity {
  std::string name;
  double value = 0;
  double reference = 0;
  double scale = 0;
  double relative_error() const;
};

struct BenchmarkSeconds {
  double mesh = 0, assemble = 0, factor = 0, solve = 0, total = 0;
};

struct BenchmarkResult {
  std::string bench;
  int level = 0;
  int dofs = 0;                 ///< of the finest (reported) mesh
  int newton_iterations = 0;    ///< linear solves of the reported run (all time steps for unsteady cases)
  int krylov_iterations = 0;    ///< Krylov iterations summed over those solves (0 for direct solves)
  int time_steps = 0;           ///< 0 for steady cases
  std::vector<BenchmarkQuantity> quantities;
  BenchmarkSeconds seconds;
  std::vector<std::string> notes;  ///< one-line remarks (mesh sizes, per-level errors, ...)
};

/// Called with the solver after each output frame of the reported run (steady: once, at the end), for
/// writing the run file. May be empty.
using FrameObserver = std::function<void(const NavierStokesSolver&, const std::vector<int>& hole_markers)>;

struct BenchmarkOptions {
  int level = -1;                        ///< −1: the benchmark's default level
  Linearization linearization = Linearization::Newton;
  /// The DFG cases' linear solver (the others always use UMFPACK); Petsc* kinds: every rank runs the case.
  LinearSolverKind linear_solver = LinearSolverKind::Umfpack;
  double end_time = -1;                  ///< unsteady cases: override the end time (s); −1: the benchmark's
  double time_step = -1;                 ///< unsteady cases: override Δt (s); −1: the benchmark's
  FrameObserver observer;
  int frame_every = 10;                  ///< unsteady cases: observer every this many steps
  /// Unsteady cases: called after every time step with the time reached and the run's end time (s). May be empty.
  std::function<void(double time, double end_time)> progress;
};

std::vector<std::string> benchmark_names();
/// Throws std::invalid_argument for an unknown name (listing the known ones) or a level out of range.
BenchmarkResult run_benchmark(std::string_view name, const BenchmarkOptions& options = {});

// The cases one by one (benchmark_registry.cpp dispatches to these).
BenchmarkResult run_poiseuille(const BenchmarkOptions& options);
BenchmarkResult run_hydrostatic(const BenchmarkOptions& options);
BenchmarkResult run_kovasznay(const BenchmarkOptions& options);
BenchmarkResult run_cavity(const BenchmarkOptions& options);
BenchmarkResult run_dfg_2d1(const BenchmarkOptions& options);
BenchmarkResult run_dfg_2d2(const BenchmarkOptions& options);
BenchmarkResult run_dfg_2d3(const BenchmarkOptions& options);

}  // namespace cosim::fluid
