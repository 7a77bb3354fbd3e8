# sixmat_viewer: the browser viewer's page (one self-contained HTML file) and
# the live protocol of `sixmat serve`. Plain data in, text out: no kernel
# headers, so the page generator can sit under any floor.
#
# three.js comes from Debian's libjs-three (r111, non-module "examples/js"
# flavour with a global THREE), inlined into every page at build time.
set(SIXMAT_THREE_DIR /usr/share/javascript/three CACHE PATH
    "Folder of three.min.js and examples/js/controls/OrbitControls.js (Debian's libjs-three)")
set(SIXMAT_THREE_JS ${SIXMAT_THREE_DIR}/three.min.js)
set(SIXMAT_ORBIT_JS ${SIXMAT_THREE_DIR}/examples/js/controls/OrbitControls.js)
foreach(f ${SIXMAT_THREE_JS} ${SIXMAT_ORBIT_JS})
  if(NOT EXISTS ${f})
    message(FATAL_ERROR "The browser viewer inlines three.js, but ${f} is missing.\n"
                        "Install Debian's libjs-three (scripts/setup.sh does: apt-get install libjs-three), "
                        "or point -DSIXMAT_THREE_DIR=... at a folder holding three.min.js and "
                        "examples/js/controls/OrbitControls.js (three.js r111's non-module build).")
  endif()
endforeach()
file(STRINGS ${SIXMAT_THREE_JS} SIXMAT_THREE_REVISION_LINE REGEX "REVISION *= *\"[0-9]+\"" LIMIT_COUNT 1)
string(REGEX MATCH "REVISION *= *\"([0-9]+)\"" _ "${SIXMAT_THREE_REVISION_LINE}")
set(SIXMAT_THREE_REVISION "${CMAKE_MATCH_1}")
if(SIXMAT_THREE_REVISION STREQUAL "")
  message(FATAL_ERROR "${SIXMAT_THREE_JS}: cannot find three.js's REVISION")
endif()
if(SIXMAT_THREE_REVISION LESS 109)
  message(FATAL_ERROR "${SIXMAT_THREE_JS} is three.js r${SIXMAT_THREE_REVISION}; the viewer needs r109 or later (InstancedMesh)")
endif()
message(STATUS "Browser viewer: three.js r${SIXMAT_THREE_REVISION} from ${SIXMAT_THREE_DIR}")
# For tests (tests/viewer), which check that the page inlines these files byte for byte.
set(SIXMAT_THREE_JS_FILE ${SIXMAT_THREE_JS} CACHE INTERNAL "three.min.js that the viewer inlines")
set(SIXMAT_ORBIT_JS_FILE ${SIXMAT_ORBIT_JS} CACHE INTERNAL "OrbitControls.js that the viewer inlines")

set(dir ${CMAKE_CURRENT_SOURCE_DIR})
set(assets_cc ${CMAKE_CURRENT_BINARY_DIR}/viewer_assets.cc)
set(assets "page_html=${dir}/page.html|viewer_css=${dir}/viewer.css|viewer_js=${dir}/viewer.js|three_js=${SIXMAT_THREE_JS}|orbit_controls_js=${SIXMAT_ORBIT_JS}")
add_custom_command(
  OUTPUT ${assets_cc}
  COMMAND ${CMAKE_COMMAND} -DOUT=${assets_cc} -DREVISION=${SIXMAT_THREE_REVISION} "-DASSETS=${assets}"
          -P ${dir}/embed_assets.cmake
  DEPENDS ${dir}/embed_assets.cmake ${dir}/page.html ${dir}/viewer.css ${dir}/viewer.js
          ${SIXMAT_THREE_JS} ${SIXMAT_ORBIT_JS}
  COMMENT "Embedding the viewer page and three.js r${SIXMAT_THREE_REVISION}"
  VERBATIM)

add_library(sixmat_viewer STATIC viewer_page.cc live_protocol.cc ${assets_cc})
add_library(sixmat::viewer ALIAS sixmat_viewer)
target_include_directories(sixmat_viewer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sixmat_viewer PUBLIC sixmat_support)
