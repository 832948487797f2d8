# Security and message rejection (docs/reliability.md, "Security" and "Messages"): CURVE key files, the endpoint
# policy, CURVE channels with the allow-list, and system tests against real `dem serve` / `fluid serve` / `coupler`.
cosim_add_test(NAME test_security_units SOURCES test_keys.cpp test_curve_channel.cpp
  LIBS cosim::wire cosim::scenario LABELS unit TIMEOUT 60)

# A DEM that breaks the protocol at step 3 (COSIM_BAD_DEM), and the coupler, keygen and dem serve end to end.
add_executable(bad_dem bad_dem.cpp)
target_link_libraries(bad_dem PRIVATE cosim::wire_proto cosim::scenario cosim::geometry cppzmq cosim::options)
cosim_add_test(NAME test_security_system
  SOURCES test_coupler_rejection.cpp test_security_system.cpp ${PROJECT_SOURCE_DIR}/tests/coupler/coupler_harness.cpp
  LIBS cosim::coupler cosim::output cosim::scenario cppzmq LABELS system TIMEOUT 180)
target_include_directories(test_security_system PRIVATE ${PROJECT_SOURCE_DIR}/tests/coupler)
add_dependencies(test_security_system coupler dem bad_dem)
# The test plays the coupler against the real solvers.
cosim_add_test(NAME test_security_solvers SOURCES test_solver_rejection.cpp raw_coupler.cpp
  LIBS cosim::coupler cosim::wire_proto cppzmq LABELS system TIMEOUT 180)
add_dependencies(test_security_solvers dem fluid)

