# Visualisation tests: trajectories read back (sixmat's reader and
# ASE), pictures read back as PNG, metrics, plots and animation frames.
if(TARGET sixmat_viz)
  sixmat_add_test(viz_xyz_test SOURCES xyz_test.cc LIBS sixmat_viz)
  sixmat_add_test(viz_render_test SOURCES render_test.cc LIBS sixmat_viz)
  sixmat_add_test(viz_outputs_test SOURCES outputs_test.cc LIBS sixmat_viz)
endif()

# Scripts run by Debian's python (python3-ase, python3-netcdf4: the PATH's
# python3 may be a virtual environment without them) that read `sixmat run`'s
# outputs as users' tools do. Each takes SIXMAT DATA [more] OUTDIR.
set(SIXMAT_PYTHON /usr/bin/python3 CACHE FILEPATH "Python with ASE and netCDF4 for tests/viz/*.py")
if(TARGET sixmat)
  set(data ${PROJECT_SOURCE_DIR}/tests/data)
  foreach(spec
      # ASE reads the XYZ trajectories (velocities, species per part, ids);
      # the header against the names OVITO's importer maps.
      "ase_reads_trajectories|ase_read_test.py|${data}"
      # NetCDF read by python3-netcdf4 and ASE's NetCDFTrajectory, to the bits
      # of --dump-state, and whole across a signal and a resume.
      "netcdf_trajectories|netcdf_read_test.py|${data}"
      # The metrics' long layout; the units sidecars of metrics and sweep tables.
      "metrics_layouts|metrics_layout_test.py|${data}|${PROJECT_SOURCE_DIR}/tests/sweep/data")
    string(REPLACE "|" ";" parts "${spec}")
    list(POP_FRONT parts name script)
    add_test(NAME viz.${name}
      COMMAND ${SIXMAT_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/${script} $<TARGET_FILE:sixmat>
              ${parts} ${CMAKE_CURRENT_BINARY_DIR}/out_${name})
    set_tests_properties(viz.${name} PROPERTIES TIMEOUT 120
      ENVIRONMENT_MODIFICATION "SIXMAT_PLUGIN_PATH=unset:")
  endforeach()
endif()
