# libFuzzer targets for the parsers, a project of its own so the main build is untouched:
#   CC=clang CXX=clang++ cmake -S fuzz -B build-fuzz && cmake --build build-fuzz
# (or `make fuzz FUZZ_SECONDS=N`, which builds and runs each target for N seconds).
# Compiles the layers the parsers need (common, geometry, world, formats) with
# -fsanitize=fuzzer,address,undefined.
cmake_minimum_required(VERSION 3.25)
project(asip_fuzz LANGUAGES CXX)

if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "libFuzzer needs clang: CC=clang CXX=clang++ cmake -S fuzz -B build-fuzz")
endif()
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

get_filename_component(ASIP_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/.. ABSOLUTE)
set(sanitize -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(fmt REQUIRED)
find_package(PkgConfig REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(yaml-cpp REQUIRED)
pkg_check_modules(DXFLIB REQUIRED IMPORTED_TARGET dxflib)
pkg_check_modules(GEOGRAPHICLIB REQUIRED IMPORTED_TARGET geographiclib)

# The parsers and what they stand on (the layers common, geometry, world and formats),
# instrumented for coverage and the sanitizers.
file(GLOB parser_srcs CONFIGURE_DEPENDS ${ASIP_ROOT}/src/common/*.cpp ${ASIP_ROOT}/src/geometry/*.cpp
     ${ASIP_ROOT}/src/world/*.cpp ${ASIP_ROOT}/src/formats/*.cpp)
add_library(asip_parsers STATIC ${parser_srcs})
target_include_directories(asip_parsers PUBLIC ${ASIP_ROOT}/src)
target_compile_options(asip_parsers PUBLIC ${sanitize} -fsanitize=fuzzer-no-link)
target_link_libraries(asip_parsers PUBLIC Eigen3::Eigen fmt::fmt nlohmann_json::nlohmann_json
                      ${OpenCV_LIBS} yaml-cpp PkgConfig::DXFLIB PkgConfig::GEOGRAPHICLIB)

foreach(target scene_json plan_json ros_map dxf)
  add_executable(${target}_fuzz ${target}_fuzz.cpp)
  target_compile_options(${target}_fuzz PRIVATE -fsanitize=fuzzer)
  target_link_options(${target}_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(${target}_fuzz PRIVATE asip_parsers)
endforeach()
