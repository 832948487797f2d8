# cosim::coupler — the coupled time loop over cosim.proto, child-process management, HDF5 recording; the
# `coupler` executable; and the drag-law fluid `drag_fluid`, a second fluid speaking the same protocol.
add_library(cosim_coupler
  src/coupled_checkpoint.cpp
  src/coupled_run.cpp
  src/fluid_energy_ledger.cpp
  src/fluid_load_schedule.cpp
  src/fluid_step_policy.cpp
  src/interface_relaxation.cpp
  src/run_command.cpp
  src/run_recorder.cpp
  src/solver_link.cpp
  src/solver_process.cpp)
add_library(cosim::coupler ALIAS cosim_coupler)
target_include_directories(cosim_coupler PUBLIC include)
target_link_libraries(cosim_coupler
  PUBLIC cosim::wire cosim::scenario cosim::output
  PRIVATE cosim::geometry spdlog::spdlog cosim::options)

add_executable(coupler app/main.cpp)
target_link_libraries(coupler PRIVATE cosim::coupler cosim::output cosim::version CLI11::CLI11 cosim::options)

add_library(cosim_drag_fluid drag_fluid/drag_law_fluid.cpp)
target_include_directories(cosim_drag_fluid PUBLIC drag_fluid)
target_link_libraries(cosim_drag_fluid PUBLIC cosim::wire PRIVATE cosim::scenario cosim::geometry cosim::version
  cosim::options)
add_executable(drag_fluid drag_fluid/main.cpp)
target_link_libraries(drag_fluid PRIVATE cosim_drag_fluid cosim::version CLI11::CLI11 cosim::options)
