cosim_add_test(NAME test_geometry
  SOURCES test_polygon.cpp test_intersection.cpp test_overlap_arcs.cpp
  LIBS cosim::geometry
  LABELS unit TIMEOUT 60)
