# End-to-end tests of the `sixmat` program (docs/command_line.md): exit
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

# What the bench charts say on their axes (apps/sixmat/bench_charts.cc,
# compiled in: the program's sources are not a library).
sixmat_add_test(app_bench_charts_test SOURCES bench_charts_test.cc ${PROJECT_SOURCE_DIR}/apps/sixmat/bench_charts.cc)
target_include_directories(app_bench_charts_test PRIVATE ${PROJECT_SOURCE_DIR}/apps/sixmat)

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
  "bad_max_frames_one|9:14|'max_frames' = 1 is out of range"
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
  # [simulation] method keys (tests/methods/methods_settings_test.cc)
  "bad_substeps_with_paper|4:12|'substeps' = 4 needs method"
  "bad_substeps_zero|4:12|'substeps' = 0 is out of range"
  "bad_step_not_dividing|4:8|does not divide time_step"
  "bad_step_longer_than_time_step|4:8|is longer than time_step"
  "bad_step_and_substeps_disagree|5:8|means 4 substeps but 'substeps' = 2"
  "bad_step_with_paper|3:8|'step' needs method"
  "bad_auto_without_tolerance|3:10|needs a 'tolerance'"
  "bad_tolerance_without_auto|4:13|'tolerance' is read by method"
  "bad_tolerance_negative|4:13|'tolerance' must be positive"
  "bad_runaway_stretch_below_one|3:19|'runaway_stretch' = 0.5 is out of range"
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
# Limits: absurd sizes are refused at load, before any allocation,
# in a few megabytes of memory.
set(SIXMAT_LIMIT_FILES
  "bad_flat_terrain_huge|9:8|size = [1000000, 1000000] gives 1000000000000 particles"
  "bad_replicate_billion|5:23|replicate makes 1000000000 copies"
  "bad_moving_total|6:13|more than 20000000 moving particles ('worm' has 62, times 400000 copies)"
  "bad_static_total|13:1|more than 200000000 static particles ('terrain_1' has 199996164)"
  "bad_key_too_deep|4:2|a dotted key with more than 64 parts"
  "bad_nesting_too_deep|5:76|more than 64 arrays or inline tables open at once"
  "bad_plugin_name_too_long|4:10|... (200 bytes)\" is longer than 128 characters"
  "bad_step_too_many_substeps|6:8|makes time_step / step = 336040 substeps per time step"
  "bad_substeps_too_many|4:12|'substeps' = 20000 is out of range")
foreach(entry IN LISTS SIXMAT_LIMIT_FILES)
  string(REPLACE "|" ";" parts "${entry}")
  list(GET parts 0 stem)
  list(GET parts 1 place)
  list(GET parts 2 words)
  sixmat_app_test(check.${stem} CODE 2
    CONTAINS "sixmat: error: ${SIXMAT_DATA}/${stem}.toml:${place}: " "${words}"
    RUN check ${SIXMAT_DATA}/${stem}.toml)
  set_tests_properties(app.check.${stem} PROPERTIES TIMEOUT 20)
endforeach()
sixmat_app_test(check.bad_entities_total CODE 2
  CONTAINS "${SIXMAT_DATA}/bad_entities_total.toml:13:13: " "more than 1000000 entities (this replicate makes 1000000 copies, after 1000000 entities before it)"
  RUN check ${SIXMAT_DATA}/bad_entities_total.toml --plugin-path $<TARGET_FILE_DIR:sixmat_test_probe>)
sixmat_app_test(usage.run_steps_huge CODE 2 CONTAINS "--steps must be a whole number from 0 to 1000000000000,"
  RUN run ${SIXMAT_GOOD_WORLD} --steps 1000000000000000000)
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
  CONTAINS "ok: 2 entities (124 moving particles), 1 terrain (3600 static particles)"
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
  # One output folder: a run locks it, so the three take turns.
  set_tests_properties(app.${name} PROPERTIES FIXTURES_REQUIRED app_clean FIXTURES_SETUP app_state
    RESOURCE_LOCK sixmat_app_out)
endforeach()
# 30 steps: header, 62 rows per inchworm, %.17g round trip, finite, moved.
add_test(NAME app.state.csv COMMAND check_state_csv ${SIXMAT_APP_OUT}/state.csv worm_a:62 worm_b:62
  --differs-from ${SIXMAT_APP_OUT}/state0.csv)
# 0 steps: the placed p0 of docs/model.md section 2, body particle 0 = (15, 4, 5),
# moved by the file's positions; v = 0, m = 0.
add_test(NAME app.state.initial COMMAND check_state_csv ${SIXMAT_APP_OUT}/state0.csv worm_a:62 worm_b:62
  --row "0,worm_a,0,15,4,20,0,0,0,0,0,0" --row "62,worm_b,0,35,4,20,0,0,0,0,0,0")
# The thread count changes nothing (docs/conventions.md section 9).
add_test(NAME app.state.threads_agree COMMAND ${CMAKE_COMMAND} -E compare_files
  ${SIXMAT_APP_OUT}/state.csv ${SIXMAT_APP_OUT}/state_t2.csv)
set_tests_properties(app.state.csv app.state.initial app.state.threads_agree PROPERTIES
  FIXTURES_REQUIRED app_state)

# --- divergence and the stability prediction -------------------------
# Roller at t = 0.029, above its predicted limit 0.0270: `check` warns (exit
# 0), `run` stops at the first divergence with exit 1, naming step, entity,
# particle and cause, and the frames written before it stay whole.
sixmat_app_test(check.warns_stability_limit
  CONTAINS "sixmat: warning: " "t = 0.029 is above the predicted stability limit 0.0270 of the paper scheme"
  RUN check ${SIXMAT_DATA}/diverging_roller.toml)
sixmat_app_test(check.reports_stability
  CONTAINS "stability: t = 0.01 is below the predicted stability limit 0.0951 of the paper scheme"
  RUN check ${SIXMAT_GOOD_WORLD})
sixmat_app_test(run.divergence CODE 1
  MATCH "sixmat: runtime failure: during step [0-9]+ \\(from [0-9]+ steps? done to [0-9]+\\): entity 'roller' \\(plugin roller\\) particle [0-9]+ "
  CONTAINS "likely cause: t = 0.029 is above the predicted stability limit 0.0270"
  RUN run ${SIXMAT_DATA}/diverging_roller.toml --out ${SIXMAT_APP_OUT}/diverging)
sixmat_app_test(bench.help CONTAINS "usage: sixmat bench accuracy" RUN bench --help)
sixmat_app_test(bench.accuracy_help CONTAINS "usage: sixmat bench accuracy WORLD.toml" RUN bench accuracy --help)
sixmat_app_test(bench.stability_help CONTAINS "usage: sixmat bench stability WORLD.toml" RUN bench stability --help)
sixmat_app_test(usage.bench_unknown CODE 2 CONTAINS "unknown bench 'speed'" RUN bench speed)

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
# The system's reason, and for a relative path the folder it was resolved from.
sixmat_app_test(missing_file.reason CODE 2
  CONTAINS "${SIXMAT_APP_OUT}/no_such_world.toml: cannot open the world file (No such file or directory)"
  RUN check ${SIXMAT_APP_OUT}/no_such_world.toml)
sixmat_app_test(missing_file.relative CODE 2
  CONTAINS "no_such_world.toml: cannot open the world file (No such file or directory): the path is relative to the folder ${CMAKE_CURRENT_BINARY_DIR}"
  RUN check no_such_world.toml)

# --- entities and no terrain: a warning, the run goes on ----------------------
sixmat_app_test(no_terrain.check CONTAINS "sixmat: warning: ${SIXMAT_DATA}/good_methods_rk4_step.toml: no terrain: the entities fall freely"
  RUN check ${SIXMAT_DATA}/good_methods_rk4_step.toml)
sixmat_app_test(no_terrain.run CONTAINS "no terrain: the entities fall freely"
  RUN run ${SIXMAT_DATA}/good_methods_rk4_step.toml --steps 2 --quiet --out ${SIXMAT_APP_OUT}/no_terrain)
sixmat_app_test(no_terrain.not_with_terrain LACKS "no terrain" RUN check ${SIXMAT_GOOD_WORLD})

# --- SIGINT: whole frames, outputs flushed, exit 130 ---------------------------
add_test(NAME app.interrupt.whole_frames
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/interrupt_test.sh ${SIXMAT_BIN} ${SIXMAT_DATA}/good_interrupt.toml
          ${CMAKE_CURRENT_BINARY_DIR}/out_reliability/interrupt)
set_tests_properties(app.interrupt.whole_frames PROPERTIES TIMEOUT 60
  ENVIRONMENT_MODIFICATION "SIXMAT_PLUGIN_PATH=unset:")

# The reliability tests below write under their own folder: app.state.clean
# empties SIXMAT_APP_OUT while tests run in parallel.
set(SIXMAT_REL_OUT ${CMAKE_CURRENT_BINARY_DIR}/out_reliability)

# --- plugin faults: stopped at the boundary, located ----------
# tests/data/fault_<fault>.toml run with the test-only faulty plugin
# (tests/composite/faulty_plugin/faulty.cc): exit status and the message's words.
set(SIXMAT_FAULTY_DIR $<TARGET_FILE_DIR:sixmat_test_faulty>)
set(SIXMAT_FAULTS
  "nan_react|1|during step 3 (from 2 steps done to 3): entity 'bad' (plugin faulty) particle 2 (global 2): R (from the plugin's React) is not finite"
  "nan_remember|1|during step 3 (from 2 steps done to 3): entity 'bad' (plugin faulty) particle 2 (global 2): memory (from the plugin's Remember) is not finite"
  "overflow_react|1|during step 2 (from 1 step done to 2): entity 'bad' (plugin faulty) particle 2 (global 2): velocity is not finite"
  "throw_react|1|during step 3 (from 2 steps done to 3): entity 'bad' (plugin faulty): React threw: React gave up"
  "throw_remember|1|during step 3 (from 2 steps done to 3): entity 'bad' (plugin faulty): Remember threw: Remember lost count"
  "throw_create|2|create refused to work"
  "throw_initial|2|entity 'bad' (plugin faulty): initial_state threw: no initial state today"
  "nan_initial|2|entity 'bad' (plugin faulty) particle 2: initial position is not finite"
  "bad_damping|2|entity 'bad' (plugin faulty) particle 2: damping 1.500000 is not in [0, 1]"
  "throw_observable|1|at step 0: entity 'bad' (plugin faulty): observable 'load' threw: observable broke"
  "nan_observable|1|at step 0: entity 'bad' (plugin faulty): observable 'load' is not finite"
  "throw_overlay|1|at step 10: entity 'bad' (plugin faulty): overlay 0 threw: overlay broke")
foreach(entry IN LISTS SIXMAT_FAULTS)
  string(REPLACE "|" ";" parts "${entry}")
  list(GET parts 0 fault)
  list(GET parts 1 code)
  list(GET parts 2 words)
  sixmat_app_test(fault.${fault} CODE ${code} CONTAINS "${words}"
    RUN run ${SIXMAT_DATA}/fault_${fault}.toml --quiet --out ${SIXMAT_REL_OUT}/fault/${fault}
        --plugin-path ${SIXMAT_FAULTY_DIR})
endforeach()
file(GLOB SIXMAT_FAULT_DATA RELATIVE ${SIXMAT_DATA} CONFIGURE_DEPENDS ${SIXMAT_DATA}/fault_*.toml)
foreach(file IN LISTS SIXMAT_FAULT_DATA)
  string(REGEX REPLACE "^fault_(.*)\\.toml$" "\\1" fault "${file}")
  if(NOT TEST app.fault.${fault})
    message(SEND_ERROR "tests/data/${file} has no entry in SIXMAT_FAULTS")
  endif()
endforeach()

# --- checkpoints: resumed = uninterrupted, bit for bit -----------
# worlds/inchworm_flat.toml (trajectory) and the Roller and menagerie scenes
# of worlds/ with every kind of output, made small (tests/data/good_resume_*).
# Inchworm and menagerie split on a frame boundary, Roller off it (the
# closing frame of the first part is cut off again on resume).
foreach(entry "inchworm_flat|worlds/inchworm_flat.toml|2000|1000"
              "roller|tests/data/good_resume_roller.toml|2000|1010"
              "menagerie|tests/data/good_resume_menagerie.toml|2000|1000")
  string(REPLACE "|" ";" parts "${entry}")
  list(GET parts 0 world)
  list(GET parts 1 file)
  list(GET parts 2 total)
  list(GET parts 3 split)
  add_test(NAME app.checkpoint.resume_identical.${world}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/checkpoint_resume_test.sh ${SIXMAT_BIN}
            ${PROJECT_SOURCE_DIR}/${file} ${SIXMAT_REL_OUT}/resume_${world} ${total} ${split})
  set_tests_properties(app.checkpoint.resume_identical.${world} PROPERTIES TIMEOUT 300
    ENVIRONMENT_MODIFICATION "SIXMAT_PLUGIN_PATH=unset:")
endforeach()

# Refusals of files that are no usable checkpoint (tests/data/checkpoint_*.ckpt,
# made byte by byte: docs/checkpoints.md gives the layout).
set(SIXMAT_BAD_CHECKPOINTS
  "bad_magic|not a sixmat checkpoint (it does not start with SIXMATCK)"
  "bad_version|checkpoint format version 99, but this sixmat reads version 2"
  "other_byte_order|written on a machine of the other byte order"
  "short_header|truncated: 12 bytes, shorter than the 32-byte header"
  "truncated|truncated: 96 bytes of the 1032 its header announces"
  "corrupted|corrupted: the checksum of its contents does not match its header"
  "damaged_section|damaged: expected the meta section, found tag 7"
  # Found by fuzz/resume_fuzz.cc: 0 moving particles (a null Eigen buffer met
  # memcpy, undefined behaviour under UBSan), then the state's bytes left over.
  "no_moving_particles|the state section is damaged: 5688 bytes left over")
foreach(entry IN LISTS SIXMAT_BAD_CHECKPOINTS)
  string(REPLACE "|" ";" parts "${entry}")
  list(GET parts 0 stem)
  list(GET parts 1 words)
  sixmat_app_test(checkpoint.refuses_${stem} CODE 2
    CONTAINS "sixmat: error: ${SIXMAT_DATA}/checkpoint_${stem}.ckpt: ${words}"
    RUN resume ${SIXMAT_DATA}/checkpoint_${stem}.ckpt --quiet)
endforeach()
file(GLOB SIXMAT_CKPT_DATA RELATIVE ${SIXMAT_DATA} CONFIGURE_DEPENDS ${SIXMAT_DATA}/checkpoint_*.ckpt)
foreach(file IN LISTS SIXMAT_CKPT_DATA)
  string(REGEX REPLACE "^checkpoint_(.*)\\.ckpt$" "\\1" stem "${file}")
  if(NOT TEST app.checkpoint.refuses_${stem})
    message(SEND_ERROR "tests/data/${file} has no entry in SIXMAT_BAD_CHECKPOINTS")
  endif()
endforeach()
# Refusals that need a real checkpoint: another world, another plugin
# version or build, a real file cut short or with one byte flipped, a
# trajectory replaced since the checkpoint.
add_test(NAME app.checkpoint.refusals
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/checkpoint_refusals_test.sh ${SIXMAT_BIN} ${SIXMAT_DATA}
          ${SIXMAT_REL_OUT}/checkpoint_refusals ${SIXMAT_FAULTY_DIR} $<TARGET_FILE_DIR:sixmat_test_faulty_v2>)
set_tests_properties(app.checkpoint.refusals PROPERTIES TIMEOUT 60
  ENVIRONMENT_MODIFICATION "SIXMAT_PLUGIN_PATH=unset:")
# A resume that finds nothing beside its checkpoint names the run's --out.
add_test(NAME app.checkpoint.out_hint
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/checkpoint_out_hint_test.sh ${SIXMAT_BIN} ${SIXMAT_DATA}/good_trajectory.toml
          ${SIXMAT_REL_OUT}/checkpoint_out_hint)
set_tests_properties(app.checkpoint.out_hint PROPERTIES TIMEOUT 60
  ENVIRONMENT_MODIFICATION "SIXMAT_PLUGIN_PATH=unset:")
sixmat_app_test(help.resume CONTAINS "usage: sixmat resume" RUN resume --help)
sixmat_app_test(usage.checkpoint_every_alone CODE 2 CONTAINS "--checkpoint-every needs --checkpoint FILE"
  RUN run ${SIXMAT_GOOD_WORLD} --checkpoint-every 5)
sixmat_app_test(checkpoint.missing_file CODE 2
  CONTAINS "sixmat: error: ${SIXMAT_REL_OUT}/no_such.ckpt: cannot open the checkpoint"
  RUN resume ${SIXMAT_REL_OUT}/no_such.ckpt)
# --- SIGTERM with checkpointing on: valid outputs, a checkpoint that resumes ----------
add_test(NAME app.interrupt.checkpoint_resumes
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/interrupt_checkpoint_test.sh ${SIXMAT_BIN}
          ${SIXMAT_DATA}/good_interrupt_checkpoint.toml ${SIXMAT_REL_OUT}/interrupt_checkpoint)
set_tests_properties(app.interrupt.checkpoint_resumes PROPERTIES TIMEOUT 300
  ENVIRONMENT_MODIFICATION "SIXMAT_PLUGIN_PATH=unset:")

# --- valgrind memcheck on a short run and a resume (not under the sanitizers) -------
find_program(SIXMAT_VALGRIND valgrind)
if(CMAKE_CXX_FLAGS MATCHES "-fsanitize")
  # ASan's shadow memory and valgrind cannot share a process.
elseif(SIXMAT_VALGRIND)
  # Every plugin: Inchworm and terrain, the Roller with a picture and an animation.
  add_test(NAME app.valgrind.memcheck
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/valgrind_test.sh ${SIXMAT_BIN} ${SIXMAT_REL_OUT}/valgrind
            ${PROJECT_SOURCE_DIR}/tests/valgrind.supp ${PROJECT_SOURCE_DIR}/worlds/inchworm_flat.toml
            ${PROJECT_SOURCE_DIR}/tests/reliability/data/roller_animation.toml)
  set_tests_properties(app.valgrind.memcheck PROPERTIES LABELS valgrind TIMEOUT 300
    ENVIRONMENT_MODIFICATION "SIXMAT_PLUGIN_PATH=unset:")
else()
  message(WARNING "valgrind not found (scripts/setup.sh installs it): app.valgrind.memcheck not added")
endif()

# --- output paths stay under --out unless --allow-any-path --------
foreach(entry
    "absolute_trajectory|10:14|output path '/tmp/sixmat_path_test/escaped.xyz' is absolute; outputs go under --out"
    "dotdot_metrics|10:11|output path '../escaped.csv' leaves the output folder with '..'"
    "dotdot_image|10:9|output path '../escaped.png' leaves the output folder with '..'")
  string(REPLACE "|" ";" parts "${entry}")
  list(GET parts 0 stem)
  list(GET parts 1 place)
  list(GET parts 2 words)
  sixmat_app_test(path.refuses_${stem} CODE 2
    CONTAINS "sixmat: error: ${SIXMAT_DATA}/path_${stem}.toml:${place}: ${words}"
    RUN run ${SIXMAT_DATA}/path_${stem}.toml --quiet --out ${SIXMAT_REL_OUT}/paths/inner)
endforeach()
file(GLOB SIXMAT_PATH_DATA RELATIVE ${SIXMAT_DATA} CONFIGURE_DEPENDS ${SIXMAT_DATA}/path_*.toml)
foreach(file IN LISTS SIXMAT_PATH_DATA)
  string(REGEX REPLACE "^path_(.*)\\.toml$" "\\1" stem "${file}")
  if(NOT TEST app.path.refuses_${stem})
    message(SEND_ERROR "tests/data/${file} has no path.refuses_ entry")
  endif()
endforeach()
sixmat_app_test(path.allowed_with_flag LACKS "error"
  RUN run ${SIXMAT_DATA}/path_dotdot_metrics.toml --quiet --allow-any-path --out ${SIXMAT_REL_OUT}/paths/inner)
sixmat_app_test(checkpoint.folder_missing CODE 2
  CONTAINS "no_such_folder/run.ckpt: the checkpoint's folder" "does not exist"
  RUN run ${SIXMAT_GOOD_WORLD} --quiet --steps 1 --out ${SIXMAT_REL_OUT}/ckfolder
      --checkpoint ${SIXMAT_REL_OUT}/no_such_folder/run.ckpt)

# --- -h and --help on every subcommand: exit 0 with its usage ----------------
foreach(cmd run resume check plugins render bench view serve sweep conform new-plugin)
  sixmat_app_test(help_short_${cmd} CONTAINS "usage: sixmat ${cmd}" RUN ${cmd} -h)
  sixmat_app_test(help_long_${cmd} CONTAINS "usage: sixmat ${cmd}" RUN ${cmd} --help)
endforeach()
# ... and every one the top-level help lists, so none can be left out.
add_test(NAME app.help_every_listed_command
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/help_every_command_test.sh $<TARGET_FILE:sixmat>)
foreach(kind accuracy stability)
  sixmat_app_test(help_short_bench_${kind} CONTAINS "usage: sixmat bench ${kind}" RUN bench ${kind} -h)
endforeach()
sixmat_app_test(help_top_lists_every_command CONTAINS "  run " "  resume " "  check " "  plugins " "  render " "  bench "
  RUN --help)
# Help wins over a missing or bad argument.
sixmat_app_test(help_with_bad_arguments CONTAINS "usage: sixmat run" RUN run --no-such-option -h)
# Short forms: -n steps, -q quiet, -o out, -t threads.
sixmat_app_test(short_options_run RUN run ${SIXMAT_GOOD_WORLD} -n 3 -q -t 1 -o ${SIXMAT_APP_OUT}/short_options)
sixmat_app_test(short_option_value_attached RUN run ${SIXMAT_GOOD_WORLD} -n3 -q -o ${SIXMAT_APP_OUT}/short_attached)

# --- honest metrics on the runs quoted in docs/pictures.md (progress, on the terrain) -------
add_test(NAME app.metrics.quoted_runs
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/metrics_runs_test.sh ${SIXMAT_BIN} ${SIXMAT_DATA}
          ${SIXMAT_REL_OUT}/metrics_runs)
set_tests_properties(app.metrics.quoted_runs PROPERTIES TIMEOUT 120
  ENVIRONMENT_MODIFICATION "SIXMAT_PLUGIN_PATH=unset:")

# --- animations: cap, MP4 and GIF, frames removed or kept, no ffmpeg, SIGINT ------
add_test(NAME app.animation.video_by_default
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/animation_test.sh ${SIXMAT_BIN} ${SIXMAT_DATA}
          ${SIXMAT_REL_OUT}/animation)
set_tests_properties(app.animation.video_by_default PROPERTIES TIMEOUT 240
  ENVIRONMENT_MODIFICATION "SIXMAT_PLUGIN_PATH=unset:")
if(CMAKE_CXX_FLAGS MATCHES "-fsanitize=address")
  set_property(TEST app.animation.video_by_default APPEND PROPERTY ENVIRONMENT SIXMAT_SANITIZED=1)
endif()

# --- counts in check and the run summary: plural forms, bonds once, short listings ----
sixmat_add_test(app_summary_counts_test SOURCES summary_counts_test.cc
  ${PROJECT_SOURCE_DIR}/apps/sixmat/entity_listing.cc)
target_include_directories(app_summary_counts_test PRIVATE ${PROJECT_SOURCE_DIR}/apps/sixmat)
add_dependencies(app_summary_counts_test sixmat)  # and so the plugins of the build tree
sixmat_app_test(check.counts_bonds_once
  CONTAINS "ok: 2 entities (124 moving particles), 1 terrain (3600 static particles), 940 bonds\n"
           "  plugin inchworm: 2 entities, 124 moving particles, 940 bonds\n"
  LACKS "1880" "entity worm_a"
  RUN check ${SIXMAT_GOOD_WORLD})
sixmat_app_test(check.per_entity
  CONTAINS "  entity worm_a (plugin inchworm): 62 moving particles, 470 bonds\n"
           "  entity worm_b (plugin inchworm): 62 moving particles, 470 bonds\n"
  RUN check ${SIXMAT_GOOD_WORLD} --per-entity)
sixmat_app_test(run.summary_one_step CONTAINS ": 1 step (t = 0.01)" ", 1 thread\n"
  "per evaluation 940 bonds (1880 pairs i, j: each from both ends) + " LACKS ": 1 steps"
  RUN run ${SIXMAT_GOOD_WORLD} --steps 1 --threads 1 --out ${SIXMAT_REL_OUT}/one_step)
# A crowd of 1,100 entities (worlds/crowd_1000.toml): a bounded summary,
# every entity with --per-entity.
add_test(NAME app.summary.large_world
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/large_summary_test.sh ${SIXMAT_BIN}
          ${PROJECT_SOURCE_DIR}/worlds/crowd_1000.toml ${CMAKE_CURRENT_BINARY_DIR}/out_summary)
set_tests_properties(app.summary.large_world PROPERTIES TIMEOUT 120
  ENVIRONMENT_MODIFICATION "SIXMAT_PLUGIN_PATH=unset:")

# --- bash completion: commands, options, file names; every -h option offered --------
add_test(NAME app.completion.bash
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/completion_test.sh ${SIXMAT_BIN}
          ${PROJECT_SOURCE_DIR}/scripts/completion/sixmat.bash ${CMAKE_CURRENT_BINARY_DIR}/out_completion)
set_tests_properties(app.completion.bash PROPERTIES TIMEOUT 60 ENVIRONMENT_MODIFICATION "SIXMAT_PLUGIN_PATH=unset:")

# --- a divergence after leaving the terrain says so first ---------------------------
# The Roller run past the end of roller_flat (it leaves the road at step
# 1,948, then its drive spins the wheels apart in the void), outputs off.
sixmat_app_test(roller_flat_past_the_end CODE 1
  MATCH "runtime failure: entity 'roller' left the terrain at step [0-9,]+; then during step [0-9]+ "
  RUN run ${PROJECT_SOURCE_DIR}/worlds/roller_flat.toml --steps 3000 --quiet
      --out ${CMAKE_CURRENT_BINARY_DIR}/roller_flat_past_the_end
      --set "output.trajectory=\"\"" --set "output.image=\"\"" --set "output.metrics=\"\""
      --set "output.plots=\"\"" --set "output.animation=\"\"")
