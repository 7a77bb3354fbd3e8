file(GLOB SIXMAT_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_executable(sixmat ${SIXMAT_APP_SOURCES})
# The public API (libsixmat and its headers) and the file floor (support/):
# the engine's own headers are not on this target's include path.
target_link_libraries(sixmat PRIVATE sixmat::sixmat sixmat_support sixmat_viz sixmat_conform sixmat_template)
# `sixmat sweep` (sweep_*.cc) goes through the public API: libsixmat.
if(TARGET sixmat_sweep)
  target_link_libraries(sixmat PRIVATE sixmat_sweep)
endif()
# sweep and conform run on libsixmat (lib/ beside bin/ when installed).
set_target_properties(sixmat PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin
  INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
# Plugins are loaded at run time; build them with the program.
sixmat_needs_product_plugins(sixmat)
install(TARGETS sixmat RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
target_compile_definitions(sixmat PRIVATE SIXMAT_VERSION="${PROJECT_VERSION}")
# bash completion (docs/command_line.md section 6), where
# bash-completion looks for it by the command's name.
install(FILES ${PROJECT_SOURCE_DIR}/scripts/completion/sixmat.bash
  DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions RENAME sixmat)
