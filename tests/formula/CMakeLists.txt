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

# `sixmat conform` on the shipped formula entities, as the C++ plugins'
# conform tests run (label conform).
if(TARGET sixmat)
  foreach(entity inchworm roller)
    add_test(NAME formula_${entity}.conform
      COMMAND $<TARGET_FILE:sixmat> conform ${PROJECT_SOURCE_DIR}/worlds/entities/${entity}.formula)
    set_tests_properties(formula_${entity}.conform PROPERTIES TIMEOUT 1500 LABELS conform
      ENVIRONMENT_MODIFICATION "SIXMAT_PLUGIN_PATH=unset:")
  endforeach()
  # The caterpillar's world runs beside an Inchworm on Rough Road.
  add_test(NAME formula_caterpillar_world
    COMMAND $<TARGET_FILE:sixmat> run ${PROJECT_SOURCE_DIR}/worlds/caterpillar_rough_road.toml --steps 200 --quiet
      --out ${CMAKE_CURRENT_BINARY_DIR}/caterpillar_out)
endif()
