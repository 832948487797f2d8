# cmake -DSOURCE_DIR=<checkout> -DOUTPUT=<file.cpp> -P WriteGitRevision.cmake
# Writes the definition of cosim::kGitRevision (declared in version.hpp) for the revision SOURCE_DIR is at now,
# touching OUTPUT only when its text changes.
execute_process(COMMAND git rev-parse --short=12 HEAD
  WORKING_DIRECTORY "${SOURCE_DIR}" OUTPUT_VARIABLE revision
  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE result)
if(NOT result EQUAL 0 OR NOT revision)
  set(revision "unknown")
else()
  # Tracked files changed since HEAD: the binary is not exactly that commit.
  execute_process(COMMAND git diff --quiet HEAD --
    WORKING_DIRECTORY "${SOURCE_DIR}" RESULT_VARIABLE dirty ERROR_QUIET)
  if(NOT dirty EQUAL 0)
    string(APPEND revision "-dirty")
  endif()
endif()
set(text "// Generated at build time by cmake/WriteGitRevision.cmake.\n#include \"cosim/version.hpp\"\nnamespace cosim {\nconst char* const kGitRevision = \"${revision}\";\n}  // namespace cosim\n")
if(EXISTS "${OUTPUT}")
  file(READ "${OUTPUT}" old)
endif()
if(NOT old STREQUAL text)
  file(WRITE "${OUTPUT}" "${text}")
endif()
