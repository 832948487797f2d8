// PetscSystemSolver in a build without PETSc (petsc_system_solver.hpp): choosing it is an error that says how
// to get it.
#include <stdexcept>

#include "petsc_system_solver.hpp"

namespace cosim::fluid {

struct PetscSystemSolver::Handles {};

PetscSystemSolver::PetscSystemSolver(int, std::span<const std::int64_t>, std::span<const std::int64_t>, int,
                                     LinearSolverKind kind, double)
    : kind_(kind) {
  throw std::invalid_argument(
      "this build of the fluid has no PETSc: install Debian's petsc-dev and reconfigure (COSIM_WITH_PETSC)");
}

PetscSystemSolver::~PetscSystemSolver() = default;

LinearSolveReport PetscSystemSolver::solve(std::span<const double>, std::span<const double>, std::span<double>) {
  return {};
}

}  // namespace cosim::fluid
