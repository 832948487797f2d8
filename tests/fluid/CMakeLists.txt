# Tests of cosim::fluid (docs/fluid.md). Budget: the whole folder well under 6 minutes on one core (Release).
cosim_add_test(NAME fluid_unit_tests
  SOURCES test_reference_element.cpp test_taylor_hood_space.cpp test_solver_api.cpp test_blow_up.cpp
          test_element_kernel.cpp test_threads.cpp
  LIBS cosim::fluid cosim::options OpenMP::OpenMP_CXX
  LABELS unit TIMEOUT 120)
target_include_directories(fluid_unit_tests PRIVATE "${PROJECT_SOURCE_DIR}/fluid/src")

cosim_add_test(NAME fluid_verification_tests
  SOURCES test_exact_flows.cpp test_kovasznay.cpp test_cavity.cpp test_time_order.cpp test_couette_torque.cpp
          test_divergence_free_projection.cpp test_momentum_balance.cpp test_flow_energy.cpp
  LIBS cosim::fluid cosim::options
  LABELS verification TIMEOUT 300)
target_include_directories(fluid_verification_tests PRIVATE "${PROJECT_SOURCE_DIR}/fluid/src")

cosim_add_test(NAME fluid_dfg_tests
  SOURCES test_dfg.cpp
  LIBS cosim::fluid cosim::options
  LABELS verification TIMEOUT 600)

# `fluid bench` end to end: the table, --json, and errors for bad input.
add_test(NAME fluid_bench_poiseuille_json COMMAND fluid bench poiseuille --level 1 --json)
set_tests_properties(fluid_bench_poiseuille_json PROPERTIES LABELS system TIMEOUT 60
  PASS_REGULAR_EXPRESSION "\"bench\":\"poiseuille\".*\"max_velocity_error\"")
add_test(NAME fluid_bench_unknown_name COMMAND fluid bench no-such-bench)
set_tests_properties(fluid_bench_unknown_name PROPERTIES LABELS system TIMEOUT 30 WILL_FAIL TRUE)
add_test(NAME fluid_bench_bad_level COMMAND fluid bench cavity --level 99)
set_tests_properties(fluid_bench_bad_level PROPERTIES LABELS system TIMEOUT 30 WILL_FAIL TRUE)
# `fluid bench --out`: the stored fields are the exact Poiseuille solution (read back with h5py).
find_program(DEBIAN_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(DEBIAN_PYTHON3)
  add_test(NAME fluid_bench_out_stores_the_exact_poiseuille_fields
           COMMAND ${DEBIAN_PYTHON3} "${CMAKE_CURRENT_SOURCE_DIR}/check_bench_output.py" $<TARGET_FILE:fluid>)
  set_tests_properties(fluid_bench_out_stores_the_exact_poiseuille_fields PROPERTIES LABELS system TIMEOUT 60)
  # `fluid run` stops an exploding semi-implicit run: exit 4, step and time named, the frames before kept.
  add_test(NAME fluid_run_stops_a_blow_up
           COMMAND ${DEBIAN_PYTHON3} "${CMAKE_CURRENT_SOURCE_DIR}/check_run_blow_up.py" $<TARGET_FILE:fluid>
                   "${PROJECT_SOURCE_DIR}/tests/fluid_mesh/data/hydrostatic_holes.yaml")
  set_tests_properties(fluid_run_stops_a_blow_up PROPERTIES LABELS system TIMEOUT 60)
endif()
