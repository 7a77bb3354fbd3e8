# sixmat_viz: what a run looks like. Extended XYZ reading, cameras, a Cairo
# renderer (PNG pictures and animation frames), line plots and the metrics CSV.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)

file(GLOB SIXMAT_VIZ_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(sixmat_viz STATIC ${SIXMAT_VIZ_SOURCES})
add_library(sixmat::viz ALIAS sixmat_viz)
target_include_directories(sixmat_viz PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# Cairo is public so that tests can read pictures back with it.
target_link_libraries(sixmat_viz PUBLIC sixmat::sixmat sixmat_support PkgConfig::CAIRO)

# The browser viewer's page and live protocol (no engine headers); the
# adapter viz/viewer_adapter.cc fills its data from worlds and trajectories.
add_subdirectory(viewer)
target_link_libraries(sixmat_viz PUBLIC sixmat_viewer)
