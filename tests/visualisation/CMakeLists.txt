# ParaView (Debian's paraview and python3-paraview: pvpython) opens the XDMF sidecars of dem, coupler and fluid runs
# in each of its XDMF readers without a message, with the run file's values (h5py, Debian's python3).
find_program(DEBIAN_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_program(COSIM_PVPYTHON NAMES pvpython)
if(NOT DEBIAN_PYTHON3 OR NOT COSIM_PVPYTHON)
  message(WARNING "no /usr/bin/python3 or no pvpython: the ParaView test is not built "
                  "(tools/install-deps.sh installs python3, paraview and python3-paraview)")
  return()
endif()
execute_process(COMMAND ${DEBIAN_PYTHON3} -c "import pytest, h5py, numpy" RESULT_VARIABLE _py_missing
                OUTPUT_QUIET ERROR_QUIET)
if(_py_missing)
  message(WARNING "python3-pytest, -h5py or -numpy missing: the ParaView test is not built")
  return()
endif()
add_test(NAME python.paraview
         COMMAND ${DEBIAN_PYTHON3} -m pytest -q -p no:cacheprovider "${CMAKE_CURRENT_SOURCE_DIR}/test_paraview.py"
         WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
set_tests_properties(python.paraview PROPERTIES LABELS system TIMEOUT 900
                     ENVIRONMENT "COSIM_BIN=${CMAKE_RUNTIME_OUTPUT_DIRECTORY};COSIM_PVPYTHON=${COSIM_PVPYTHON}")
