// The linear solves of one sparsity pattern: a fresh UMFPACK factorization (sparse_lu.hpp), or — while the matrix
// changes little from one solve to the next (ALE moves of a few µm, equal time steps) — GMRES (Eigen's, without
// restarts) left-preconditioned by the last factorization: a Krylov solve of A_old⁻¹A·x = A_old⁻¹b. Near A_old,
// A_old⁻¹A = I + small, so a few iterations reach the tolerance at the cost of a few triangular solves instead of
// a numeric factorization (≈ 80 % of a wide-system step: fluid/mesh/README.md).
//
// Policy (FactorizationReuse): factor when reuse is off, when there is no factorization yet, when the last Krylov
// solve needed more than `refactor_after` iterations (the matrix has drifted), or when GMRES does not reach the
// tolerance within `max_iterations` (then the solve is redone directly). GMRES stops on its preconditioned
// residual; the solution is accepted only if the true residual ‖b − A x‖₂ ≤ max_relative_residual·‖b‖₂.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "cosim/fluid/navier_stokes_solver.hpp"
#include "sparse_lu.hpp"

namespace cosim::fluid {

/// What one solve did.
struct LinearSolveReport {
  bool factored = false;       ///< a numeric factorization was done (the direct path)
  int krylov_iterations = 0;   ///< GMRES iterations (0 on the direct path without a failed Krylov attempt)
  double relative_residual = 0;///< ‖b − A x‖₂ / ‖b‖₂ of a Krylov solve (0 on the direct path: not computed)
  double factor_seconds = 0;
  double solve_seconds = 0;    ///< triangular solves, and the Krylov iterations
};

class ReusingLinearSolver {
 public:
  /// The pattern (CSC, rows ascending in each column) is copied and fixed.
  ReusingLinearSolver(int size, std::vector<std::int64_t> col_start, std::vector<std::int64_t> row_index,
                      FactorizationReuse reuse);
  ReusingLinearSolver(const ReusingLinearSolver&) = delete;
  ReusingLinearSolver& operator=(const ReusingLinearSolver&) = delete;

  /// Solves A x = b for the matrix with these values (in the pattern's layout).
  LinearSolveReport solve(std::span<const double> values, std::span<const double> b, std::span<double> x);
  /// The next solve factors afresh (e.g. after a change of time step: the mass term a0/Δt dominates A).
  void invalidate() { stale_ = true; }

  /// What the next solves depend on besides their arguments (for snapshots and checkpoints): the values the
  /// factorization was made from (empty if stale: the next solve factors afresh, whatever the factorization is)
  /// and the stale flag.
  struct ReuseState {
    std::vector<double> factored_values;
    bool stale = true;
  };
  ReuseState reuse_state() const;
  /// Puts a reuse_state() back: factors its values unless the current factorization is of the same values to
  /// the bit (not counted in factorizations()). std::invalid_argument for values of another pattern size.
  void restore_reuse_state(const ReuseState& state);

  const SparseLu& lu() const { return lu_; }
  int factorizations() const { return factorizations_; }

 private:
  FactorizationReuse reuse_;
  SparseLu lu_;
  bool stale_ = true;
  int factorizations_ = 0;
};

}  // namespace cosim::fluid
