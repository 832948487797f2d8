# Google Benchmark cases. Never run as tests; figures go to docs/performance.md.
foreach(dir dem fluid coupler)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt")
    add_subdirectory(${dir})
  endif()
endforeach()
