# sixmat_add_plugin(<name> SOURCES <files...>)
# Builds libsixmat_<name>.so, the form the loader looks for (docs/writing_a_plugin.md section 6),
# into the build tree's plugin folder, and installs it. It links with
# --no-undefined (SixmatPluginLink.cmake).
#
# register.cc (the BOOST_DLL_ALIAS export, nothing else) goes into the shared
# library only; every other source also forms the static library
# sixmat_<name>_core, which tests link to reach the plugin's classes and its
# descriptor directly.
include(${CMAKE_CURRENT_LIST_DIR}/SixmatPluginLink.cmake)

function(sixmat_add_plugin name)
  cmake_parse_arguments(ARG "" "" "SOURCES" ${ARGN})
  set(core_sources ${ARG_SOURCES})
  list(FILTER core_sources EXCLUDE REGEX "register\\.cc$")
  set(register_sources ${ARG_SOURCES})
  list(FILTER register_sources INCLUDE REGEX "register\\.cc$")
  add_library(sixmat_${name}_core STATIC ${core_sources})
  target_link_libraries(sixmat_${name}_core PUBLIC sixmat::plugin_api)
  target_include_directories(sixmat_${name}_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  set_target_properties(sixmat_${name}_core PROPERTIES
    CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON POSITION_INDEPENDENT_CODE ON)
  add_library(sixmat_${name} MODULE ${register_sources})
  target_link_libraries(sixmat_${name} PRIVATE sixmat_${name}_core)
  sixmat_plugin_link_options(sixmat_${name})
  set_target_properties(sixmat_${name} PROPERTIES
    PREFIX "lib"
    OUTPUT_NAME "sixmat_${name}"
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON
    LIBRARY_OUTPUT_DIRECTORY ${SIXMAT_BUILD_PLUGIN_DIR})
  install(TARGETS sixmat_${name} LIBRARY DESTINATION ${SIXMAT_PLUGIN_INSTALL_DIR})
endfunction()
