# The documents and the references to them (tests/docs/check_docs.py):
# every "docs/X.md section N" names a file and section that exist, no file
# speaks of work items instead of the product, and the README's sixmat
# command lines run. Debian's python3 (not a pyenv one found first on PATH).
find_program(SIXMAT_SYSTEM_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT SIXMAT_SYSTEM_PYTHON)
  find_program(SIXMAT_SYSTEM_PYTHON NAMES python3)
endif()
if(NOT SIXMAT_SYSTEM_PYTHON)
  message(STATUS "tests/docs: no python3, the document checks are left out")
  return()
endif()

set(SIXMAT_CHECK_DOCS ${SIXMAT_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_docs.py)

add_test(NAME docs.references COMMAND ${SIXMAT_CHECK_DOCS} references ${PROJECT_SOURCE_DIR})
add_test(NAME docs.product_words COMMAND ${SIXMAT_CHECK_DOCS} product-words ${PROJECT_SOURCE_DIR})
set_tests_properties(docs.references docs.product_words PROPERTIES
  TIMEOUT 60 SKIP_RETURN_CODE 77 LABELS docs)

if(TARGET sixmat)
  add_test(NAME docs.readme_commands
    COMMAND ${SIXMAT_CHECK_DOCS} readme-commands ${PROJECT_SOURCE_DIR} $<TARGET_FILE:sixmat>)
  # Only the build tree's plugins: nothing from the environment.
  set_tests_properties(docs.readme_commands PROPERTIES
    TIMEOUT 600 LABELS docs ENVIRONMENT_MODIFICATION "SIXMAT_PLUGIN_PATH=unset:")
  # What docs/command_line.md says a diverged run prints, and what it prints.
  add_test(NAME docs.diverged_run_summary
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/diverged_summary_test.sh $<TARGET_FILE:sixmat> ${PROJECT_SOURCE_DIR}
            ${CMAKE_CURRENT_BINARY_DIR}/diverged)
  # The tables of docs/images that a second or two makes again equal a fresh
  # run, and scripts/docs_figures.sh names every file there (not under a
  # sanitizer: its runs would take minutes there, and the bits are the same).
  if(NOT CMAKE_CXX_FLAGS MATCHES "-fsanitize")
    add_test(NAME docs.figures_are_current
      COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/docs_figures.sh --check ${CMAKE_CURRENT_BINARY_DIR}/figures)
    set_tests_properties(docs.figures_are_current PROPERTIES ENVIRONMENT "SIXMAT_BIN=$<TARGET_FILE:sixmat>"
      TIMEOUT 120 LABELS docs ENVIRONMENT_MODIFICATION "SIXMAT_PLUGIN_PATH=unset:")
  endif()
  set_tests_properties(docs.diverged_run_summary PROPERTIES
    TIMEOUT 60 LABELS docs ENVIRONMENT_MODIFICATION "SIXMAT_PLUGIN_PATH=unset:")
endif()
