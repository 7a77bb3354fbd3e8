cmake_minimum_required(VERSION 3.25)
project(drifter LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)

find_package(sixmat REQUIRED)
sixmat_add_plugin(drifter SOURCES drifter.cc)   # builds libsixmat_drifter.so

# A test through the real loader: the world runs and the chain moves along +z.
enable_testing()
add_test(NAME drifter_runs
  COMMAND sixmat run ${CMAKE_CURRENT_SOURCE_DIR}/drifter.toml --plugin-path ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(drifter_runs PROPERTIES
  PASS_REGULAR_EXPRESSION "drifter +\\( *-?[0-9.]+, +-?[0-9.]+, +[1-9][0-9]*\\.[0-9]+\\)")
