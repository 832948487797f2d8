// The fluid's distributed linear algebra (PETSc over MPI), when the build has it (COSIM_WITH_PETSC, found from
// Debian's petsc-dev with MUMPS and hypre). The model is replicated: every MPI rank holds the whole mesh and
// assembles the whole system, each rank hands PETSc the rows it owns, and PETSc solves the distributed system
// (MUMPS, or FGMRES with a Schur-complement field split; docs/fluid.md, "Distributed linear solves").
#pragma once

#include <string>

namespace cosim::fluid {

/// True when this build links PETSc; LinearSolverKind::Petsc* throw std::invalid_argument otherwise.
bool built_with_petsc();

/// Owns MPI's and PETSc's initialization for a program: construct it first in main (collective on
/// MPI_COMM_WORLD), destroy it last. Without PETSc it does nothing and the program is one rank.
/// @pre at most one instance per process, for the process's lifetime.
class DistributedSession {
 public:
  DistributedSession(int& argc, char**& argv);
  ~DistributedSession();
  DistributedSession(const DistributedSession&) = delete;
  DistributedSession& operator=(const DistributedSession&) = delete;

  int rank() const { return rank_; }    ///< this process's rank on MPI_COMM_WORLD
  int ranks() const { return ranks_; }  ///< the number of ranks (1 without PETSc)

 private:
  int rank_ = 0;
  int ranks_ = 1;
};

}  // namespace cosim::fluid
