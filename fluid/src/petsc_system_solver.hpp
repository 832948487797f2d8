// Distributed solves of the coupled (u, v, p) system with PETSc: the replicated-model half of
// distributed_linear_algebra.hpp. Every rank passes the same CSC pattern and values; rank r owns a contiguous
// block of rows (PETSc's default split), scatters its rows' values into an MPIAIJ matrix through the COO
// interface (the communication plan is made once per pattern), solves, and gathers the whole solution back
// onto every rank.
//
// Methods (LinearSolverKind):
//   PetscMumps      — parallel LU (MUMPS): the same answer as UMFPACK to round-off.
//   PetscFieldSplit — FGMRES, right-preconditioned by the full block factorization of [[A, Bᵀ], [B, 0]]: the
//                     velocity block by one BoomerAMG V-cycle, the Schur complement S = −B A⁻¹Bᵀ approximated
//                     by Sₚ = −B diag(A)⁻¹Bᵀ ("selfp") and one BoomerAMG V-cycle on it. Stops on the true
//                     relative residual (right preconditioning) at `relative_tolerance`. Sₚ is spectrally
//                     equivalent to S when the mass term ρ a0/Δt dominates A (short time steps, coarse meshes); for
//                     steady or convection-dominated systems the iteration does not converge (measured on
//                     DFG 2D-1 and on 2D-2 at Δt = 20 ms: docs/fluid.md) and the solve throws.
// The PETSc options database can refine both under the prefix "fluid_" (e.g. -fluid_ksp_monitor).
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "cosim/fluid/navier_stokes_solver.hpp"
#include "reusing_linear_solver.hpp"

namespace cosim::fluid {

class PetscSystemSolver {
 public:
  /// Collective on MPI_COMM_WORLD. `velocity_dofs`: the dofs [0, velocity_dofs) are velocities, the rest
  /// pressures (TaylorHoodSpace's numbering).
  /// @pre a live DistributedSession; every rank passes the same pattern; kind is PetscMumps or PetscFieldSplit.
  PetscSystemSolver(int size, std::span<const std::int64_t> col_start, std::span<const std::int64_t> row_index,
                    int velocity_dofs, LinearSolverKind kind, double relative_tolerance);
  ~PetscSystemSolver();
  PetscSystemSolver(const PetscSystemSolver&) = delete;
  PetscSystemSolver& operator=(const PetscSystemSolver&) = delete;

  /// Collective. Solves A x = b with every rank passing the same values and b; every rank receives all of x.
  /// Throws std::runtime_error naming PETSc's reason if the solve fails or does not converge.
  LinearSolveReport solve(std::span<const double> values, std::span<const double> b, std::span<double> x);
  int factorizations() const { return factorizations_; }

 private:
  struct Handles;
  std::unique_ptr<Handles> petsc_;
  std::vector<std::int64_t> owned_value_positions_;  // positions in `values` of this rank's COO entries
  std::vector<double> owned_values_;
  std::int64_t first_row_ = 0, end_row_ = 0;         // this rank's rows [first_row_, end_row_)
  LinearSolverKind kind_;
  int factorizations_ = 0;
};

}  // namespace cosim::fluid
