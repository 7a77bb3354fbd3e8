# End-to-end tests of the `sixmat` program (design.md section 5): exit
# status 0 / 2, `file:line:col` on stderr for every bad file in tests/data/,
# the --dump-state CSV read back by an outside checker, the plugin listing.
# expect.cmake runs one command and checks its status and output.
if(NOT TARGET sixmat)
  return()
endif()

set(SIXMAT_DATA ${PROJECT_SOURCE_DIR}/tests/data)
set(SIXMAT_APP_OUT ${CMAKE_CURRENT_BINARY_DIR}/out)
set(SIXMAT_GOOD_WORLD ${SIXMAT_DATA}/good_two_inchworms_flat.toml)
set(SIXMAT_EXPECT ${CMAKE_COMMAND} -P ${CMAKE_CURRENT_SOURCE_DIR}/expect.cmake --)
set(SIXMAT_BIN $<TARGET_FILE:sixmat>)

add_executable(check_state_csv check_state_csv.cc)

# sixmat_app_test(<name> [CODE n] [CONTAINS text...] [MATCH regex...] [LACKS text...]
#                 RUN <sixmat arguments...>)
function(sixmat_app_test name)
  cmake_parse_arguments(ARG "" "CODE" "CONTAINS;MATCH;LACKS;RUN" ${ARGN})
  if(NOT DEFINED ARG_CODE)
    set(ARG_CODE 0)
  endif()
  set(checks --code ${ARG_CODE})
  foreach(text IN LISTS ARG_CONTAINS)
    list(APPEND checks --contains "${text}")
  endforeach()
  foreach(re IN LISTS ARG_MATCH)
    list(APPEND checks --match "${re}")
  endforeach()
  foreach(text IN LISTS ARG_LACKS)
    list(APPEND checks --lacks "${text}")
  endforeach()
  add_test(NAME app.${name} COMMAND ${SIXMAT_EXPECT} ${checks} --run ${SIXMAT_BIN} ${ARG_RUN})
  # Only the build tree's plugins (and --plugin-path): nothing from the environment.
  set_tests_properties(app.${name} PROPERTIES ENVIRONMENT_MODIFICATION "SIXMAT_PLUGIN_PATH=unset:"
    TIMEOUT 60)
endfunction()

# --- every bad file: `sixmat check` exits 2 and names the place ---------------
# <file stem> <line:col> <words of the message>; the same places as
# tests/composite/world_errors_test.cc.
set(SIXMAT_BAD_FILES
  "bad_malformed_toml|3:12|malformed TOML"
  "bad_unknown_top_level_key|2:2|unknown key 'simulaton'"
  "bad_simulation_not_table|2:14|'simulation' must be a table"
  "bad_entity_single_brackets|2:1|must be an array of tables"
  "bad_empty_world|1:1|the world has no"
  "bad_unknown_simulation_key|3:1|unknown key 'time_stp'"
  "bad_type_string_for_number|3:13|'time_step' must be a number, not a string"
  "bad_type_float_for_integer|3:9|'steps' must be an integer, not a float"
  "bad_time_step_negative|3:13|'time_step'"
  "bad_time_step_zero|3:13|'time_step' must be positive"
  "bad_time_step_nan|3:13|'time_step' must be a finite number"
  "bad_time_step_inf|3:13|'time_step' must be a finite number"
  "bad_threads_out_of_range|3:11|'threads' = 5000 is out of range"
  "bad_steps_huge|3:9|'steps' = 1000000000000000000 is out of range"
  "bad_unknown_method|3:10|unknown method"
  "bad_output_every_zero|8:9|'every' = 0 is out of range"
  "bad_missing_plugin|2:1|missing key 'plugin'"
  "bad_missing_name|2:1|needs a 'name'"
  "bad_entity_name_chars|3:8|must be letters, digits"
  "bad_duplicate_name|6:1|duplicate entity name 'worm'"
  "bad_duplicate_name_replicate|8:1|duplicate entity name 'worm_1'"
  "bad_position_length|5:12|'position' must have 3 elements, not 2"
  "bad_position_inf|5:18|'position[1]' must be a finite number"
  "bad_replicate_not_whole|5:23|must hold whole numbers"
  "bad_replicate_too_many|5:23|replicate makes 2000000 copies"
  "bad_replicate_unknown_key|5:34|unknown key 'ofset' in replicate"
  "bad_replicate_no_count|5:13|replicate needs 'count'"
  "bad_replicate_not_table|5:13|'replicate' must be a table"
  "bad_unknown_plugin|4:10|no plugin 'inchwurm'"
  "bad_plugin_name_relative_path|4:10|'../evil' is not a plugin name"
  "bad_plugin_name_absolute_path|4:10|'/tmp/x' is not a plugin name"
  "bad_terrain_as_entity|4:10|is a terrain plugin"
  "bad_entity_as_terrain|7:10|is an entity plugin"
  "bad_unknown_plugin_key|5:1|unknown key 'musle'"
  "bad_type_plugin_integer|5:14|'half_cycle' must be an integer, not a float"
  "bad_plugin_param_out_of_range|5:11|'damping' = 1.5 is out of range"
  "bad_terrain_flat_key_on_rough_road|11:8|'size': size applies only to shape"
  "bad_terrain_tiles_on_flat|11:9|'tiles': tiles applies only to shape")
foreach(entry IN LISTS SIXMAT_BAD_FILES)
  string(REPLACE "|" ";" parts "${entry}")
  list(GET parts 0 stem)
  list(GET parts 1 place)
  list(GET parts 2 words)
  sixmat_app_test(check.${stem} CODE 2
    CONTAINS "sixmat: error: ${SIXMAT_DATA}/${stem}.toml:${place}: " "${words}"
    RUN check ${SIXMAT_DATA}/${stem}.toml)
endforeach()
# Every bad file in tests/data/ is in the list above.
file(GLOB SIXMAT_BAD_DATA RELATIVE ${SIXMAT_DATA} CONFIGURE_DEPENDS ${SIXMAT_DATA}/bad_*.toml)
foreach(file IN LISTS SIXMAT_BAD_DATA)
  string(REGEX REPLACE "\\.toml$" "" stem "${file}")
  if(NOT TEST app.check.${stem} AND NOT stem STREQUAL "bad_plugin_api_version")
    message(SEND_ERROR "tests/data/${file} has no entry in tests/apps/CMakeLists.txt")
  endif()
endforeach()

# A plugin built for another API version (tests/composite builds it).
sixmat_app_test(check.bad_plugin_api_version CODE 2
  CONTAINS "${SIXMAT_DATA}/bad_plugin_api_version.toml:5:10: " "libsixmat_badversion.so: plugin API version"
  RUN check ${SIXMAT_DATA}/bad_plugin_api_version.toml --plugin-path $<TARGET_FILE_DIR:sixmat_test_badversion>)
# `run` refuses bad input the same way, before any step.
sixmat_app_test(run.bad_file CODE 2
  CONTAINS "sixmat: error: ${SIXMAT_DATA}/bad_unknown_simulation_key.toml:3:1: unknown key 'time_stp'"
  RUN run ${SIXMAT_DATA}/bad_unknown_simulation_key.toml --quiet)

# --- the good file -------------------------------------------------------------
sixmat_app_test(check.good
  CONTAINS "ok: 2 entities (124 moving particles), 1 terrains (3600 static particles)"
  RUN check ${SIXMAT_GOOD_WORLD})
sixmat_app_test(run.summary
  CONTAINS "good_two_inchworms_flat.toml: 5 steps (t = 0.05)" "worm_a" "worm_b"
  RUN run ${SIXMAT_GOOD_WORLD} --steps 5)

# --dump-state: written by three runs, read back by check_state_csv.
add_test(NAME app.state.clean COMMAND ${CMAKE_COMMAND} -E rm -rf ${SIXMAT_APP_OUT})
set_tests_properties(app.state.clean PROPERTIES FIXTURES_SETUP app_clean)
foreach(run "run.dump|state.csv|" "run.dump_two_threads|state_t2.csv|--threads;2"
            "run.dump_no_steps|state0.csv|--steps;0")
  string(REPLACE "|" ";" parts "${run}")
  list(GET parts 0 name)
  list(GET parts 1 csv)
  list(LENGTH parts n)
  set(extra)
  if(n GREATER 2)
    list(SUBLIST parts 2 -1 extra)
  endif()
  sixmat_app_test(${name} LACKS "error"
    RUN run ${SIXMAT_GOOD_WORLD} --quiet --out ${SIXMAT_APP_OUT} --dump-state ${SIXMAT_APP_OUT}/${csv} ${extra})
  set_tests_properties(app.${name} PROPERTIES FIXTURES_REQUIRED app_clean FIXTURES_SETUP app_state)
endforeach()
# 30 steps: header, 62 rows per inchworm, %.17g round trip, finite, moved.
add_test(NAME app.state.csv COMMAND check_state_csv ${SIXMAT_APP_OUT}/state.csv worm_a:62 worm_b:62
  --differs-from ${SIXMAT_APP_OUT}/state0.csv)
# 0 steps: the placed p0 of model.md section 2, body particle 0 = (15, 4, 5),
# moved by the file's positions; v = 0, m = 0.
add_test(NAME app.state.initial COMMAND check_state_csv ${SIXMAT_APP_OUT}/state0.csv worm_a:62 worm_b:62
  --row "0,worm_a,0,15,4,20,0,0,0,0,0,0" --row "62,worm_b,0,35,4,20,0,0,0,0,0,0")
# The thread count changes nothing (design.md section 6.9).
add_test(NAME app.state.threads_agree COMMAND ${CMAKE_COMMAND} -E compare_files
  ${SIXMAT_APP_OUT}/state.csv ${SIXMAT_APP_OUT}/state_t2.csv)
set_tests_properties(app.state.csv app.state.initial app.state.threads_agree PROPERTIES
  FIXTURES_REQUIRED app_state)

# --- plugins, help, command-line mistakes --------------------------------------------
sixmat_app_test(plugins.lists_three
  MATCH "\ninchworm [^ ]+ \\(entity plugin, API [0-9]+\\) "
        "\nroller [^ ]+ \\(entity plugin, API [0-9]+\\) "
        "\nterrain [^ ]+ \\(terrain plugin, API [0-9]+\\) "
  LACKS "REFUSED"
  RUN plugins)
sixmat_app_test(plugins.shows_refusals
  CONTAINS "\nbadversion REFUSED: " "\nbadsize REFUSED: " "\nnodescriptor REFUSED: " "\ninchworm "
  MATCH "libsixmat_badversion.so: plugin API version [0-9]+, but this sixmat needs version [0-9]+"
  RUN plugins --plugin-path $<TARGET_FILE_DIR:sixmat_test_badversion>)
foreach(command run check plugins)
  sixmat_app_test(help.${command} CONTAINS "usage: sixmat ${command}" RUN ${command} --help)
endforeach()
sixmat_app_test(help.top CONTAINS "usage: sixmat <command>" RUN --help)
sixmat_app_test(usage.no_command CODE 2 CONTAINS "usage: sixmat <command>" RUN)
sixmat_app_test(usage.unknown_command CODE 2 CONTAINS "unknown command 'frobnicate'" RUN frobnicate)
sixmat_app_test(usage.run_unknown_option CODE 2 CONTAINS "unknown option '--bogus'"
  RUN run ${SIXMAT_GOOD_WORLD} --bogus)
sixmat_app_test(usage.check_unknown_option CODE 2 CONTAINS "unknown option '--bogus'"
  RUN check ${SIXMAT_GOOD_WORLD} --bogus)
sixmat_app_test(usage.plugins_unknown_option CODE 2 CONTAINS "unknown option '--bogus'" RUN plugins --bogus)
sixmat_app_test(usage.run_bad_steps CODE 2 CONTAINS "--steps must be a whole number"
  RUN run ${SIXMAT_GOOD_WORLD} --steps many)
sixmat_app_test(usage.run_no_file CODE 2 CONTAINS "expected one world file" RUN run)
sixmat_app_test(missing_file.check CODE 2
  CONTAINS "sixmat: error: ${SIXMAT_APP_OUT}/no_such_world.toml: cannot open the world file"
  RUN check ${SIXMAT_APP_OUT}/no_such_world.toml)
sixmat_app_test(missing_file.run CODE 2
  CONTAINS "sixmat: error: ${SIXMAT_APP_OUT}/no_such_world.toml: cannot open the world file"
  RUN run ${SIXMAT_APP_OUT}/no_such_world.toml --quiet)

# --- SIGINT: whole frames, outputs flushed, exit 130 ---------------------------
add_test(NAME app.interrupt.whole_frames
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/interrupt_test.sh ${SIXMAT_BIN} ${SIXMAT_DATA}/good_interrupt.toml
          ${SIXMAT_APP_OUT}/interrupt)
set_tests_properties(app.interrupt.whole_frames PROPERTIES TIMEOUT 60
  ENVIRONMENT_MODIFICATION "SIXMAT_PLUGIN_PATH=unset:")
