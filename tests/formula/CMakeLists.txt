# Entities written as formulas (docs/formulas.md): the formula worlds against
# their C++ twins, the parser and compiler's refusals, and the CLI's exit 2.
sixmat_add_test(formula_test
  SOURCES
    twin_test.cc
    refusal_test.cc
    language_test.cc
  LIBS sixmat_formula)
sixmat_needs_product_plugins(formula_test)

if(TARGET sixmat)
  add_test(NAME formula_cli_refusals
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_refusals_test.sh $<TARGET_FILE:sixmat> ${PROJECT_SOURCE_DIR})
  add_test(NAME formula_cli_twin_dump_state
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/dump_state_twin_test.sh $<TARGET_FILE:sixmat> ${PROJECT_SOURCE_DIR})
endif()
