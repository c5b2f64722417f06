# One gtest executable per layer (tests/<layer>/*_test.cpp), discovered by ctest.
find_package(GTest REQUIRED)
include(GoogleTest)

# Test programs find their inputs through these definitions.
set(ASIP_TEST_DATA_DIR ${CMAKE_CURRENT_SOURCE_DIR}/data)
get_filename_component(ASIP_SHARED_DATA_DIR ${CMAKE_SOURCE_DIR}/../shared/data ABSOLUTE)

# Under the sanitizers, leaks inside system libraries are suppressed (tests/lsan.supp); the
# program run by the CLI tests inherits the setting.
set(test_env "")
if(ASIP_SANITIZE)
  set(test_env ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp")
endif()

foreach(layer geometry world sensing global local sim eval io apps)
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
  target_compile_options(${t} PRIVATE -Wall -Wextra -Wpedantic)
  target_include_directories(${t} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${t} PRIVATE
    ASIP_TEST_DATA_DIR="${ASIP_TEST_DATA_DIR}"
    ASIP_SHARED_DATA_DIR="${ASIP_SHARED_DATA_DIR}"
    ASIP_BIN="$<TARGET_FILE:asip>")
  if(layer STREQUAL "apps")
    target_link_libraries(${t} PRIVATE asip_io GTest::gtest_main)
    add_dependencies(${t} asip)
  else()
    target_link_libraries(${t} PRIVATE asip_${layer} GTest::gtest_main)
  endif()
  gtest_discover_tests(${t} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT ${asip_test_timeout} ${test_env})
endforeach()
