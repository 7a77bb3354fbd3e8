# The installed SDK: public headers, the CMake package (find_package(sixmat)),
# the worlds (share/sixmat/worlds) and the documents (share/doc/sixmat).
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/sixmat DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS sixmat_plugin_api EXPORT sixmatTargets)
install(EXPORT sixmatTargets NAMESPACE sixmat:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/sixmat)
include(CMakePackageConfigHelpers)
set(SIXMAT_INSTALL_EXECUTABLE ${CMAKE_INSTALL_BINDIR}/sixmat)
set(SIXMAT_INSTALL_DATA_DIR ${CMAKE_INSTALL_DATADIR}/sixmat)
configure_package_config_file(${CMAKE_CURRENT_SOURCE_DIR}/sixmatConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/sixmatConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/sixmat
  PATH_VARS SIXMAT_PLUGIN_INSTALL_DIR SIXMAT_INSTALL_EXECUTABLE SIXMAT_INSTALL_DATA_DIR)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/sixmatConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/sixmatConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/sixmatConfigVersion.cmake
  ${CMAKE_CURRENT_SOURCE_DIR}/SixmatPluginTests.cmake
  ${CMAKE_CURRENT_SOURCE_DIR}/SixmatPluginLink.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/sixmat)
# The shipped worlds and the documents (with the examples of docs/examples/).
install(DIRECTORY ${PROJECT_SOURCE_DIR}/worlds/ DESTINATION ${CMAKE_INSTALL_DATADIR}/sixmat/worlds
  FILES_MATCHING PATTERN "*.toml")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR})
