# One gtest executable per layer (tests/<layer>/*_test.cpp, linking that layer and the ones
# below it), discovered by ctest.
find_package(GTest REQUIRED)
include(GoogleTest)

# The helpers every test program shares (tests/testing/, header-only): scenes.h builds rooms
# (tests of world and above), errors.h catches an exception's text, files.h gives a fresh
# temporary folder and reads files back. Their includes read "testing/...".
add_library(asip_testing INTERFACE)
target_include_directories(asip_testing INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(asip_testing INTERFACE GTest::gtest)

# Test programs find their inputs through these definitions.
set(ASIP_TEST_DATA_DIR ${CMAKE_CURRENT_SOURCE_DIR}/data)
get_filename_component(ASIP_SHARED_DATA_DIR ${CMAKE_SOURCE_DIR}/../shared/data ABSOLUTE)

# Under the sanitizers, leaks inside system libraries are suppressed (tests/lsan.supp); the
# program run by the CLI tests inherits the setting.
set(test_env "")
if(ASIP_SANITIZE)
  set(test_env ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp")
endif()

# ASIP_TEST_SCOPE chooses the test programs built: `all` (every layer and the CLI) or `unit`
# (the layers below the simulator and the option files: unit tests and parsers, no whole
# flights, renders or CLI runs), which the sanitizer stage of .ci/run builds.
set(ASIP_TEST_SCOPE all CACHE STRING "Tests built: all | unit")
set_property(CACHE ASIP_TEST_SCOPE PROPERTY STRINGS all unit)
if(ASIP_TEST_SCOPE STREQUAL "all")
  set(test_layers ${ASIP_LAYERS} apps)
elseif(ASIP_TEST_SCOPE STREQUAL "unit")
  set(test_layers common geometry world formats sensing global local config)
else()
  message(FATAL_ERROR "ASIP_TEST_SCOPE is '${ASIP_TEST_SCOPE}'; it takes all or unit")
endif()
if("apps" IN_LIST test_layers AND NOT ASIP_BUILD_APP)
  message(FATAL_ERROR "the CLI tests (ASIP_TEST_SCOPE=all) need the program: ASIP_BUILD_APP=ON")
endif()
foreach(layer ${test_layers})
  file(GLOB test_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/*_test.cpp)
  if(NOT test_srcs)
    continue()
  endif()
  set(t asip_${layer}_tests)
  # Seconds per test; the sanitizer build runs the demo's whole mission several times slower.
  set(asip_test_timeout 600)
  if(ASIP_SANITIZE)
    set(asip_test_timeout 1800)
  endif()
  add_executable(${t} ${test_srcs})
  target_compile_options(${t} PRIVATE ${ASIP_WARNINGS})
  target_link_libraries(${t} PRIVATE asip_testing)
  target_compile_definitions(${t} PRIVATE
    ASIP_TEST_DATA_DIR="${ASIP_TEST_DATA_DIR}"
    ASIP_SHARED_DATA_DIR="${ASIP_SHARED_DATA_DIR}")
  if(layer STREQUAL "apps")  # the CLI's own parts (progress) and the program they run
    target_sources(${t} PRIVATE ${PROJECT_SOURCE_DIR}/apps/asip/progress.cpp)
    target_include_directories(${t} PRIVATE ${PROJECT_SOURCE_DIR}/apps/asip)
    target_compile_definitions(${t} PRIVATE ASIP_BIN="$<TARGET_FILE:asip>")
    target_link_libraries(${t} PRIVATE asip_harness GTest::gtest_main)
    add_dependencies(${t} asip)
  else()  # its layer and every layer below it (a simulator test plans, for example)
    set(below "")
    foreach(l ${ASIP_LAYERS})
      list(APPEND below asip_${l})
      if(l STREQUAL layer)
        break()
      endif()
    endforeach()
    target_link_libraries(${t} PRIVATE ${below} GTest::gtest_main)
  endif()
  gtest_discover_tests(${t} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT ${asip_test_timeout} ${test_env})
endforeach()
