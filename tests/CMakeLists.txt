# The test suite: GoogleTest units and verification runs, one folder per component, run by CTest.
# Labels: unit (fast, exact), verification (asserts a physical number: analytic, published, an order), system
# (runs an executable end to end).
foreach(dir geometry scenario output wire dem fluid fluid_mesh coupler python visualisation)
  add_subdirectory(${dir})
endforeach()
add_subdirectory(checkpoint)
add_subdirectory(security)
add_subdirectory(paper)
add_subdirectory(reliability)
add_subdirectory(install)
if(COSIM_HAVE_PETSC)
  add_subdirectory(fluid_petsc)
endif()
# libFuzzer harnesses (clang builds with COSIM_FUZZ=ON, tools/sanitize.sh)
if(COSIM_FUZZ)
  add_subdirectory(fuzz)
endif()
