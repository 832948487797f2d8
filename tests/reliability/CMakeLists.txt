# Non-finite or exploding state ends a run with a diagnosis (docs/reliability.md): the executables end to end,
# each provoked with a time step far too large.
cosim_add_test(NAME test_reliability_blow_up SOURCES test_blow_up.cpp LIBS cosim::output LABELS system TIMEOUT 240)
add_dependencies(test_reliability_blow_up coupler dem fluid)
# Damaged HDF5 input refused before libhdf5 reads it (a vlen string's stored length against the file size).
cosim_add_test(NAME test_reliability_damaged_files SOURCES test_damaged_files.cpp LIBS cosim::output hdf5::hdf5
  LABELS unit TIMEOUT 60)
# User-supplied HDF5 files are read in a child process first (fuzz findings 2 and 6: libhdf5's own crash or leak
# stays in the child): the guard's three outcomes, and the programs refusing finding 6's file by name.
cosim_add_test(NAME test_reliability_foreign_files SOURCES test_foreign_file_guard.cpp LIBS cosim::output
  LABELS system TIMEOUT 60)
add_dependencies(test_reliability_foreign_files dem coupler)
# No run writes over one of its own files: path identity (.., symbolic and hard links), every pair of a run's files,
# --force replacing only an earlier output; dem, coupler and fluid refusing each case that destroyed data.
cosim_add_test(NAME test_reliability_run_paths SOURCES test_run_paths.cpp LIBS cosim::output LABELS system TIMEOUT 120)
add_dependencies(test_reliability_run_paths dem coupler fluid)
# A full disk: one clear error (file, errno), exit 3, no HDF5 diagnostics or crash, the frames before it readable,
# the previous checkpoint kept, no temporary file. A file-size limit always; a real tmpfs where mounting is allowed.
cosim_add_test(NAME test_reliability_full_disk SOURCES test_full_disk.cpp LIBS cosim::output LABELS system TIMEOUT 240)
add_dependencies(test_reliability_full_disk dem coupler)
# A solver outlives neither its coupler (also an unreaped one) nor its ipc socket file; `coupler run` leaves nothing
# in the temporary folder. Its own executable: the test process becomes a child subreaper.
cosim_add_test(NAME test_reliability_solver_lifetime SOURCES test_solver_lifetime.cpp LIBS cosim::output
  LABELS system TIMEOUT 120)
add_dependencies(test_reliability_solver_lifetime dem fluid coupler drag_fluid)
# A run too long to finish (a time step the DEM chooses far too small, too many frames) is refused up front by name.
cosim_add_test(NAME test_reliability_run_length SOURCES test_run_length.cpp LIBS cosim::output LABELS system TIMEOUT 120)
add_dependencies(test_reliability_run_length dem coupler)
# Holes that overlap, reach past a wall or touch one are named by `fluid run`, at t = 0 and when their motion takes
# them there, instead of the mesher's or the solver's symptom.
cosim_add_test(NAME test_reliability_fluid_geometry SOURCES test_fluid_geometry.cpp LIBS cosim::output LABELS system
  TIMEOUT 120)
add_dependencies(test_reliability_fluid_geometry fluid)
