# The file floor, internal and beside the kernel (docs/architecture.md): every
# file read (bounded, regular files only) and write (under the output folder,
# no link followed, atomic), the folder lock, the checkpoint byte codec, the
# error list, the override text. Not installed: each floor and door that reads or writes a file
# links it (scene, io, api, sweep, viz, apps, python).
file(GLOB SIXMAT_SUPPORT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(sixmat_support STATIC ${SIXMAT_SUPPORT_SOURCES})
target_include_directories(sixmat_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sixmat_support PUBLIC sixmat_plugin_api tomlplusplus::tomlplusplus)
