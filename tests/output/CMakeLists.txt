# cosim::output: HDF5 layer, run-file contract, SIGKILL safety, XDMF, progress and summaries.
cosim_add_test(NAME test_output
  SOURCES test_h5_file.cpp test_run_file.cpp test_crash.cpp
  LIBS cosim::output cosim::version
  LABELS unit TIMEOUT 60)
