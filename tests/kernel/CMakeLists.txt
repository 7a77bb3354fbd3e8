# Kernel tests: the fast kernel against its slow twins in tests/support
# (dense reference, brute-force terrain queries) and against hand-derived cases.
sixmat_add_test(kernel_dense_twin_test SOURCES dense_twin_test.cc)
sixmat_add_test(kernel_analytic_test SOURCES analytic_test.cc)
sixmat_add_test(kernel_terrain_grid_test SOURCES terrain_grid_test.cc)
sixmat_add_test(kernel_determinism_test SOURCES determinism_test.cc)
sixmat_add_test(kernel_twin_columns_test SOURCES twin_columns_test.cc)
sixmat_add_test(kernel_contacts_ahead_test SOURCES contacts_ahead_test.cc)
sixmat_add_test(kernel_invariants_test SOURCES invariants_test.cc)
sixmat_add_test(kernel_plugin_faults_test SOURCES plugin_faults_test.cc)
sixmat_add_test(kernel_checkpoint_test SOURCES checkpoint_test.cc)
sixmat_add_test(kernel_broad_phase_test SOURCES broad_phase_test.cc)
sixmat_add_test(kernel_entity_nearness_test SOURCES entity_nearness_test.cc)
sixmat_add_test(kernel_row_parts_test SOURCES row_parts_test.cc)
sixmat_add_test(kernel_bond_lanes_test SOURCES bond_lanes_test.cc)
sixmat_add_test(kernel_listed_bonds_test SOURCES listed_bonds_test.cc)
sixmat_add_test(kernel_simd_variants_test SOURCES simd_variants_test.cc)

# The dense-twin and lane tests again under each SIMD variant the kernel
# carries (SIXMAT_SIMD); on a CPU without one, its tests are skipped (the
# kernel refuses the variant: "this CPU lacks ...").
foreach(variant baseline avx2 avx512)
  foreach(twin kernel_dense_twin_test kernel_bond_lanes_test)
    gtest_discover_tests(${twin} TEST_PREFIX "simd_${variant}." DISCOVERY_TIMEOUT 60
      PROPERTIES TIMEOUT 300 ENVIRONMENT "SIXMAT_SIMD=${variant}" SKIP_REGULAR_EXPRESSION "this CPU lacks")
  endforeach()
endforeach()
