# fluid_mesh: the pore-space mesher, quality, mesh motion (ALE) and re-meshing. Budget: < 60 s in Release.
cosim_add_test(NAME test_fluid_mesher SOURCES test_mesher.cpp LIBS cosim::fluid_mesh LABELS unit TIMEOUT 60)
