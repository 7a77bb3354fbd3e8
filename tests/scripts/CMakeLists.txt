# The scripts a newcomer runs first (scripts/demo.sh): what they build.
# Debian's python3 (not a pyenv one found first on PATH).
find_program(SIXMAT_SCRIPTS_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT SIXMAT_SCRIPTS_PYTHON)
  find_program(SIXMAT_SCRIPTS_PYTHON NAMES python3)
endif()
# The test reads make's dry run of the demo's targets: Unix Makefiles only.
if(NOT SIXMAT_SCRIPTS_PYTHON OR NOT TARGET sixmat OR NOT CMAKE_GENERATOR STREQUAL "Unix Makefiles")
  return()
endif()

add_test(NAME scripts.demo_builds_only_the_program
  COMMAND ${SIXMAT_SCRIPTS_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/demo_build_test.py ${PROJECT_SOURCE_DIR}
          ${CMAKE_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/demo)
set_tests_properties(scripts.demo_builds_only_the_program PROPERTIES TIMEOUT 60)
