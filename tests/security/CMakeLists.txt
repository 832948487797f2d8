# Security and message rejection (docs/reliability.md, "Security" and "Messages"): CURVE key files, the endpoint
# policy, CURVE channels with the allow-list, and system tests against real `dem serve` / `fluid serve` / `coupler`.
cosim_add_test(NAME test_security_units SOURCES test_keys.cpp test_curve_channel.cpp
  LIBS cosim::wire cosim::scenario LABELS unit TIMEOUT 60)
