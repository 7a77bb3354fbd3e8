# Visualisation tests: trajectories read back (sixmat's reader and
# ASE), pictures read back as PNG, metrics, plots and animation frames.
if(TARGET sixmat_viz)
  sixmat_add_test(viz_xyz_test SOURCES xyz_test.cc LIBS sixmat_viz)
  sixmat_add_test(viz_render_test SOURCES render_test.cc LIBS sixmat_viz)
  sixmat_add_test(viz_outputs_test SOURCES outputs_test.cc LIBS sixmat_viz)
endif()

# ASE (Debian's python3-ase, so Debian's python: the PATH's python3 may be a
# virtual environment without it) reads `sixmat run`'s trajectories: velocities
# through get_velocities(), the same particle count in every frame.
set(SIXMAT_PYTHON /usr/bin/python3 CACHE FILEPATH "Python with ASE for tests/viz/ase_read_test.py")
if(TARGET sixmat)
  add_test(NAME viz.ase_reads_trajectories
    COMMAND ${SIXMAT_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/ase_read_test.py $<TARGET_FILE:sixmat>
            ${PROJECT_SOURCE_DIR}/tests/data ${CMAKE_CURRENT_BINARY_DIR}/out_ase)
  set_tests_properties(viz.ase_reads_trajectories PROPERTIES TIMEOUT 120
    ENVIRONMENT_MODIFICATION "SIXMAT_PLUGIN_PATH=unset:")
endif()

# NetCDF trajectories read by python3-netcdf4 and ASE's NetCDFTrajectory, to
# the bits of --dump-state, and whole across a signal and a resume.
if(TARGET sixmat)
  add_test(NAME viz.netcdf_trajectories
    COMMAND ${SIXMAT_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/netcdf_read_test.py $<TARGET_FILE:sixmat>
            ${PROJECT_SOURCE_DIR}/tests/data ${CMAKE_CURRENT_BINARY_DIR}/out_netcdf)
  set_tests_properties(viz.netcdf_trajectories PROPERTIES TIMEOUT 120
    ENVIRONMENT_MODIFICATION "SIXMAT_PLUGIN_PATH=unset:")
endif()

# The metrics' long layout and the units sidecars of metrics and sweep tables.
if(TARGET sixmat)
  add_test(NAME viz.metrics_layouts
    COMMAND ${SIXMAT_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/metrics_layout_test.py $<TARGET_FILE:sixmat>
            ${PROJECT_SOURCE_DIR}/tests/data ${PROJECT_SOURCE_DIR}/tests/sweep/data
            ${CMAKE_CURRENT_BINARY_DIR}/out_metrics_layouts)
  set_tests_properties(viz.metrics_layouts PROPERTIES TIMEOUT 120
    ENVIRONMENT_MODIFICATION "SIXMAT_PLUGIN_PATH=unset:")
endif()
