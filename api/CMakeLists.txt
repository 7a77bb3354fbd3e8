# libsixmat: the application API of include/sixmat/simulation.h over the
# floors below, which it links privately: its users see the public headers
# only.
file(GLOB SIXMAT_API_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(sixmat_api SHARED ${SIXMAT_API_SOURCES})
add_library(sixmat::sixmat ALIAS sixmat_api)
set_target_properties(sixmat_api PROPERTIES OUTPUT_NAME sixmat EXPORT_NAME sixmat
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
target_link_libraries(sixmat_api PUBLIC sixmat_plugin_api PRIVATE sixmat_io sixmat_analysis)
target_compile_definitions(sixmat_api PRIVATE SIXMAT_VERSION="${PROJECT_VERSION}")
install(TARGETS sixmat_api EXPORT sixmatTargets LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
