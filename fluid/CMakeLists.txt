# fluid/: the pore-space meshing sub-library (fluid/mesh) and the P2-P1 Navier-Stokes solver.
add_subdirectory(mesh)

# cosim::fluid — P2-P1 Taylor-Hood Navier-Stokes (paper Sec. 3, eq. (5)), Newton + UMFPACK, surface forces
# (eqs. (6)-(8)) and the standard benchmarks (docs/fluid.md).
add_library(cosim_fluid
  src/structured_mesh.cpp
  src/reference_element.cpp
  src/taylor_hood_space.cpp
  src/sparse_lu.cpp
  src/reusing_linear_solver.cpp
  src/distributed_linear_algebra.cpp
  src/system_pattern.cpp
  src/element_coloring.cpp
  src/threads.cpp
  src/system_assembly.cpp
  src/constraints.cpp
  src/element_kernel.cpp
  src/straight_element_kernel.cpp
  src/navier_stokes_solver.cpp
  src/surface_forces.cpp
  src/field_evaluation.cpp
  src/error_norms.cpp
  src/flow_energy.cpp
  src/project_divergence_free.cpp
  src/benchmarks/benchmark_registry.cpp
  src/benchmarks/channel_benchmarks.cpp
  src/benchmarks/cavity_benchmark.cpp
  src/benchmarks/kovasznay_benchmark.cpp
  src/benchmarks/dfg_benchmarks.cpp
)
add_library(cosim::fluid ALIAS cosim_fluid)
target_include_directories(cosim_fluid PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/include"
                                       PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/src")
target_link_libraries(cosim_fluid
  PUBLIC cosim::fluid_mesh Eigen3::Eigen
  PRIVATE SuiteSparse::UMFPACK cosim::options OpenMP::OpenMP_CXX)
# The distributed linear solves (petsc_system_solver.hpp), or their stand-in that says the build has none.
if(COSIM_HAVE_PETSC)
  target_sources(cosim_fluid PRIVATE src/petsc_system_solver.cpp)
  target_link_libraries(cosim_fluid PRIVATE PkgConfig::PETSc MPI::MPI_C)
  target_compile_definitions(cosim_fluid PRIVATE COSIM_HAVE_PETSC=1)
else()
  target_sources(cosim_fluid PRIVATE src/petsc_system_solver_absent.cpp)
endif()
# OpenMP is for our own loops (system_assembly.cpp: bit-identical for any thread count); Eigen's own
# OpenMP-parallel products would split sums by thread count.
target_compile_definitions(cosim_fluid PRIVATE EIGEN_DONT_PARALLELIZE)

# The `fluid` executable: a thin CLI11 dispatcher over sub-commands (bench here; run and serve are registered
# in app/run_command.* and app/serve.*).
add_executable(fluid app/main.cpp app/bench_command.cpp app/bench_verdict.cpp)
target_link_libraries(fluid PRIVATE cosim::fluid cosim::output CLI11::CLI11 nlohmann_json::nlohmann_json cosim::version cosim::options)
# Sub-command registrations (one line each): target_sources(fluid PRIVATE app/<file>.cpp)
target_sources(fluid PRIVATE app/serve.cpp)  # `fluid serve`
target_sources(fluid PRIVATE app/core_placement.cpp)  # the cores (holes) leave a pore space: serve and run
target_link_libraries(fluid PRIVATE cosim::wire cosim::scenario)

# The moving-domain solver: PoreFlow, its field transfer, and `fluid run`.
target_sources(cosim_fluid PRIVATE src/pore_flow.cpp src/pore_flow_transfer.cpp)
target_sources(cosim_fluid PRIVATE src/pore_flow_state.cpp)  # snapshots
target_sources(fluid PRIVATE app/run_command.cpp)  # `fluid run`
target_link_libraries(fluid PRIVATE cosim::scenario cosim::output)
target_sources(cosim_fluid PRIVATE src/checkpoint_state.cpp)  # PoreFlowState in HDF5
target_link_libraries(cosim_fluid PRIVATE cosim::output)
