sixmat_add_test(terrain_plugin_test
  SOURCES rough_road_test.cc flat_test.cc params_test.cc
  LIBS sixmat_terrain_core)

# Loads the built .so, so it must exist first.
sixmat_add_test(terrain_plugin_dll_test SOURCES dll_test.cc)
add_dependencies(terrain_plugin_dll_test sixmat_terrain)
