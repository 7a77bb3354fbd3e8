# The sweep floor through the public API: sweep files and their errors, the
# runs' values, the table's cells, a result's bytes, and runs that end every
# way, bit for bit those of a lone simulation (tests/apps: against `sixmat run`).
if(NOT TARGET sixmat_sweep)
  return()
endif()
foreach(test sweep_file sweep_runs)
  sixmat_add_test(${test}_test SOURCES ${test}_test.cc LIBS sixmat_sweep)
  sixmat_needs_product_plugins(${test}_test)
endforeach()

# --- end to end: `sixmat sweep`, and --set on run, check and render --------------
if(NOT TARGET sixmat)
  return()
endif()
set(SIXMAT_SWEEP_DATA ${CMAKE_CURRENT_SOURCE_DIR}/data)
set(SIXMAT_SWEEP_OUT ${CMAKE_CURRENT_BINARY_DIR}/out)
set(SIXMAT_EXPECT ${CMAKE_COMMAND} -P ${PROJECT_SOURCE_DIR}/tests/apps/expect.cmake --)
set(SIXMAT_BIN $<TARGET_FILE:sixmat>)
set(SIXMAT_ROLLER_WORLD ${PROJECT_SOURCE_DIR}/worlds/roller_rough_road.toml)
# Only the build tree's plugins: nothing from the environment.
set(SIXMAT_SWEEP_ENV "SIXMAT_PLUGIN_PATH=unset:")

# sixmat_expect_test(<name> [CODE n] [CONTAINS text...] [LACKS text...] RUN <sixmat arguments...>)
function(sixmat_expect_test name)
  cmake_parse_arguments(ARG "" "CODE" "CONTAINS;LACKS;RUN" ${ARGN})
  if(NOT DEFINED ARG_CODE)
    set(ARG_CODE 0)
  endif()
  set(checks --code ${ARG_CODE})
  foreach(text IN LISTS ARG_CONTAINS)
    list(APPEND checks --contains "${text}")
  endforeach()
  foreach(text IN LISTS ARG_LACKS)
    list(APPEND checks --lacks "${text}")
  endforeach()
  add_test(NAME ${name} COMMAND ${SIXMAT_EXPECT} ${checks} --run ${SIXMAT_BIN} ${ARG_RUN})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT_MODIFICATION ${SIXMAT_SWEEP_ENV} TIMEOUT 120)
endfunction()

# --set KEY=VALUE on run, check and render: the file's checks, named by the override.
sixmat_expect_test(set.check_no_such_entity CODE 2
  CONTAINS "sixmat: error: --set entity.roler.yaw=5: no entity 'roler' (entities: roller)"
  RUN check ${SIXMAT_ROLLER_WORLD} --set entity.roler.yaw=5)
sixmat_expect_test(set.check_ok CONTAINS "ok: 1 entity (79 moving particles), 1 terrain (3600 static particles)"
  RUN check ${SIXMAT_ROLLER_WORLD} --set terrain.0.tiles=[2,1])
sixmat_expect_test(set.run_steps CONTAINS "roller_rough_road.toml: 3 steps (t = 0.015)"
  RUN run ${SIXMAT_ROLLER_WORLD} --set simulation.steps=3 --set simulation.time_step=0.005 --set output.trajectory=
      --set output.image= --set output.metrics= --set output.plots= --set output.animation= --out ${SIXMAT_SWEEP_OUT}/set)
sixmat_expect_test(set.run_bad_value CODE 2
  CONTAINS "sixmat: error: --set simulation.time_step=-1: 'time_step' must be positive, not -1"
  RUN run ${SIXMAT_ROLLER_WORLD} --set simulation.time_step=-1 --quiet)
sixmat_expect_test(set.run_unknown_key CODE 2
  CONTAINS "sixmat: error: --set entity.roller.rimm=paper: unknown key 'rimm' for plugin 'roller'"
  RUN run ${SIXMAT_ROLLER_WORLD} --set entity.roller.rimm=paper --quiet)
sixmat_expect_test(set.render_bad_override CODE 2
  CONTAINS "sixmat: error: --set terrain.1.shape=flat: no terrain '1' (terrains: 0)"
  RUN render ${SIXMAT_ROLLER_WORLD} --set terrain.1.shape=flat --out ${SIXMAT_SWEEP_OUT}/render.png --quiet)
sixmat_expect_test(set.render_world CONTAINS "render.png"
  RUN render ${SIXMAT_ROLLER_WORLD} --steps 2 --set entity.roller.yaw=10 --set output.animation=
      --out ${SIXMAT_SWEEP_OUT}/render.png)
sixmat_expect_test(set.usage_without_equals CODE 2 CONTAINS "--set expects KEY=VALUE"
  RUN run ${SIXMAT_ROLLER_WORLD} --set simulation.steps)
foreach(command run check render sweep)
  sixmat_expect_test(set.help_${command} CONTAINS "--set KEY=VALUE" RUN ${command} --help)
endforeach()

# sixmat sweep
sixmat_expect_test(sweep.help CONTAINS "usage: sixmat sweep SWEEP.toml" "mpirun -n K sixmat sweep" RUN sweep --help)
sixmat_expect_test(sweep.bad_file CODE 2
  CONTAINS "sixmat: error: ${SIXMAT_SWEEP_DATA}/bad_sweep.toml:3:11: 'combine' must be \"product\" or \"zip\""
           "sixmat: error: ${SIXMAT_SWEEP_DATA}/bad_sweep.toml:6:7: 'key' must be a path into the world"
  RUN sweep ${SIXMAT_SWEEP_DATA}/bad_sweep.toml --out ${SIXMAT_SWEEP_OUT}/bad)
sixmat_expect_test(sweep.bad_plot_column CODE 2
  CONTAINS "${SIXMAT_SWEEP_DATA}/bad_column.toml:4:1: x 'entity.roller.yaw' is no column of the table"
  RUN sweep ${SIXMAT_SWEEP_DATA}/bad_column.toml --out ${SIXMAT_SWEEP_OUT}/bad)
sixmat_expect_test(sweep.missing_file CODE 2 CONTAINS "no_such.toml: cannot open the sweep file"
  RUN sweep ${SIXMAT_SWEEP_OUT}/no_such.toml)
sixmat_expect_test(sweep.bad_world_path CODE 2
  CONTAINS "sixmat: error: ${SIXMAT_SWEEP_DATA}/bad_world_path.toml:3:9: 'world': cannot open the world file ${SIXMAT_SWEEP_DATA}/no_such_world.toml (No such file or directory)"
  RUN sweep ${SIXMAT_SWEEP_DATA}/bad_world_path.toml --out ${SIXMAT_SWEEP_OUT}/bad_world)
sixmat_expect_test(sweep.bad_set CODE 2 CONTAINS "--set expects KEY=VALUE"
  RUN sweep ${SIXMAT_SWEEP_DATA}/ends.toml --set oops)
sixmat_expect_test(sweep.list CONTAINS "sixmat run ${SIXMAT_SWEEP_DATA}/roller.toml --set simulation.time_step=0.029 --set entity.roller.position.0=38.75"
  RUN sweep ${SIXMAT_SWEEP_DATA}/ends.toml --list)
add_test(NAME sweep.rows_are_runs
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sweep_equals_runs_test.sh ${SIXMAT_BIN} ${SIXMAT_SWEEP_DATA}/ends.toml
          ${SIXMAT_SWEEP_OUT}/ends)
add_test(NAME sweep.interrupt_keeps_whole_rows
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sweep_interrupt_test.sh ${SIXMAT_BIN} ${SIXMAT_SWEEP_DATA}/long.toml
          ${SIXMAT_SWEEP_OUT}/interrupt)
set_tests_properties(sweep.rows_are_runs sweep.interrupt_keeps_whole_rows PROPERTIES TIMEOUT 300
  ENVIRONMENT_MODIFICATION ${SIXMAT_SWEEP_ENV})
if(SIXMAT_HAVE_MPI AND SIXMAT_MPIEXEC)
  # CI runs as root: OpenMPI refuses that unless told twice.
  add_test(NAME sweep.mpi_table_equals_one_process
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sweep_mpi_test.sh ${SIXMAT_MPIEXEC} ${SIXMAT_BIN}
            ${SIXMAT_SWEEP_DATA}/grid.toml ${SIXMAT_SWEEP_OUT}/mpi)
  # OpenMPI's components keep allocations past exit (unloaded before a leak
  # report, so they cannot be suppressed by name): no leak check here; the
  # one-process sweep tests check the sweep's own memory.
  set_tests_properties(sweep.mpi_table_equals_one_process PROPERTIES TIMEOUT 300
    ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;LSAN_OPTIONS=detect_leaks=0;ASAN_OPTIONS=detect_leaks=0"
    ENVIRONMENT_MODIFICATION ${SIXMAT_SWEEP_ENV})
else()
  message(STATUS "MPI not found: sweep.mpi_table_equals_one_process not added")
endif()
