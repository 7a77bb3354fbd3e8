# Builds undefined.cc as sixmat_add_plugin links a plugin (SixmatPluginLink.cmake):
# the build must fail at the link, naming the undefined symbol.
#   cmake -S . -B build -DSIXMAT_CMAKE_DIR=<sixmat's cmake/>
cmake_minimum_required(VERSION 3.25)
project(undefined_symbol LANGUAGES CXX)
include(${SIXMAT_CMAKE_DIR}/SixmatPluginLink.cmake)
add_library(sixmat_undefinedsym MODULE undefined.cc)
sixmat_plugin_link_options(sixmat_undefinedsym)
