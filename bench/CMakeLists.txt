# Speed figures of the kernel. The scenes and the dense
# twin live in the test-support library, so bench/ is added after tests/.

# product_bench: the paper's scenes through the whole product as the public
# API runs them (libsixmat alone: sixmat::Simulation on the world files of
# worlds/, one thread). Ends with a Markdown summary table.
add_executable(product_bench product_bench.cc)
target_link_libraries(product_bench PRIVATE sixmat::sixmat benchmark::benchmark)
target_compile_definitions(product_bench PRIVATE
  SIXMAT_WORLDS_DIR="${PROJECT_SOURCE_DIR}/worlds")
sixmat_needs_product_plugins(product_bench)

# formula_bench: the formula worlds (worlds/formula_*.toml) against their C++
# twins in one run, one thread; Markdown summary with the ratios.
add_executable(formula_bench formula_bench.cc)
target_link_libraries(formula_bench PRIVATE sixmat::sixmat benchmark::benchmark)
target_compile_definitions(formula_bench PRIVATE SIXMAT_WORLDS_DIR="${PROJECT_SOURCE_DIR}/worlds")
sixmat_needs_product_plugins(formula_bench)

# scale_bench: the crowd worlds through the public API on 1 and 2
# threads; Markdown summary with the targets, memory and load times.
add_executable(scale_bench scale_bench.cc)
target_link_libraries(scale_bench PRIVATE sixmat::sixmat benchmark::benchmark)
target_compile_definitions(scale_bench PRIVATE SIXMAT_WORLDS_DIR="${PROJECT_SOURCE_DIR}/worlds")
sixmat_needs_product_plugins(scale_bench)

# trajectory_bench: a frame of a moving world as NetCDF against extended
# XYZ (seconds and bytes, ratios from the same run).
add_executable(trajectory_bench trajectory_bench.cc)
target_link_libraries(trajectory_bench PRIVATE sixmat::sixmat)
target_compile_definitions(trajectory_bench PRIVATE SIXMAT_WORLDS_DIR="${PROJECT_SOURCE_DIR}/worlds")
sixmat_needs_product_plugins(trajectory_bench)

# simd_bench: the model's scenes under each SIMD variant this CPU runs
# (SIXMAT_SIMD), in one run, with the ratios to the baseline variant.
add_executable(simd_bench simd_bench.cc)
target_link_libraries(simd_bench PRIVATE sixmat::sixmat benchmark::benchmark)
target_compile_definitions(simd_bench PRIVATE SIXMAT_WORLDS_DIR="${PROJECT_SOURCE_DIR}/worlds")
sixmat_needs_product_plugins(simd_bench)

# scale_charts: the README's two log-log charts of cost per step (moving
# particles; terrain size), PNGs through viz/plot.h (scripts/scale_charts.sh).
if(TARGET sixmat::viz)
  add_executable(scale_charts scale_charts.cc)
  target_link_libraries(scale_charts PRIVATE sixmat_io sixmat_analysis sixmat::viz)
  foreach(plugin sixmat_terrain sixmat_inchworm)
    if(TARGET ${plugin})
      add_dependencies(scale_charts ${plugin})
    endif()
  endforeach()
endif()

if(NOT TARGET sixmat_test_support)
  message(STATUS "bench: sixmat_test_support not built (SIXMAT_BUILD_TESTS=OFF?); skipping benchmarks")
  return()
endif()

# kernel_bench: Google Benchmark program; ends with a Markdown summary table
# whose ratios (kernel / dense twin) come from the same run.
add_executable(kernel_bench kernel_bench.cc)
target_link_libraries(kernel_bench PRIVATE sixmat_io sixmat_analysis sixmat_test_support benchmark::benchmark)

# chain_steps: exactly N steps of a scene, for callgrind (instructions per step).
add_executable(chain_steps chain_steps.cc)
target_link_libraries(chain_steps PRIVATE sixmat_io sixmat_analysis sixmat_test_support)

