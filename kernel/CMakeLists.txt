# The plugin API: headers only, what an entity or terrain plugin compiles against.
add_library(sixmat_plugin_api INTERFACE)
add_library(sixmat::plugin_api ALIAS sixmat_plugin_api)
target_include_directories(sixmat_plugin_api INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(sixmat_plugin_api INTERFACE Eigen3::Eigen Boost::headers)
target_compile_definitions(sixmat_plugin_api INTERFACE BOOST_DLL_USE_STD_FS)
target_compile_features(sixmat_plugin_api INTERFACE cxx_std_20)
set_target_properties(sixmat_plugin_api PROPERTIES EXPORT_NAME plugin_api)

# The kernel: state, b, c, the static grid, the step, plugin loading, worlds.
file(GLOB SIXMAT_KERNEL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cc)
add_library(sixmat_kernel STATIC ${SIXMAT_KERNEL_SOURCES})
add_library(sixmat::kernel ALIAS sixmat_kernel)
target_include_directories(sixmat_kernel PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(sixmat_kernel PUBLIC sixmat_plugin_api tomlplusplus::tomlplusplus
  Threads::Threads ${CMAKE_DL_LIBS})
target_compile_definitions(sixmat_kernel PUBLIC
  SIXMAT_BUILD_PLUGIN_DIR="${SIXMAT_BUILD_PLUGIN_DIR}"
  SIXMAT_PLUGIN_INSTALL_SUBDIR="${SIXMAT_PLUGIN_INSTALL_DIR}"
  SIXMAT_VERSION="${PROJECT_VERSION}")
if(SIXMAT_VALIDATE)
  target_compile_definitions(sixmat_kernel PUBLIC SIXMAT_VALIDATE=1)
endif()

install(DIRECTORY include/sixmat DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS sixmat_plugin_api EXPORT sixmatTargets)
install(EXPORT sixmatTargets NAMESPACE sixmat:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/sixmat)
include(CMakePackageConfigHelpers)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/sixmatConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/sixmatConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/sixmat
  PATH_VARS SIXMAT_PLUGIN_INSTALL_DIR)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/sixmatConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/sixmatConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/sixmatConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/sixmat)

# The pair terms of bonds.cc divide unconditionally and discard the 0/0 of a
# coincident pair with a select; -fno-trapping-math lets GCC vectorise that
# (FP exceptions are masked anyway). It changes no computed value: every
# operation stays an IEEE operation in the formula's order.
set_source_files_properties(src/bonds.cc PROPERTIES COMPILE_OPTIONS -fno-trapping-math)
