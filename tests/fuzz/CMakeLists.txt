# libFuzzer harnesses (COSIM_FUZZ=ON, clang, under ASan + UBSan; see docs/reliability.md): every input that
# comes from outside — scenario text, each receiver's wire messages, HDF5 run files given as particles.from.
# An expected rejection (ScenarioError, WireError, ...) is a normal return; a crash, a sanitizer report, a leak,
# an exception of another type or a hang is a finding.
#
# Each harness also runs its corpus (tests/fuzz/corpus/<name>/, kept in the repo, crashers included once fixed)
# once as a CTest test (label fuzz); tools/sanitize.sh fuzzes each for a bounded time from that corpus.
function(cosim_add_fuzzer)
  cmake_parse_arguments(F "" "NAME;CORPUS" "SOURCES;LIBS" ${ARGN})
  add_executable(${F_NAME} ${F_SOURCES})
  target_link_libraries(${F_NAME} PRIVATE ${F_LIBS} cosim::options)
  target_link_options(${F_NAME} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(${F_NAME} PRIVATE COSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_test(NAME ${F_NAME}_corpus
    COMMAND ${F_NAME} -runs=0 -timeout=20 "${CMAKE_CURRENT_SOURCE_DIR}/corpus/${F_CORPUS}")
  set_tests_properties(${F_NAME}_corpus PROPERTIES LABELS fuzz TIMEOUT 300
    WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
endfunction()

cosim_add_fuzzer(NAME fuzz_scenario CORPUS scenario SOURCES fuzz_scenario.cpp LIBS cosim::scenario)
cosim_add_fuzzer(NAME fuzz_wire_dem CORPUS wire_dem SOURCES fuzz_wire_dem.cpp LIBS cosim::wire cosim::dem)
cosim_add_fuzzer(NAME fuzz_wire_fluid CORPUS wire_fluid SOURCES fuzz_wire_fluid.cpp LIBS cosim::wire cosim::scenario)
cosim_add_fuzzer(NAME fuzz_wire_coupler CORPUS wire_coupler SOURCES fuzz_wire_coupler.cpp
  LIBS cosim::wire cosim::coupler)
cosim_add_fuzzer(NAME fuzz_run_file CORPUS run_file SOURCES fuzz_run_file.cpp LIBS cosim::output hdf5::hdf5)

# Writes the wire seeds of corpus/wire_* (encoded valid messages); run by hand when cosim.proto changes:
#   build-asan/bin/write_wire_seeds tests/fuzz/corpus
add_executable(write_wire_seeds write_wire_seeds.cpp ../wire/sample_messages.cpp)
target_link_libraries(write_wire_seeds PRIVATE cosim::wire cosim::dem cosim::options)
target_compile_definitions(write_wire_seeds PRIVATE COSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
