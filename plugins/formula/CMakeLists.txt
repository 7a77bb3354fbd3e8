# Entities written as formulas (docs/formulas.md): the parser, the compiler
# and the evaluator, linked into the world loader (plugin = "formula").
add_library(sixmat_formula STATIC
  diagnostics.cc
  parser.cc
  compiler.cc
  evaluator.cc
  block_evaluator.cc
  formula_entity.cc
  formula_factory.cc)
target_link_libraries(sixmat_formula PUBLIC sixmat::plugin_api)
target_include_directories(sixmat_formula PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
set_target_properties(sixmat_formula PROPERTIES POSITION_INDEPENDENT_CODE ON)
