# Floor 3, files of a run: checkpoints and trajectories.
file(GLOB SIXMAT_IO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(sixmat_io STATIC ${SIXMAT_IO_SOURCES})
target_include_directories(sixmat_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# NetCDF trajectories (netcdf_trajectory.h): Debian's libnetcdf-dev, C API.
find_package(PkgConfig REQUIRED)
pkg_check_modules(NETCDF REQUIRED IMPORTED_TARGET netcdf)
target_link_libraries(sixmat_io PUBLIC sixmat_scene PRIVATE PkgConfig::NETCDF)
target_compile_definitions(sixmat_io PRIVATE SIXMAT_VERSION="${PROJECT_VERSION}")
