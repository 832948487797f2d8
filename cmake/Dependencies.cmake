# Every third-party dependency, found from Debian 12's packages (see ../shared/reference/dependencies.md and
# tools/install-deps.sh). Nothing is vendored.

# Eigen before CGAL: CGAL puts its own FindEigen3 module on the path, which defines no target.
find_package(Eigen3 3.4 REQUIRED CONFIG)

set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE)
find_package(CGAL REQUIRED CONFIG)

# SuiteSparse 5.12 ships neither a CMake package nor a pkg-config file.
find_path(UMFPACK_INCLUDE_DIR umfpack.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(UMFPACK_LIBRARY umfpack REQUIRED)
find_library(SUITESPARSECONFIG_LIBRARY suitesparseconfig REQUIRED)
if(NOT TARGET SuiteSparse::UMFPACK)
  add_library(SuiteSparse::UMFPACK UNKNOWN IMPORTED)
  set_target_properties(SuiteSparse::UMFPACK PROPERTIES
    IMPORTED_LOCATION "${UMFPACK_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${UMFPACK_INCLUDE_DIR}"
    INTERFACE_LINK_LIBRARIES "${SUITESPARSECONFIG_LIBRARY}")
endif()

find_package(cppzmq REQUIRED CONFIG)          # target: cppzmq
find_package(Protobuf REQUIRED)               # module: protobuf::libprotobuf, protobuf::protoc
find_package(HDF5 REQUIRED COMPONENTS C)      # hdf5::hdf5
find_package(yaml-cpp REQUIRED CONFIG)        # target: yaml-cpp
find_package(CLI11 REQUIRED CONFIG)           # CLI11::CLI11 (costly header: include it in main files only)
find_package(spdlog REQUIRED CONFIG)          # spdlog::spdlog
find_package(nlohmann_json 3 REQUIRED CONFIG) # nlohmann_json::nlohmann_json (the --json summaries)
find_package(Threads REQUIRED)

if(COSIM_BUILD_TESTS)
  find_package(GTest REQUIRED CONFIG)         # GTest::gtest_main
endif()
if(COSIM_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED CONFIG)     # benchmark::benchmark
endif()
