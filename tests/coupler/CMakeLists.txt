# The coupler: unit tests of its pure parts, and system tests that run the `coupler` executable against the
# drag-law fluid and tiny fake DEMs (fake_dem.cpp) that die, hang or signal the coupler on purpose.
cosim_add_test(NAME test_coupler_units SOURCES test_fluid_load_schedule.cpp test_fluid_step_policy.cpp test_output_schedule.cpp
  test_coupling_keys.cpp test_interface_relaxation.cpp test_fluid_energy_ledger.cpp
  LIBS cosim::coupler LABELS unit TIMEOUT 30)
# The DEM's side of the contract: loads set before the first step act from t = 0.
cosim_add_test(NAME test_coupler_dem_loads SOURCES test_dem_external_loads.cpp LIBS cosim::dem LABELS unit TIMEOUT 30)

# Fake DEM peers (no physics but gravity and the coupler's loads).
foreach(variant "" _dies _hangs _signals)
  add_executable(fake_dem${variant} fake_dem.cpp)
  target_link_libraries(fake_dem${variant} PRIVATE cosim::wire cosim::scenario cosim::geometry cosim::options)
endforeach()
target_compile_definitions(fake_dem_dies PRIVATE FAKE_DEM_DIE_AT_STEP=5)
target_compile_definitions(fake_dem_hangs PRIVATE FAKE_DEM_HANG_AT_STEP=5)
# Sends its parent (the coupler) SIGINT while answering step 24: a signal at a known point of a run, no clock.
target_compile_definitions(fake_dem_signals PRIVATE FAKE_DEM_SIGNAL_PARENT_AT_STEP=24)

cosim_add_test(NAME test_coupler_system SOURCES test_faults.cpp test_drag_law.cpp coupler_harness.cpp
  LIBS cosim::coupler cosim::output LABELS system TIMEOUT 120)
add_dependencies(test_coupler_system coupler drag_fluid fake_dem fake_dem_dies fake_dem_hangs fake_dem_signals)

# With the real DEM (dem serve): the dry identity with `dem run`, and the cost of sub-cycling.
cosim_add_test(NAME test_coupler_with_dem SOURCES test_dry_identity.cpp test_subcycling.cpp test_variable_step.cpp
  test_coupled_energy.cpp
  test_error_controlled_step.cpp coupler_harness.cpp
  LIBS cosim::coupler cosim::output LABELS verification TIMEOUT 180)
add_dependencies(test_coupler_with_dem coupler drag_fluid dem)

# The moving-boundary fluid directly (PoreFlow): the Galilean check of the ALE drag.
cosim_add_test(NAME test_coupler_galilean SOURCES test_galilean.cpp LIBS cosim::fluid LABELS verification TIMEOUT 300)

# With the FEM fluid (fluid serve): static buoyancy of the cores.
cosim_add_test(NAME test_coupler_with_fluid SOURCES test_buoyancy.cpp coupler_harness.cpp
  LIBS cosim::coupler cosim::output LABELS verification TIMEOUT 120)
add_dependencies(test_coupler_with_fluid coupler dem fluid)

# Implicit coupling with the FEM fluid: the settling disk against Faxén's wall-corrected Stokes drag.
cosim_add_test(NAME test_coupler_faxen SOURCES test_faxen.cpp coupler_harness.cpp
  LIBS cosim::coupler cosim::output nlohmann_json::nlohmann_json LABELS verification TIMEOUT 200)
add_dependencies(test_coupler_faxen coupler dem fluid)
