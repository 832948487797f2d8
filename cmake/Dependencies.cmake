# Every third-party dependency, found from Debian 12's packages (see ../shared/reference/dependencies.md and
# tools/install-deps.sh). Nothing is vendored.

# Eigen before CGAL: CGAL puts its own FindEigen3 module on the path, which defines no target.
find_package(Eigen3 3.4 REQUIRED CONFIG)

set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE)
find_package(CGAL REQUIRED CONFIG)

# SuiteSparse 5.12 ships neither a CMake package nor a pkg-config file.
include("${CMAKE_CURRENT_LIST_DIR}/cosimUmfpack.cmake")  # SuiteSparse::UMFPACK (also for the installed package)

find_package(cppzmq REQUIRED CONFIG)          # target: cppzmq
find_package(Protobuf REQUIRED)               # module: protobuf::libprotobuf, protobuf::protoc
find_package(HDF5 REQUIRED COMPONENTS C)      # hdf5::hdf5
find_package(yaml-cpp REQUIRED CONFIG)        # target: yaml-cpp
find_package(CLI11 REQUIRED CONFIG)           # CLI11::CLI11 (costly header: include it in main files only)
find_package(spdlog REQUIRED CONFIG)          # spdlog::spdlog
find_package(nlohmann_json 3 REQUIRED CONFIG) # nlohmann_json::nlohmann_json (the --json summaries)
find_package(Threads REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)   # OpenMP::OpenMP_CXX: the fluid's threaded loops (libgomp; clang: libomp-dev)

if(COSIM_BUILD_TESTS)
  find_package(GTest REQUIRED CONFIG)         # GTest::gtest_main
endif()
if(COSIM_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED CONFIG)     # benchmark::benchmark
endif()

# PETSc (Debian's petsc-dev: PETSc 3.18 with MUMPS and hypre, over Open MPI) for the fluid's distributed linear
# solves (docs/fluid.md, "Distributed linear solves"). Optional: without it the fluid is serial (UMFPACK) and
# choosing a PETSc linear solver is an error that says so.
set(COSIM_WITH_PETSC AUTO CACHE STRING "Build the PETSc linear solvers: AUTO (if found), ON (required) or OFF")
set_property(CACHE COSIM_WITH_PETSC PROPERTY STRINGS AUTO ON OFF)
set(COSIM_HAVE_PETSC OFF)
if(NOT COSIM_WITH_PETSC STREQUAL "OFF")
  find_package(PkgConfig)
  if(PkgConfig_FOUND)
    pkg_check_modules(PETSc IMPORTED_TARGET PETSc)   # PkgConfig::PETSc
  endif()
  find_package(MPI COMPONENTS C)                     # MPI::MPI_C, MPIEXEC_EXECUTABLE (the tests' launcher)
  if(PETSc_FOUND AND MPI_C_FOUND)
    set(COSIM_HAVE_PETSC ON)
  elseif(COSIM_WITH_PETSC STREQUAL "ON")
    message(FATAL_ERROR "COSIM_WITH_PETSC=ON but PETSc (pkg-config PETSc) or MPI was not found: install petsc-dev")
  endif()
endif()
message(STATUS "cosim: PETSc linear solvers ${COSIM_HAVE_PETSC} (COSIM_WITH_PETSC=${COSIM_WITH_PETSC})")
