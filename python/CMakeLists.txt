# The Python module `sixmat` (docs/python.md): the package folder
# <build>/python/sixmat with its compiled core, on the public API only
# (<sixmat/...> headers, libsixmat). Skipped when pybind11 is absent.
#
# A sanitizer's runtime must come first in the process, and the interpreter
# is not built with it: the module would not import.
if(CMAKE_CXX_FLAGS MATCHES "-fsanitize")
  message(STATUS "sixmat Python module: skipped in a sanitizer build")
  return()
endif()
# The PATH python3 may be another interpreter without Debian's packages
# (NumPy, pybind11): the system one is the default.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the sixmat module is built for")
endif()
find_package(Python3 COMPONENTS Interpreter Development NumPy)
if(NOT Python3_FOUND)
  message(STATUS "sixmat Python module: skipped (no Python 3 with development files and NumPy)")
  return()
endif()
find_package(pybind11 2.10 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(STATUS "sixmat Python module: skipped (pybind11 not found; scripts/setup.sh installs pybind11-dev)")
  return()
endif()

set(SIXMAT_PYTHON_BUILD_DIR ${CMAKE_BINARY_DIR}/python CACHE INTERNAL "")
# The prefix's site folder, as Python names it for a prefix (posix_prefix:
# lib/python3.X/site-packages); PYTHONPATH=<prefix>/<this> imports it.
execute_process(
  COMMAND ${Python3_EXECUTABLE} -c
    "import os, sysconfig; print(os.path.relpath(sysconfig.get_path('platlib', 'posix_prefix', vars={'platbase': '/P', 'base': '/P'}), '/P'))"
  OUTPUT_VARIABLE SIXMAT_PYTHON_DEFAULT_DIR OUTPUT_STRIP_TRAILING_WHITESPACE)
set(SIXMAT_PYTHON_INSTALL_DIR ${SIXMAT_PYTHON_DEFAULT_DIR} CACHE STRING
  "Where cmake --install puts the Python package, relative to the prefix")

file(GLOB SIXMAT_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cc)
# NO_EXTRAS: without pybind11's LTO the link takes seconds, not minutes, on
# small machines, and the LTO wrapper's notes cannot fail a -Werror build.
pybind11_add_module(sixmat_python MODULE NO_EXTRAS ${SIXMAT_PYTHON_SOURCES})
target_link_libraries(sixmat_python PRIVATE sixmat::sixmat sixmat_support)
# The module finds libsixmat beside itself: in the build tree and in the prefix.
file(RELATIVE_PATH SIXMAT_PYTHON_TO_LIB
  ${CMAKE_INSTALL_PREFIX}/${SIXMAT_PYTHON_INSTALL_DIR}/sixmat ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR})
file(RELATIVE_PATH SIXMAT_PYTHON_BUILD_TO_LIB ${SIXMAT_PYTHON_BUILD_DIR}/sixmat ${CMAKE_BINARY_DIR}/lib)
set_target_properties(sixmat_python PROPERTIES
  OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY ${SIXMAT_PYTHON_BUILD_DIR}/sixmat
  BUILD_RPATH "$ORIGIN/${SIXMAT_PYTHON_BUILD_TO_LIB}"
  INSTALL_RPATH "$ORIGIN/${SIXMAT_PYTHON_TO_LIB}")

# The package's Python files, copied next to the core at build time, with
# the core's type stubs (_core.pyi) and the py.typed marker (PEP 561) that
# tells type checkers to read them.
file(GLOB SIXMAT_PYTHON_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sixmat/*.py
  ${CMAKE_CURRENT_SOURCE_DIR}/sixmat/*.pyi ${CMAKE_CURRENT_SOURCE_DIR}/sixmat/py.typed)
set(SIXMAT_PYTHON_COPIES)
foreach(f ${SIXMAT_PYTHON_FILES})
  get_filename_component(name ${f} NAME)
  add_custom_command(OUTPUT ${SIXMAT_PYTHON_BUILD_DIR}/sixmat/${name}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${f} ${SIXMAT_PYTHON_BUILD_DIR}/sixmat/${name}
    DEPENDS ${f} COMMENT "sixmat Python package: ${name}")
  list(APPEND SIXMAT_PYTHON_COPIES ${SIXMAT_PYTHON_BUILD_DIR}/sixmat/${name})
endforeach()
add_custom_target(sixmat_python_files ALL DEPENDS ${SIXMAT_PYTHON_COPIES})
add_dependencies(sixmat_python sixmat_python_files)
# Worlds name plugins: build them with the module.
sixmat_needs_product_plugins(sixmat_python)

# `sixmat --python-path` names the folder of this module beside the program.
if(TARGET sixmat)
  target_compile_definitions(sixmat PRIVATE SIXMAT_PYTHON_INSTALL_DIR="${SIXMAT_PYTHON_INSTALL_DIR}"
    SIXMAT_PYTHON_BUILD_DIR="${SIXMAT_PYTHON_BUILD_DIR}")
endif()
install(TARGETS sixmat_python LIBRARY DESTINATION ${SIXMAT_PYTHON_INSTALL_DIR}/sixmat)
install(FILES ${SIXMAT_PYTHON_FILES} DESTINATION ${SIXMAT_PYTHON_INSTALL_DIR}/sixmat)
message(STATUS "sixmat Python module: ${Python3_EXECUTABLE} (${Python3_VERSION}), "
  "installed into <prefix>/${SIXMAT_PYTHON_INSTALL_DIR}")
