# The analysis tools (tools/cosim_analysis) on synthetic data with closed-form answers. Debian's python3.
find_program(DEBIAN_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(DEBIAN_PYTHON3)
  add_test(NAME analysis.measures COMMAND ${DEBIAN_PYTHON3} -m unittest -v test_measures
           WORKING_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}")
  set_tests_properties(analysis.measures PROPERTIES LABELS unit TIMEOUT 120)
endif()
