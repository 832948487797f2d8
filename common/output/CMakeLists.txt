# cosim::output — HDF5 run files (the contract of docs/output.md), XDMF sidecars, logging, progress, summaries.
add_library(cosim_output
  src/h5_file.cpp
  src/appendable_dataset.cpp
  src/run_file.cpp
  src/run_file_reader.cpp
  src/xdmf.cpp
  src/xdmf_views.cpp
  src/logging.cpp
  src/progress.cpp
  src/summary.cpp
  src/checkpoint_file.cpp
  src/checkpoint_group_reader.cpp
  src/stop_signals.cpp
  src/foreign_file_guard.cpp
  src/continue_command.cpp
  src/provenance.cpp
  src/run_paths.cpp
  src/energy_columns.cpp
  src/file_space.cpp
)
add_library(cosim::output ALIAS cosim_output)
target_include_directories(cosim_output PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/include")
# HDF5 stays private: no HDF5 header appears in ours.
target_link_libraries(cosim_output
  PUBLIC Eigen3::Eigen spdlog::spdlog nlohmann_json::nlohmann_json
  PRIVATE hdf5::hdf5 cosim::version cosim::options)
