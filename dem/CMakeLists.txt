# cosim::dem — the polygonal DEM (paper Sec. 2, 5.1, 6) and the `dem` executable.
add_library(cosim_dem
  src/particle.cpp
  src/time_step.cpp
  src/contact_law.cpp
  src/walls.cpp
  src/neighbour_search.cpp
  src/simulation.cpp
  src/simulation_state.cpp
  src/checkpoint.cpp
  src/checkpoint_prepared.cpp
  src/generation.cpp
  src/from_scenario.cpp
  src/recording.cpp
  src/commands.cpp)
add_library(cosim::dem ALIAS cosim_dem)
target_include_directories(cosim_dem PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/include")
target_link_libraries(cosim_dem
  PUBLIC cosim::geometry cosim::scenario cosim::output Eigen3::Eigen
  PRIVATE spdlog::spdlog nlohmann_json::nlohmann_json cosim::options)

# The executable: main.cpp is a CLI11 dispatcher; the run/prepare logic is in the library (commands.hpp).
# serve.* (owned by the coupler) adds the `serve` subcommand that speaks cosim.proto.
add_executable(dem app/main.cpp app/serve.cpp)
target_link_libraries(dem PRIVATE cosim::dem cosim::wire cosim::version CLI11::CLI11 spdlog::spdlog cosim::options)
