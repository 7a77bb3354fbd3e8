# Reliability under hostile input (docs/checkpoints.md "Guarantees"): crafted
# checkpoints (made by craft_checkpoint.py, which recomputes the checksum),
# links in --out, limits, signals, malformed plugins. Each script takes the
# program to test first, so it can be pointed at an older build to see it fail.
if(NOT TARGET sixmat OR NOT TARGET sixmat_test_faulty)
  return()
endif()

# --- malformed plugin libraries, one defect each -----------------------------------
set(SIXMAT_MALFORMED_PLUGIN_DIR ${CMAKE_CURRENT_BINARY_DIR}/malformed_plugins)
set(SIXMAT_MALFORMED_TARGETS)
foreach(defect
    "nullalias:SIXMAT_NULL_ALIAS"
    "tinysymbol:SIXMAT_TINY_SYMBOL"
    "tinyobject:SIXMAT_TINY_OBJECT"
    "strayname:SIXMAT_STRAY_NAME"
    "hugecount:SIXMAT_HUGE_COUNT"
    "strayfunction:SIXMAT_STRAY_FUNCTION"
    "controlversion:SIXMAT_CONTROL_VERSION"
    "straykey:SIXMAT_STRAY_KEY")
  string(REPLACE ":" ";" parts ${defect})
  list(GET parts 0 name)
  list(GET parts 1 define)
  sixmat_add_test_plugin(sixmat_malformed_${name} ${name} ${SIXMAT_MALFORMED_PLUGIN_DIR}
    SOURCES malformed_plugins/malformed.cc
    DEFINES ${define}=1 SIXMAT_MALFORMED_NAME="${name}")
  list(APPEND SIXMAT_MALFORMED_TARGETS sixmat_malformed_${name})
endforeach()
add_custom_target(sixmat_malformed_plugins ALL DEPENDS ${SIXMAT_MALFORMED_TARGETS})

set(SIXMAT_REL_SCRIPTS ${CMAKE_CURRENT_SOURCE_DIR})
set(SIXMAT_REL_SCRATCH ${CMAKE_CURRENT_BINARY_DIR}/scratch)
set(SIXMAT_REL_FAULTY $<TARGET_FILE_DIR:sixmat_test_faulty>)

# sixmat_reliability_test(<name> <script> [TIMEOUT s]): runs
#   <script> SIXMAT SCRATCH_DIR SOURCE_DIR FAULTY_PLUGIN_DIR MALFORMED_PLUGIN_DIR
function(sixmat_reliability_test name script)
  cmake_parse_arguments(ARG "" "TIMEOUT" "" ${ARGN})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 120)
  endif()
  add_test(NAME reliability.${name}
    COMMAND bash ${SIXMAT_REL_SCRIPTS}/${script} $<TARGET_FILE:sixmat> ${SIXMAT_REL_SCRATCH}/${name}
            ${PROJECT_SOURCE_DIR} ${SIXMAT_REL_FAULTY} ${SIXMAT_MALFORMED_PLUGIN_DIR})
  set(environment "SIXMAT_PLUGIN_PATH=unset:")
  if(CMAKE_CXX_FLAGS MATCHES "-fsanitize")
    # ASan's shadow memory cannot live under the scripts' address-space limits.
    list(APPEND environment "SIXMAT_SANITIZED=set:1")
  endif()
  set_tests_properties(reliability.${name} PROPERTIES TIMEOUT ${ARG_TIMEOUT}
    ENVIRONMENT_MODIFICATION "${environment}")
endfunction()

sixmat_reliability_test(untrusted_checkpoint_locations untrusted_locations_test.sh)
sixmat_reliability_test(crafted_checkpoint_recorder crafted_recorder_test.sh)
sixmat_reliability_test(symlinks_and_temporary_files symlinks_test.sh)
sixmat_reliability_test(resume_from_anywhere resume_anywhere_test.sh TIMEOUT 300)
sixmat_reliability_test(resume_finished_run resume_finished_test.sh)
sixmat_reliability_test(thread_limits threads_test.sh)
sixmat_reliability_test(bounded_reads bounded_reads_test.sh)
sixmat_reliability_test(file_floor file_floor_test.sh)
sixmat_reliability_test(double_signal_threads double_signal_test.sh TIMEOUT 300)
sixmat_reliability_test(output_clashes_and_locks output_clashes_test.sh)
sixmat_reliability_test(resume_trailing_slash trailing_slash_test.sh TIMEOUT 300)
sixmat_reliability_test(render_ranges render_ranges_test.sh)
sixmat_reliability_test(auto_method_split_equals_whole auto_split_test.sh TIMEOUT 600)
sixmat_reliability_test(check_matches_run check_matches_run_test.sh)
sixmat_reliability_test(malformed_plugins malformed_plugins_test.sh)
sixmat_reliability_test(plugin_faults plugin_faults_test.sh)
sixmat_reliability_test(smaller_ones smaller_ones_test.sh TIMEOUT 300)

# The pool's signal mask, seen from inside its threads.
sixmat_add_test(reliability_thread_pool_signals_test SOURCES thread_pool_signals_test.cc)

# The outputs section's bytes and checks (apps/sixmat/checkpoint_outputs.cc,
# compiled in: the program's sources are not a library).
sixmat_add_test(reliability_checkpoint_bytes_test SOURCES checkpoint_bytes_test.cc
  ${PROJECT_SOURCE_DIR}/apps/sixmat/checkpoint_outputs.cc LIBS sixmat_viz)
target_include_directories(reliability_checkpoint_bytes_test PRIVATE ${PROJECT_SOURCE_DIR}/apps/sixmat)
add_dependencies(reliability_checkpoint_bytes_test sixmat_inchworm sixmat_terrain)
