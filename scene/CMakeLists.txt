# Floor 2, the world file: TOML read into a checked definition, its limits
# and errors, plugin loading; builds the definition into a kernel World.
file(GLOB SIXMAT_SCENE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(sixmat_scene STATIC ${SIXMAT_SCENE_SOURCES})
target_include_directories(sixmat_scene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sixmat_scene PUBLIC sixmat_kernel sixmat_support sixmat_formula tomlplusplus::tomlplusplus ${CMAKE_DL_LIBS})
target_compile_definitions(sixmat_scene PRIVATE
  SIXMAT_BUILD_PLUGIN_DIR="${SIXMAT_BUILD_PLUGIN_DIR}"
  SIXMAT_BUILD_TREE="${CMAKE_BINARY_DIR}"
  SIXMAT_PLUGIN_INSTALL_SUBDIR="${SIXMAT_PLUGIN_INSTALL_DIR}"
  SIXMAT_VERSION="${PROJECT_VERSION}")
