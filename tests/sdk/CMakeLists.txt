# The plugin SDK (docs/writing_a_plugin.md section 5): the built-in plugins
# pass `sixmat conform`, each broken plugin of broken_plugins/ fails exactly
# the check meant for its defect, bond lists give what the bond rule gives,
# the test helpers, and the installed SDK used from outside under two
# prefixes (install_test.sh).
if(NOT TARGET sixmat)
  return()
endif()
set(SIXMAT_EXECUTABLE $<TARGET_FILE:sixmat>)
set(SIXMAT_EXPECT ${CMAKE_COMMAND} -P ${PROJECT_SOURCE_DIR}/tests/apps/expect.cmake --)
set(SIXMAT_CONFORM_EXPECT ${CMAKE_COMMAND} -P ${CMAKE_CURRENT_SOURCE_DIR}/conform_expect.cmake --)

# --- the built-in plugins pass ---------------------------------------------------
foreach(plugin inchworm roller terrain)
  if(TARGET sixmat_${plugin})
    sixmat_add_plugin_tests(sixmat_${plugin})
    set_tests_properties(${plugin}.conform PROPERTIES LABELS conform)
  endif()
endforeach()

# sixmat_add_sdk_test_plugin(<name> <folder> SOURCES <files> [DEFINES <defs>]):
# libsixmat_<name>.so in <folder>, never installed.
function(sixmat_add_sdk_test_plugin name folder)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEFINES" ${ARGN})
  add_library(sixmat_test_${name} MODULE ${ARG_SOURCES})
  target_link_libraries(sixmat_test_${name} PRIVATE sixmat::plugin_api)
  target_compile_definitions(sixmat_test_${name} PRIVATE ${ARG_DEFINES})
  set_target_properties(sixmat_test_${name} PROPERTIES PREFIX "lib" OUTPUT_NAME "sixmat_${name}"
    CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON LIBRARY_OUTPUT_DIRECTORY ${folder})
endfunction()

# --- each broken plugin fails its check, and only that one -------------------------
# <name>|<define>|<check>|<words of its FAIL line>[|<check>|<words>...]
set(SIXMAT_BROKEN_DIR ${CMAKE_CURRENT_BINARY_DIR}/broken_plugins)
set(SIXMAT_NAN_RUN "R (from the plugin's React) is not finite")
set(SIXMAT_BROKEN
  "brokencounter|SIXMAT_BROKEN_COUNTER|react:deterministic|React called twice in the state of step 0 gave different bits"
  "brokenbonds|SIXMAT_BROKEN_BONDS|bonds:symmetric|particles 0 and 1: bonded(0, 1) is true but bonded(1, 0) is false"
  "brokenwrite|SIXMAT_BROKEN_WRITE|react:own_block|wrote outside its block of 4 columns: column 1 after its particle 3"
  "brokennan|SIXMAT_BROKEN_NAN|run:flat_road#1|${SIXMAT_NAN_RUN}|run:flat_road#2|${SIXMAT_NAN_RUN}|run:flat_road#3|${SIXMAT_NAN_RUN}|run:rough_road#1|${SIXMAT_NAN_RUN}|run:rough_road#2|${SIXMAT_NAN_RUN}|run:rough_road#3|${SIXMAT_NAN_RUN}"
  "brokendefault|SIXMAT_BROKEN_DEFAULT|descriptor|parameter 0 ('push') has the default 2, outside its range (0, 1)"
  "brokenbondlist|SIXMAT_BROKEN_BOND_LIST|bonds:list_matches_rule|the bond list has (3, 4), outside its 4 particles")
foreach(entry IN LISTS SIXMAT_BROKEN)
  string(REPLACE "|" ";" parts "${entry}")
  list(POP_FRONT parts name define)
  sixmat_add_sdk_test_plugin(${name} ${SIXMAT_BROKEN_DIR} SOURCES broken_plugins/broken.cc
    DEFINES ${define}=1 SIXMAT_BROKEN_NAME="${name}")
  set(fails)
  while(parts)
    list(POP_FRONT parts check words)
    list(APPEND fails --fails "${check}|${words}")
  endwhile()
  add_test(NAME conform.${name} COMMAND ${SIXMAT_CONFORM_EXPECT} ${fails}
    --run ${SIXMAT_EXECUTABLE} conform ${name} --plugin-path ${SIXMAT_BROKEN_DIR})
  set_tests_properties(conform.${name} PROPERTIES TIMEOUT 600 LABELS conform
    ENVIRONMENT_MODIFICATION "SIXMAT_PLUGIN_PATH=unset:")
endforeach()

# --- a sound entity defined about its own origin rests on the road and passes ----------
sixmat_add_sdk_test_plugin(atorigin ${SIXMAT_BROKEN_DIR} SOURCES broken_plugins/broken.cc
  DEFINES SIXMAT_AT_ORIGIN=1 SIXMAT_BROKEN_NAME="atorigin")
add_test(NAME conform.atorigin COMMAND ${SIXMAT_EXPECT}
  --contains "PASS placement:on_the_road: 6 placements load" --match "PASS run:flat_road#1: [0-9]+ steps at [^\n]*the centroid moved" --lacks "FAIL" --lacks "SKIP"
  --run ${SIXMAT_EXECUTABLE} conform atorigin --plugin-path ${SIXMAT_BROKEN_DIR})
set_tests_properties(conform.atorigin PROPERTIES TIMEOUT 600 LABELS conform
  ENVIRONMENT_MODIFICATION "SIXMAT_PLUGIN_PATH=unset:")

# --- a default outside its range: every command refuses the plugin, naming the key ------
set(SIXMAT_DEFAULT_REFUSAL "parameter 0 ('push') has the default 2, outside its range [0, 1]")
add_test(NAME sdk.default_out_of_range.plugins COMMAND ${SIXMAT_EXPECT}
  --contains "\nbrokendefault REFUSED: " --contains "${SIXMAT_DEFAULT_REFUSAL}"
  --run ${SIXMAT_EXECUTABLE} plugins --plugin-path ${SIXMAT_BROKEN_DIR})
add_test(NAME sdk.default_out_of_range.check COMMAND ${SIXMAT_EXPECT} --code 2 --contains "${SIXMAT_DEFAULT_REFUSAL}"
  --run ${SIXMAT_EXECUTABLE} check ${CMAKE_CURRENT_SOURCE_DIR}/broken_plugins/broken_default.toml --plugin-path ${SIXMAT_BROKEN_DIR})
add_test(NAME sdk.default_out_of_range.run COMMAND ${SIXMAT_EXPECT} --code 2 --contains "${SIXMAT_DEFAULT_REFUSAL}"
  --run ${SIXMAT_EXECUTABLE} run ${CMAKE_CURRENT_SOURCE_DIR}/broken_plugins/broken_default.toml --plugin-path ${SIXMAT_BROKEN_DIR}
  --quiet --out ${CMAKE_CURRENT_BINARY_DIR}/default_out_of_range_run)
set_tests_properties(sdk.default_out_of_range.plugins sdk.default_out_of_range.check sdk.default_out_of_range.run
  PROPERTIES TIMEOUT 60 ENVIRONMENT_MODIFICATION "SIXMAT_PLUGIN_PATH=unset:")

# --- an undefined symbol: the build of sixmat_add_plugin fails; the loader names it ---
add_test(NAME sdk.undefined_symbol_build
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/undefined_symbol_test.sh ${PROJECT_SOURCE_DIR}/cmake
          ${CMAKE_CURRENT_SOURCE_DIR}/undefined_symbol ${CMAKE_CURRENT_BINARY_DIR}/undefined_symbol_build "${CMAKE_CXX_COMPILER}")
set_tests_properties(sdk.undefined_symbol_build PROPERTIES TIMEOUT 120)
set(SIXMAT_UNDEFINED_DIR ${CMAKE_CURRENT_BINARY_DIR}/undefined_plugin)
sixmat_add_sdk_test_plugin(undefinedsym ${SIXMAT_UNDEFINED_DIR} SOURCES undefined_symbol/undefined.cc)
add_test(NAME sdk.undefined_symbol_load COMMAND ${SIXMAT_EXPECT}
  --contains "cannot load plugin library: undefined symbol: probe::missing_piece(double const&)"
  --lacks "Bad file descriptor" --lacks "_ZN5probe" --lacks "libsixmat_undefinedsym.so: undefined"
  --run ${SIXMAT_EXECUTABLE} plugins --plugin-path ${SIXMAT_UNDEFINED_DIR})
set_tests_properties(sdk.undefined_symbol_load PROPERTIES TIMEOUT 60 ENVIRONMENT_MODIFICATION "SIXMAT_PLUGIN_PATH=unset:")

# --- conform's own input errors -----------------------------------------------------
add_test(NAME conform.unknown_plugin COMMAND ${SIXMAT_EXPECT} --code 2 --contains "no plugin 'nosuchplugin'"
  --run ${SIXMAT_EXECUTABLE} conform nosuchplugin)
add_test(NAME conform.unknown_set_key COMMAND ${SIXMAT_EXPECT} --code 2
  --contains "--set half_cycles=5: plugin 'inchworm' declares no key 'half_cycles'"
  --run ${SIXMAT_EXECUTABLE} conform inchworm --set half_cycles=5)
add_test(NAME conform.help COMMAND ${SIXMAT_EXPECT} --contains "usage: sixmat conform NAME"
  --run ${SIXMAT_EXECUTABLE} conform --help)
set_tests_properties(conform.unknown_plugin conform.unknown_set_key conform.help PROPERTIES TIMEOUT 60
  ENVIRONMENT_MODIFICATION "SIXMAT_PLUGIN_PATH=unset:")

# --- bond lists: a chain loaded both ways, and a large one ----------------------------
set(SIXMAT_CHAIN_DIR ${CMAKE_CURRENT_BINARY_DIR}/chain_plugin)
sixmat_add_sdk_test_plugin(testchain ${SIXMAT_CHAIN_DIR} SOURCES chain_plugin/chain.cc)
sixmat_add_test(sdk_bond_list_test SOURCES bond_list_test.cc LIBS sixmat_api sixmat_testing)
target_compile_definitions(sdk_bond_list_test PRIVATE SIXMAT_CHAIN_DIR="${SIXMAT_CHAIN_DIR}")
add_dependencies(sdk_bond_list_test sixmat_test_testchain sixmat_terrain)
add_test(NAME conform.testchain COMMAND ${SIXMAT_EXECUTABLE} conform testchain --plugin-path ${SIXMAT_CHAIN_DIR}
  --set count=40 --set row=10)
set_tests_properties(conform.testchain PROPERTIES TIMEOUT 600 LABELS conform
  ENVIRONMENT_MODIFICATION "SIXMAT_PLUGIN_PATH=unset:")

# --- the test helpers ---------------------------------------------------------------
sixmat_add_test(sdk_testing_helpers_test SOURCES testing_helpers_test.cc LIBS sixmat_api sixmat_testing)
add_dependencies(sdk_testing_helpers_test sixmat_inchworm sixmat_roller sixmat_terrain)

# --- new-plugin, and the installed SDK under two prefixes -----------------------------
add_test(NAME sdk.new_plugin_refusals COMMAND ${SIXMAT_EXPECT} --code 2
  --contains "'Bad-Name' is not a plugin name" --run ${SIXMAT_EXECUTABLE} new-plugin Bad-Name ${CMAKE_CURRENT_BINARY_DIR}/bad)
add_test(NAME sdk.new_plugin_taken_name COMMAND ${SIXMAT_EXPECT} --code 2
  --contains "'roller' is a plugin of sixmat itself" --run ${SIXMAT_EXECUTABLE} new-plugin roller ${CMAKE_CURRENT_BINARY_DIR}/taken)
find_package(GTest QUIET)
add_test(NAME sdk.new_plugin_names
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/new_plugin_names_test.sh ${SIXMAT_EXECUTABLE} "${CMAKE_CXX_COMPILER}"
          ${CMAKE_CURRENT_BINARY_DIR}/new_plugin_names ${PROJECT_SOURCE_DIR}/include
          "$<TARGET_PROPERTY:Eigen3::Eigen,INTERFACE_INCLUDE_DIRECTORIES>")
set_tests_properties(sdk.new_plugin_names PROPERTIES TIMEOUT 120)
add_test(NAME sdk.install_two_prefixes
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/install_test "${CMAKE_CXX_COMPILER}" "${CMAKE_CXX_FLAGS}" "${CMAKE_EXE_LINKER_FLAGS}")
set_tests_properties(sdk.install_two_prefixes PROPERTIES TIMEOUT 1800 LABELS install RUN_SERIAL TRUE
  ENVIRONMENT_MODIFICATION "SIXMAT_PLUGIN_PATH=unset:")

# --- a plugin built against API version 1 is refused, naming file and both versions --
add_test(NAME sdk.old_api_refused COMMAND ${SIXMAT_EXPECT}
  --contains "\noldapi REFUSED: " --match "libsixmat_oldapi.so: plugin API version 1, but this sixmat needs version 2; rebuild"
  --run ${SIXMAT_EXECUTABLE} plugins --plugin-path $<TARGET_FILE_DIR:sixmat_test_oldapi>)
set_tests_properties(sdk.old_api_refused PROPERTIES TIMEOUT 60 ENVIRONMENT_MODIFICATION "SIXMAT_PLUGIN_PATH=unset:")
