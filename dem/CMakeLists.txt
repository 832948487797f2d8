# cosim::dem — the polygonal DEM (paper Sec. 2, 5.1, 6) and the `dem` executable.
add_library(cosim_dem
  src/particle.cpp
  src/parameters.cpp
  src/contact_law.cpp
  src/walls.cpp
  src/neighbour_search.cpp
  src/simulation.cpp)
add_library(cosim::dem ALIAS cosim_dem)
target_include_directories(cosim_dem PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/include")
target_link_libraries(cosim_dem PUBLIC cosim::geometry Eigen3::Eigen PRIVATE cosim::options)
