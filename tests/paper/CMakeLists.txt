# Shortened versions of the paper's experiments (issue #6): the orderings that must hold at the shortened size,
# each derived in the test. Debian's python3 (h5py) drives the real `dem` executable.
find_program(DEBIAN_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
# Under the sanitizers the DEM runs several times slower: every limit grows 4x, as in cosim_add_test.
set(PAPER_TIMEOUT_SCALE 1)
if(COSIM_SANITIZE)
  set(PAPER_TIMEOUT_SCALE 4)
endif()
math(EXPR PAPER_TIMEOUT "240 * ${PAPER_TIMEOUT_SCALE}")
if(DEBIAN_PYTHON3)
  add_test(NAME paper.friction_ordering
           COMMAND ${DEBIAN_PYTHON3} -m unittest -v test_friction_ordering
           WORKING_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}")
  set_tests_properties(paper.friction_ordering PROPERTIES LABELS system TIMEOUT ${PAPER_TIMEOUT}
    ENVIRONMENT "COSIM_DEM=$<TARGET_FILE:dem>;COSIM_SCRATCH=${CMAKE_CURRENT_BINARY_DIR}/scratch;COSIM_TIMEOUT_SCALE=${PAPER_TIMEOUT_SCALE}")
endif()
if(DEBIAN_PYTHON3)
  add_test(NAME paper.narrow_wall_friction
           COMMAND ${DEBIAN_PYTHON3} -m unittest -v test_narrow_wall_friction
           WORKING_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}")
  set_tests_properties(paper.narrow_wall_friction PROPERTIES LABELS system TIMEOUT ${PAPER_TIMEOUT}
    ENVIRONMENT "COSIM_DEM=$<TARGET_FILE:dem>;COSIM_SCRATCH=${CMAKE_CURRENT_BINARY_DIR}/scratch;COSIM_TIMEOUT_SCALE=${PAPER_TIMEOUT_SCALE}")
endif()
if(DEBIAN_PYTHON3)
  # The coupled run needs the fluid too: `coupler` starts the `dem` and `fluid` next to it.
  add_test(NAME paper.immersed_drainage
           COMMAND ${DEBIAN_PYTHON3} -m unittest -v test_immersed_drainage
           WORKING_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}")
  set_tests_properties(paper.immersed_drainage PROPERTIES LABELS system TIMEOUT ${PAPER_TIMEOUT}
    ENVIRONMENT "COSIM_DEM=$<TARGET_FILE:dem>;COSIM_COUPLER=$<TARGET_FILE:coupler>;COSIM_SCRATCH=${CMAKE_CURRENT_BINARY_DIR}/scratch;COSIM_TIMEOUT_SCALE=${PAPER_TIMEOUT_SCALE}")
endif()
