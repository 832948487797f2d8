// DistributedSession (distributed_linear_algebra.hpp): PetscInitialize / PetscFinalize (which initialize and
// finalize MPI too), or nothing in a build without PETSc.
#include "cosim/fluid/distributed_linear_algebra.hpp"

#include <stdexcept>

#if COSIM_HAVE_PETSC
#include <petscsys.h>
#endif

namespace cosim::fluid {

#if COSIM_HAVE_PETSC

bool built_with_petsc() { return true; }

DistributedSession::DistributedSession(int& argc, char**& argv) {
  if (PetscInitialize(&argc, &argv, nullptr, nullptr) != 0) throw std::runtime_error("PetscInitialize failed");
  // Errors come back as codes, checked and thrown by the callers: no PETSc trace on stderr, no abort.
  PetscPushErrorHandler(PetscReturnErrorHandler, nullptr);
  MPI_Comm_rank(PETSC_COMM_WORLD, &rank_);
  MPI_Comm_size(PETSC_COMM_WORLD, &ranks_);
}

DistributedSession::~DistributedSession() { PetscFinalize(); }

#else

bool built_with_petsc() { return false; }

DistributedSession::DistributedSession(int&, char**&) {}

DistributedSession::~DistributedSession() = default;

#endif

}  // namespace cosim::fluid
