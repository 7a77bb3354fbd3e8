# The browser viewer: the page generator and the live
# protocol without a browser, the World adapter, then headless Chromium on a
# saved page and on `sixmat serve` (browser_test.py; skipped, exit 77, when
# /usr/bin/chromium is absent), and `sixmat serve` under hostile messages.
if(NOT TARGET sixmat_viewer)
  return()
endif()

sixmat_add_test(viewer_page_test SOURCES viewer_page_test.cc live_protocol_test.cc LIBS sixmat_viewer)
target_compile_definitions(viewer_page_test PRIVATE SIXMAT_THREE_JS="${SIXMAT_THREE_JS_FILE}"
  SIXMAT_ORBIT_JS="${SIXMAT_ORBIT_JS_FILE}")
if(TARGET sixmat_viz)
  sixmat_add_test(viewer_adapter_test SOURCES viewer_adapter_test.cc LIBS sixmat_viz)
  target_include_directories(viewer_adapter_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/viz)
endif()

if(NOT TARGET sixmat)
  return()
endif()
set(python /usr/bin/python3)
set(browser_test ${CMAKE_CURRENT_SOURCE_DIR}/browser_test.py)
set(work ${CMAKE_CURRENT_BINARY_DIR}/browser)
foreach(what page serve)
  add_test(NAME viewer.browser_${what}
    COMMAND ${python} ${browser_test} ${what} --sixmat $<TARGET_FILE:sixmat> --source ${PROJECT_SOURCE_DIR}
            --work ${work}/${what})
  set_tests_properties(viewer.browser_${what} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300
    ENVIRONMENT_MODIFICATION "SIXMAT_PLUGIN_PATH=unset:")
endforeach()
add_test(NAME viewer.serve_hostile
  COMMAND ${python} ${CMAKE_CURRENT_SOURCE_DIR}/serve_hostile_test.py --sixmat $<TARGET_FILE:sixmat>
          --source ${PROJECT_SOURCE_DIR})
set_tests_properties(viewer.serve_hostile PROPERTIES TIMEOUT 120 ENVIRONMENT_MODIFICATION "SIXMAT_PLUGIN_PATH=unset:")
# Each test starts its own `sixmat serve` on a free port; two at once would
# only compete for the two cores.
# Out of descriptors, UBSan's own checks fail (they need a pipe): that case runs in the plain build only.
set(SIXMAT_SERVE_LIMITS_FLAGS "")
if(CMAKE_CXX_FLAGS MATCHES "-fsanitize")
  set(SIXMAT_SERVE_LIMITS_FLAGS --sanitized)
endif()
add_test(NAME viewer.serve_limits
  COMMAND ${python} ${CMAKE_CURRENT_SOURCE_DIR}/serve_limits_test.py --sixmat $<TARGET_FILE:sixmat>
          --source ${PROJECT_SOURCE_DIR} ${SIXMAT_SERVE_LIMITS_FLAGS})
set_tests_properties(viewer.serve_limits PROPERTIES TIMEOUT 120 ENVIRONMENT_MODIFICATION "SIXMAT_PLUGIN_PATH=unset:")
set_tests_properties(viewer.browser_serve viewer.serve_hostile viewer.serve_limits PROPERTIES RESOURCE_LOCK sixmat_serve)
add_test(NAME viewer.commands
  COMMAND ${python} ${CMAKE_CURRENT_SOURCE_DIR}/commands_test.py --sixmat $<TARGET_FILE:sixmat>
          --source ${PROJECT_SOURCE_DIR})
set_tests_properties(viewer.commands PROPERTIES TIMEOUT 300 ENVIRONMENT_MODIFICATION "SIXMAT_PLUGIN_PATH=unset:")
