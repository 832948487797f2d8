# Google Benchmark cases, one folder per component. Never run as tests; figures go to docs/performance.md.
foreach(dir output dem fluid fluid_mesh coupler)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt")
    add_subdirectory(${dir})
  endif()
endforeach()
