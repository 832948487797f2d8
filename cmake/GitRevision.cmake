# The program version and the git revision a binary was built from, stored as attributes in every output file
# and in the solvers' handshakes (docs/output.md).
#
# The revision is read at *build* time, not at configure time: `cosim_git_revision` runs
# cmake/WriteGitRevision.cmake on every build, which rewrites generated/cosim_revision.cpp only when the
# revision changed (so nothing is recompiled otherwise). A checkout with uncommitted changes to tracked files is
# marked "<hash>-dirty"; outside a checkout the revision is "unknown".
configure_file("${PROJECT_SOURCE_DIR}/cmake/version.hpp.in" "${PROJECT_BINARY_DIR}/generated/cosim/version.hpp" @ONLY)
set(_cosim_revision_cpp "${PROJECT_BINARY_DIR}/generated/cosim_revision.cpp")
add_custom_target(cosim_git_revision
  COMMAND "${CMAKE_COMMAND}" "-DSOURCE_DIR=${PROJECT_SOURCE_DIR}" "-DOUTPUT=${_cosim_revision_cpp}"
          -P "${PROJECT_SOURCE_DIR}/cmake/WriteGitRevision.cmake"
  BYPRODUCTS "${_cosim_revision_cpp}"
  COMMENT "Reading the git revision"
  VERBATIM)
add_library(cosim_version STATIC "${_cosim_revision_cpp}")
add_dependencies(cosim_version cosim_git_revision)
add_library(cosim::version ALIAS cosim_version)
target_include_directories(cosim_version PUBLIC "${PROJECT_BINARY_DIR}/generated")
