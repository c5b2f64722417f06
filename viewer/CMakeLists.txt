# The self-contained 3D viewer (asip render ... --out view.html): its template and script here,
# three.js from npm (node_modules, installed by scripts/install-deps), compiled into the
# asip_viewer_assets library that asip_render links; and the browser test (headless chromium).
# With -DASIP_BUILD_VIEWER=OFF neither npm's packages nor node are needed, and the program
# renders SVG and PNG only.
if(NOT ASIP_BUILD_VIEWER)
  # Without the viewer: the same functions, empty, with Embedded() false, so that
  # `asip render ... .html` says the build has no viewer.
  add_library(asip_viewer_assets STATIC EXCLUDE_FROM_ALL ${CMAKE_CURRENT_SOURCE_DIR}/no_viewer_assets.cpp)
  target_include_directories(asip_viewer_assets PUBLIC ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(asip_render PUBLIC asip_viewer_assets)
  return()
endif()

set(three_dir ${CMAKE_CURRENT_SOURCE_DIR}/node_modules/three)
set(three_files
  ${three_dir}/package.json
  ${three_dir}/build/three.core.js
  ${three_dir}/build/three.module.js
  ${three_dir}/examples/jsm/controls/OrbitControls.js)
foreach(f ${three_files})
  if(NOT EXISTS ${f})
    message(FATAL_ERROR "viewer: ${f} is missing. Run scripts/install-deps (it installs the "
                        "viewer's npm packages with 'npm ci' in viewer/), then configure again.")
  endif()
endforeach()

set(assets_cpp ${CMAKE_CURRENT_BINARY_DIR}/viewer_assets.cpp)
add_custom_command(
  OUTPUT ${assets_cpp}
  COMMAND ${CMAKE_COMMAND} -DOUT=${assets_cpp} -DVIEWER_DIR=${CMAKE_CURRENT_SOURCE_DIR}
          -DTHREE_DIR=${three_dir} -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_assets.cmake
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/embed_assets.cmake ${CMAKE_CURRENT_SOURCE_DIR}/viewer.html
          ${CMAKE_CURRENT_SOURCE_DIR}/viewer.js ${three_files}
  COMMENT "Embedding the 3D viewer and three.js"
  VERBATIM)
add_library(asip_viewer_assets STATIC EXCLUDE_FROM_ALL ${assets_cpp})
target_include_directories(asip_viewer_assets PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(asip_render PUBLIC asip_viewer_assets)

if(ASIP_BUILD_TESTS AND ASIP_BUILD_APP AND ASIP_TEST_SCOPE STREQUAL "all")
  find_program(ASIP_NODE node)
  if(NOT ASIP_NODE)
    message(FATAL_ERROR "viewer: no 'node' found for the browser test. Run scripts/install-deps.")
  endif()
  # Renders pages of a generated scene, plan and run with asip and checks them in chromium.
  add_test(NAME viewer_browser
           COMMAND ${ASIP_NODE} ${PROJECT_SOURCE_DIR}/tests/viewer/viewer_test.mjs
                   --asip $<TARGET_FILE:asip> --work ${CMAKE_CURRENT_BINARY_DIR}/browser_test)
  set_tests_properties(viewer_browser PROPERTIES TIMEOUT 300 LABELS browser)
endif()
