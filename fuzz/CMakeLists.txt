# The fuzz targets, the world loader's and resume's (fuzz/resume_fuzz.cc):
# configure with the `fuzz` preset (clang 14; the kernel and plugins built
# with -fsanitize=fuzzer-no-link,address,undefined). scripts/fuzz.sh collects
# the seed corpora and runs both.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "SIXMAT_FUZZ needs clang (libFuzzer): use the fuzz preset")
endif()
add_executable(world_loader_fuzz world_loader_fuzz.cc)
target_link_libraries(world_loader_fuzz PRIVATE sixmat_io sixmat_analysis)
target_link_options(world_loader_fuzz PRIVATE -fsanitize=fuzzer)
target_compile_definitions(world_loader_fuzz PRIVATE SIXMAT_BUILD_PLUGIN_DIR="${SIXMAT_BUILD_PLUGIN_DIR}")
# The plugins it loads come from this build tree.
sixmat_needs_product_plugins(world_loader_fuzz)

# Resume from a checkpoint: the checkpoint codec, the outputs section and its
# checks against the world (compiled from the program's own sources).
add_executable(resume_fuzz resume_fuzz.cc
  ${PROJECT_SOURCE_DIR}/apps/sixmat/checkpoint_outputs.cc
  ${PROJECT_SOURCE_DIR}/apps/sixmat/output_checks.cc)
# The command's checkpoint outputs over the API's own Simulation::Impl (a
# world built with the fuzzer's small limits).
target_include_directories(resume_fuzz PRIVATE ${PROJECT_SOURCE_DIR}/apps/sixmat ${PROJECT_SOURCE_DIR}/api)
target_link_libraries(resume_fuzz PRIVATE sixmat_io sixmat_analysis sixmat_viz)
target_link_options(resume_fuzz PRIVATE -fsanitize=fuzzer)
target_compile_definitions(resume_fuzz PRIVATE
  SIXMAT_BUILD_PLUGIN_DIR="${SIXMAT_BUILD_PLUGIN_DIR}"
  SIXMAT_RESUME_SEED_WORLDS="${CMAKE_CURRENT_SOURCE_DIR}/resume_seeds")
sixmat_needs_product_plugins(resume_fuzz)

# Formula files (docs/formulas.md): parse, compile, create and one React of
# any bytes (seeds: worlds/entities/*.formula).
add_executable(formula_fuzz formula_fuzz.cc)
target_link_libraries(formula_fuzz PRIVATE sixmat_formula)
target_link_options(formula_fuzz PRIVATE -fsanitize=fuzzer)
