# Speed figures of the kernel (issue 2, "Speed"). The scenes and the dense
# twin live in the test-support library, so bench/ is added after tests/.
if(NOT TARGET sixmat_test_support)
  message(STATUS "bench: sixmat_test_support not built (SIXMAT_BUILD_TESTS=OFF?); skipping benchmarks")
  return()
endif()

# kernel_bench: Google Benchmark program; ends with a Markdown summary table
# whose ratios (kernel / dense twin) come from the same run.
add_executable(kernel_bench kernel_bench.cc)
target_link_libraries(kernel_bench PRIVATE sixmat::kernel sixmat_test_support benchmark::benchmark)

# chain_steps: exactly N steps of a scene, for callgrind (instructions per step).
add_executable(chain_steps chain_steps.cc)
target_link_libraries(chain_steps PRIVATE sixmat::kernel sixmat_test_support)
