# cosim::scenario units: loading, defaults, every error message, --set overrides, the resolved YAML.
cosim_add_test(NAME test_scenario
  SOURCES
    test_load.cpp
    test_errors.cpp
    test_overrides.cpp
    test_endpoint.cpp
    test_shipped_files.cpp
    test_robustness.cpp
    test_tapping_pulse.cpp
  LIBS cosim::scenario yaml-cpp
  LABELS unit
  TIMEOUT 60)
