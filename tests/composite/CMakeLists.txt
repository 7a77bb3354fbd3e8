# World files end to end through the real loader: one test per
# error message (bad files in tests/data/), broken plugin libraries, and
# composition with a test-only entity plugin.
#
# Test-only plugins are built like sixmat_add_plugin's (MODULE, hidden
# visibility, libsixmat_<name>.so) but into folders of this build directory:
# never installed, never on the product's search path.

# The product's plugins: the tests load them from the build tree.
set(SIXMAT_COMPOSITE_PLUGIN_TARGETS)
foreach(plugin terrain inchworm roller)
  if(TARGET sixmat_${plugin})
    list(APPEND SIXMAT_COMPOSITE_PLUGIN_TARGETS sixmat_${plugin})
  endif()
endforeach()

# sixmat_add_test_plugin(<target> <file name> <folder> SOURCES <files> [DEFINES <defs>])
function(sixmat_add_test_plugin target name folder)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEFINES" ${ARGN})
  add_library(${target} MODULE ${ARG_SOURCES})
  target_link_libraries(${target} PRIVATE sixmat::plugin_api)
  target_compile_definitions(${target} PRIVATE ${ARG_DEFINES})
  set_target_properties(${target} PROPERTIES
    PREFIX "lib"
    OUTPUT_NAME "sixmat_${name}"
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON
    LIBRARY_OUTPUT_DIRECTORY ${folder})
endfunction()

# --- the probe: a small entity whose every number is known -------------------
set(SIXMAT_PROBE_PLUGIN_DIR ${CMAKE_CURRENT_BINARY_DIR}/test_plugins)
sixmat_add_test_plugin(sixmat_test_probe probe ${SIXMAT_PROBE_PLUGIN_DIR}
  SOURCES probe_plugin/probe.cc)

# --- the faulty entity: misbehaves in one chosen way (faulty_plugin/faulty.cc);
# a second build with another version number, for checkpoint refusals.
sixmat_add_test_plugin(sixmat_test_faulty faulty ${SIXMAT_PROBE_PLUGIN_DIR}
  SOURCES faulty_plugin/faulty.cc DEFINES SIXMAT_FAULTY_VERSION="1.0.0")
set(SIXMAT_FAULTY_V2_PLUGIN_DIR ${CMAKE_CURRENT_BINARY_DIR}/test_plugins_v2)
sixmat_add_test_plugin(sixmat_test_faulty_v2 faulty ${SIXMAT_FAULTY_V2_PLUGIN_DIR}
  SOURCES faulty_plugin/faulty.cc DEFINES SIXMAT_FAULTY_VERSION="2.0.0")

# --- broken plugins, one defect each ------------------------------------------
set(SIXMAT_BAD_PLUGIN_DIR ${CMAKE_CURRENT_BINARY_DIR}/bad_plugins)
set(SIXMAT_BAD_PLUGIN_TARGETS)
foreach(defect
    "badversion:SIXMAT_BAD_VERSION"
    "oldapi:SIXMAT_OLD_VERSION"
    "badsize:SIXMAT_BAD_SIZE"
    "nodescriptor:SIXMAT_NO_DESCRIPTOR"
    "misnamed:SIXMAT_BAD_NAME"
    "nofunctions:SIXMAT_NO_FUNCTIONS"
    "repeatedkey:SIXMAT_REPEATED_KEY")
  string(REPLACE ":" ";" parts ${defect})
  list(GET parts 0 name)
  list(GET parts 1 define)
  sixmat_add_test_plugin(sixmat_test_${name} ${name} ${SIXMAT_BAD_PLUGIN_DIR}
    SOURCES bad_plugins/bad_plugin.cc
    DEFINES ${define}=1 SIXMAT_BAD_PLUGIN_NAME="${name}")
  list(APPEND SIXMAT_BAD_PLUGIN_TARGETS sixmat_test_${name})
endforeach()
# A file with the plugin's name that is no shared library at all.
file(WRITE ${SIXMAT_BAD_PLUGIN_DIR}/libsixmat_garbage.so "this is not an ELF file\n")

sixmat_add_test(composite_world_errors_test SOURCES world_errors_test.cc)
sixmat_add_test(composite_bad_plugins_test SOURCES bad_plugins_test.cc)
target_compile_definitions(composite_bad_plugins_test PRIVATE
  SIXMAT_BAD_PLUGIN_DIR="${SIXMAT_BAD_PLUGIN_DIR}")
add_dependencies(composite_bad_plugins_test ${SIXMAT_BAD_PLUGIN_TARGETS})
sixmat_add_test(composite_composition_test SOURCES composition_test.cc)
target_compile_definitions(composite_composition_test PRIVATE
  SIXMAT_PROBE_PLUGIN_DIR="${SIXMAT_PROBE_PLUGIN_DIR}")
add_dependencies(composite_composition_test sixmat_test_probe)
# Through libsixmat alone, as an application links it: no floor of the engine.
add_executable(composite_in_process_entity_test in_process_entity_test.cc)
target_link_libraries(composite_in_process_entity_test PRIVATE sixmat::sixmat GTest::gtest GTest::gtest_main)
gtest_discover_tests(composite_in_process_entity_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
add_executable(composite_moving_queries_test moving_queries_test.cc)
target_link_libraries(composite_moving_queries_test PRIVATE sixmat::sixmat sixmat::testing GTest::gtest GTest::gtest_main)
gtest_discover_tests(composite_moving_queries_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
sixmat_add_test(composite_plugin_search_test SOURCES plugin_search_test.cc)
target_compile_definitions(composite_plugin_search_test PRIVATE
  SIXMAT_TEST_SCRATCH_DIR="${CMAKE_CURRENT_BINARY_DIR}")
if(SIXMAT_COMPOSITE_PLUGIN_TARGETS)
  foreach(test composite_world_errors_test composite_bad_plugins_test composite_composition_test
      composite_plugin_search_test)
    add_dependencies(${test} ${SIXMAT_COMPOSITE_PLUGIN_TARGETS})
  endforeach()
endif()
sixmat_add_test(composite_limits_test SOURCES limits_test.cc)
target_compile_definitions(composite_limits_test PRIVATE
  SIXMAT_PROBE_PLUGIN_DIR="${SIXMAT_PROBE_PLUGIN_DIR}")
add_dependencies(composite_limits_test sixmat_test_probe ${SIXMAT_COMPOSITE_PLUGIN_TARGETS})
