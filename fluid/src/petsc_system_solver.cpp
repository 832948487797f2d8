// PetscSystemSolver with PETSc (petsc_system_solver.hpp). Every PETSc call is checked; a failure throws with
// PETSc's own message, so no PETSc error handler prints a trace or aborts.
#include "petsc_system_solver.hpp"

#include <algorithm>
#include <chrono>
#include <stdexcept>
#include <string>

#include <petscksp.h>

namespace cosim::fluid {

namespace {

using Clock = std::chrono::steady_clock;

void check(PetscErrorCode code, const char* call) {
  if (code == 0) return;
  const char* text = nullptr;
  PetscErrorMessage(code, &text, nullptr);
  throw std::runtime_error(std::string("PETSc ") + call + " failed: " + (text ? text : "unknown error"));
}

/// Puts `value` into PETSc's options database under `name` unless the user gave that option (command line or
/// PETSC_OPTIONS): our defaults, the user's refinements.
void default_option(const char* name, const char* value) {
  PetscBool given = PETSC_FALSE;
  check(PetscOptionsHasName(nullptr, nullptr, name, &given), "PetscOptionsHasName");
  if (!given) check(PetscOptionsSetValue(nullptr, name, value), "PetscOptionsSetValue");
}

}  // namespace

struct PetscSystemSolver::Handles {
  Mat matrix = nullptr;
  Vec rhs = nullptr, solution = nullptr, gathered = nullptr;
  VecScatter gather = nullptr;
  KSP ksp = nullptr;
  IS velocity_rows = nullptr, pressure_rows = nullptr;

  ~Handles() {
    KSPDestroy(&ksp);
    ISDestroy(&velocity_rows);
    ISDestroy(&pressure_rows);
    VecScatterDestroy(&gather);
    VecDestroy(&gathered);
    VecDestroy(&solution);
    VecDestroy(&rhs);
    MatDestroy(&matrix);
  }
};

namespace {

void configure_mumps(KSP ksp) {
  PC pc = nullptr;
  check(KSPSetType(ksp, KSPPREONLY), "KSPSetType");
  check(KSPGetPC(ksp, &pc), "KSPGetPC");
  check(PCSetType(pc, PCLU), "PCSetType");
  check(PCFactorSetMatSolverType(pc, MATSOLVERMUMPS), "PCFactorSetMatSolverType");
}

/// FGMRES + Schur-complement field split (the header's PetscFieldSplit).
void configure_field_split(KSP ksp, IS velocity_rows, IS pressure_rows, double relative_tolerance) {
  PC pc = nullptr;
  check(KSPSetType(ksp, KSPFGMRES), "KSPSetType");
  check(KSPGMRESSetRestart(ksp, 200), "KSPGMRESSetRestart");
  check(KSPSetTolerances(ksp, relative_tolerance, 0.0, PETSC_DEFAULT, 500), "KSPSetTolerances");
  check(KSPGetPC(ksp, &pc), "KSPGetPC");
  check(PCSetType(pc, PCFIELDSPLIT), "PCSetType");
  check(PCFieldSplitSetIS(pc, "u", velocity_rows), "PCFieldSplitSetIS");
  check(PCFieldSplitSetIS(pc, "p", pressure_rows), "PCFieldSplitSetIS");
  check(PCFieldSplitSetType(pc, PC_COMPOSITE_SCHUR), "PCFieldSplitSetType");
  check(PCFieldSplitSetSchurFactType(pc, PC_FIELDSPLIT_SCHUR_FACT_FULL), "PCFieldSplitSetSchurFactType");
  check(PCFieldSplitSetSchurPre(pc, PC_FIELDSPLIT_SCHUR_PRE_SELFP, nullptr), "PCFieldSplitSetSchurPre");
  default_option("-fluid_fieldsplit_u_ksp_type", "preonly");
  default_option("-fluid_fieldsplit_u_pc_type", "hypre");
  default_option("-fluid_fieldsplit_u_pc_hypre_type", "boomeramg");
  default_option("-fluid_fieldsplit_p_ksp_type", "preonly");
  default_option("-fluid_fieldsplit_p_pc_type", "hypre");
  default_option("-fluid_fieldsplit_p_pc_hypre_type", "boomeramg");
}

/// The rows [first, end) ∩ [lo, hi) as a PETSc index set on the world communicator.
IS owned_range(PetscInt first, PetscInt end, PetscInt lo, PetscInt hi) {
  const PetscInt a = std::max(first, lo), b = std::max(a, std::min(end, hi));
  IS rows = nullptr;
  check(ISCreateStride(PETSC_COMM_WORLD, b - a, a, 1, &rows), "ISCreateStride");
  return rows;
}

}  // namespace

PetscSystemSolver::PetscSystemSolver(int size, std::span<const std::int64_t> col_start,
                                     std::span<const std::int64_t> row_index, int velocity_dofs,
                                     LinearSolverKind kind, double relative_tolerance)
    : petsc_(std::make_unique<Handles>()), kind_(kind) {
  if (kind != LinearSolverKind::PetscMumps && kind != LinearSolverKind::PetscFieldSplit)
    throw std::invalid_argument("PetscSystemSolver: the linear solver kind is not a PETSc one");
  Handles& h = *petsc_;
  check(MatCreate(PETSC_COMM_WORLD, &h.matrix), "MatCreate");
  check(MatSetSizes(h.matrix, PETSC_DECIDE, PETSC_DECIDE, size, size), "MatSetSizes");
  check(MatSetType(h.matrix, MATAIJ), "MatSetType");
  check(MatSetUp(h.matrix), "MatSetUp");
  PetscInt lo = 0, hi = 0;
  check(MatGetOwnershipRange(h.matrix, &lo, &hi), "MatGetOwnershipRange");
  first_row_ = lo;
  end_row_ = hi;
  // This rank's entries, column by column of the CSC pattern: COO (row, column) and their value positions.
  std::vector<PetscInt> rows, columns;
  for (int j = 0; j < size; ++j)
    for (std::int64_t k = col_start[static_cast<std::size_t>(j)]; k < col_start[static_cast<std::size_t>(j) + 1]; ++k) {
      const std::int64_t i = row_index[static_cast<std::size_t>(k)];
      if (i < lo || i >= hi) continue;
      rows.push_back(static_cast<PetscInt>(i));
      columns.push_back(j);
      owned_value_positions_.push_back(k);
    }
  owned_values_.resize(owned_value_positions_.size());
  check(MatSetPreallocationCOO(h.matrix, static_cast<PetscCount>(rows.size()), rows.data(), columns.data()),
        "MatSetPreallocationCOO");
  check(MatCreateVecs(h.matrix, &h.solution, &h.rhs), "MatCreateVecs");
  check(VecScatterCreateToAll(h.solution, &h.gather, &h.gathered), "VecScatterCreateToAll");

  check(KSPCreate(PETSC_COMM_WORLD, &h.ksp), "KSPCreate");
  check(KSPSetOptionsPrefix(h.ksp, "fluid_"), "KSPSetOptionsPrefix");
  check(KSPSetOperators(h.ksp, h.matrix, h.matrix), "KSPSetOperators");
  if (kind == LinearSolverKind::PetscMumps) {
    configure_mumps(h.ksp);
  } else {
    h.velocity_rows = owned_range(0, velocity_dofs, lo, hi);
    h.pressure_rows = owned_range(velocity_dofs, size, lo, hi);
    configure_field_split(h.ksp, h.velocity_rows, h.pressure_rows, relative_tolerance);
  }
  check(KSPSetFromOptions(h.ksp), "KSPSetFromOptions");
}

PetscSystemSolver::~PetscSystemSolver() = default;

LinearSolveReport PetscSystemSolver::solve(std::span<const double> values, std::span<const double> b,
                                           std::span<double> x) {
  Handles& h = *petsc_;
  LinearSolveReport report;
  const auto start = Clock::now();
  for (std::size_t m = 0; m < owned_values_.size(); ++m)
    owned_values_[m] = values[static_cast<std::size_t>(owned_value_positions_[m])];
  check(MatSetValuesCOO(h.matrix, owned_values_.data(), INSERT_VALUES), "MatSetValuesCOO");
  PetscScalar* local = nullptr;
  check(VecGetArray(h.rhs, &local), "VecGetArray");
  std::copy(b.begin() + first_row_, b.begin() + end_row_, local);
  check(VecRestoreArray(h.rhs, &local), "VecRestoreArray");

  check(KSPSolve(h.ksp, h.rhs, h.solution), "KSPSolve");
  KSPConvergedReason reason = KSP_CONVERGED_ITERATING;
  check(KSPGetConvergedReason(h.ksp, &reason), "KSPGetConvergedReason");
  if (reason < 0)
    throw std::runtime_error(
        std::string("PETSc linear solve did not converge (") + KSPConvergedReasons[reason] +
        (kind_ == LinearSolverKind::PetscFieldSplit
             ? "): the field split's Schur approximation needs the mass term of a time step to dominate the "
               "velocity block (steady or convection-dominated systems: use petsc-mumps)"
             : ")"));
  PetscInt iterations = 0;
  check(KSPGetIterationNumber(h.ksp, &iterations), "KSPGetIterationNumber");

  check(VecScatterBegin(h.gather, h.solution, h.gathered, INSERT_VALUES, SCATTER_FORWARD), "VecScatterBegin");
  check(VecScatterEnd(h.gather, h.solution, h.gathered, INSERT_VALUES, SCATTER_FORWARD), "VecScatterEnd");
  const PetscScalar* all = nullptr;
  check(VecGetArrayRead(h.gathered, &all), "VecGetArrayRead");
  std::copy(all, all + x.size(), x.begin());
  check(VecRestoreArrayRead(h.gathered, &all), "VecRestoreArrayRead");

  const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
  if (kind_ == LinearSolverKind::PetscMumps) {
    report.factored = true;
    ++factorizations_;
    report.factor_seconds = seconds;
  } else {
    PetscReal residual = 0, rhs_norm = 0;
    check(KSPGetResidualNorm(h.ksp, &residual), "KSPGetResidualNorm");
    check(VecNorm(h.rhs, NORM_2, &rhs_norm), "VecNorm");
    report.krylov_iterations = static_cast<int>(iterations);
    report.relative_residual = rhs_norm > 0 ? residual / rhs_norm : 0.0;
    report.solve_seconds = seconds;
  }
  return report;
}

}  // namespace cosim::fluid
