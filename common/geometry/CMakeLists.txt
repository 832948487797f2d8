# cosim::geometry — convex polygons as value types on Eigen; pure functions, no allocation in the clip hot path.
add_library(cosim_geometry
  src/polygon.cpp
  src/intersection.cpp)
add_library(cosim::geometry ALIAS cosim_geometry)
target_include_directories(cosim_geometry PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/include")
target_link_libraries(cosim_geometry PUBLIC Eigen3::Eigen PRIVATE cosim::options)
