# cosim::options: warnings and sanitizer flags every project target links PRIVATE.
add_library(cosim_options INTERFACE)
add_library(cosim::options ALIAS cosim_options)
target_compile_options(cosim_options INTERFACE
  $<$<COMPILE_LANGUAGE:CXX>:-Wall -Wextra -Wpedantic -Wshadow=local -Wno-unused-parameter>)
if(COSIM_SANITIZE)
  target_compile_options(cosim_options INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(cosim_options INTERFACE -fsanitize=address,undefined)
endif()

# cosim_add_test(NAME name SOURCES a.cpp ... LIBS lib ... [LABELS l ...] [TIMEOUT s])
# One GoogleTest executable, registered with CTest test by test (gtest_discover_tests).
include(GoogleTest)
function(cosim_add_test)
  cmake_parse_arguments(T "" "NAME;TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 300)
  endif()
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE ${T_LIBS} GTest::gtest_main cosim::options)
  target_compile_definitions(${T_NAME} PRIVATE
    COSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}" COSIM_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${T_NAME}
    WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}"
    PROPERTIES LABELS "${T_LABELS}" TIMEOUT ${T_TIMEOUT}
    DISCOVERY_TIMEOUT 60)
endfunction()
