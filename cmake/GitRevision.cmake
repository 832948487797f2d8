# COSIM_GIT_REVISION: the commit the build was configured from ("unknown" outside a checkout).
# Stored as an attribute in every output file (see docs/output.md).
execute_process(COMMAND git rev-parse --short=12 HEAD
  WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}" OUTPUT_VARIABLE COSIM_GIT_REVISION
  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE _git_result)
if(NOT _git_result EQUAL 0 OR NOT COSIM_GIT_REVISION)
  set(COSIM_GIT_REVISION "unknown")
endif()
configure_file("${PROJECT_SOURCE_DIR}/cmake/version.hpp.in" "${PROJECT_BINARY_DIR}/generated/cosim/version.hpp" @ONLY)
add_library(cosim_version INTERFACE)
add_library(cosim::version ALIAS cosim_version)
target_include_directories(cosim_version INTERFACE "${PROJECT_BINARY_DIR}/generated")
