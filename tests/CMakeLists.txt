# The test suite: GoogleTest units and verification runs, one folder per component, run by CTest.
# Labels: unit (fast, exact), verification (asserts a physical number: analytic, published, an order), system
# (runs an executable end to end).
foreach(dir geometry scenario output wire dem fluid fluid_mesh coupler analysis)
  add_subdirectory(${dir})
endforeach()
