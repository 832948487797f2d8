# The PETSc linear solvers at 1 and 2 MPI ranks against UMFPACK (test_distributed_solves.cpp). Every rank runs
# the whole GoogleTest program, so each CTest case is one mpiexec of it.
add_executable(test_fluid_distributed_solves test_distributed_solves.cpp)
target_link_libraries(test_fluid_distributed_solves PRIVATE cosim::fluid GTest::gtest cosim::options)

set(timeout 600)
if(COSIM_SANITIZE)
  math(EXPR timeout "${timeout} * 4")
endif()
# CI runs as root, which Open MPI refuses unless told; the single-copy mechanism needs ptrace rights that
# containers do not give; ranks are not bound to cores and yield while they wait, so that two ctest jobs share
# the machine (a busy-polling rank on a shared core slows its peer several times over).
set(mpi_environment OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
    OMPI_MCA_btl_vader_single_copy_mechanism=none OMPI_MCA_mpi_yield_when_idle=1
    OMP_WAIT_POLICY=passive OMP_NUM_THREADS=1)
if(COSIM_SANITIZE)
  # Open MPI and its dlopen'ed components keep process-lifetime allocations, reported by LeakSanitizer through
  # frames it cannot name (Debian builds them without frame pointers), so no suppression by library can match
  # them: leak detection is off for these two tests, AddressSanitizer's memory checks and UBSan stay on.
  list(APPEND mpi_environment "ASAN_OPTIONS=halt_on_error=1:detect_leaks=0:check_initialization_order=1:strict_init_order=1")
endif()
foreach(ranks 1 2)
  add_test(NAME DistributedSolves.mpi${ranks}
           COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${ranks} --oversubscribe --bind-to none
                   $<TARGET_FILE:test_fluid_distributed_solves>)
  set_tests_properties(DistributedSolves.mpi${ranks} PROPERTIES LABELS verification TIMEOUT ${timeout}
                       PROCESSORS ${ranks} ENVIRONMENT "${mpi_environment}")
endforeach()
