# Non-finite or exploding state ends a run with a diagnosis (docs/reliability.md): the executables end to end,
# each provoked with a time step far too large.
cosim_add_test(NAME test_reliability_blow_up SOURCES test_blow_up.cpp LIBS cosim::output LABELS system TIMEOUT 240)
add_dependencies(test_reliability_blow_up coupler dem fluid)
