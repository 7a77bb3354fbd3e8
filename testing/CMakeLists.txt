# The SDK's test helpers, installed with it (docs/writing_a_plugin.md section 5):
#   sixmat_dense_twin  the dense twin (sixmat/testing/dense_twin.h) over the plugin headers alone
#   sixmat_testing     one-entity worlds, fake contexts, state comparison (sixmat/testing.h),
#                      over libsixmat's public API only
add_library(sixmat_dense_twin STATIC dense_twin.cc brute_force_moving.cc)
add_library(sixmat::dense_twin ALIAS sixmat_dense_twin)
target_link_libraries(sixmat_dense_twin PUBLIC sixmat_plugin_api)
set_target_properties(sixmat_dense_twin PROPERTIES EXPORT_NAME dense_twin)

add_library(sixmat_testing STATIC one_entity_world.cc fake_context.cc state_compare.cc)
add_library(sixmat::testing ALIAS sixmat_testing)
target_link_libraries(sixmat_testing PUBLIC sixmat_api sixmat_dense_twin)
set_target_properties(sixmat_testing PROPERTIES EXPORT_NAME testing)

install(TARGETS sixmat_dense_twin sixmat_testing EXPORT sixmatTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
