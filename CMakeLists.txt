# asip: adaptive surface inspection planning for UAVs in partially known indoor spaces.
cmake_minimum_required(VERSION 3.25)
project(asip VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

option(ASIP_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
if(ASIP_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(PkgConfig REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)  # ROS map images
find_package(yaml-cpp REQUIRED)                                  # ROS map_server YAML
pkg_check_modules(GEOGRAPHICLIB REQUIRED IMPORTED_TARGET geographiclib)  # metres <-> lat/lon
pkg_check_modules(DXFLIB REQUIRED IMPORTED_TARGET dxflib)        # DXF floor plans
pkg_check_modules(OCTOMAP REQUIRED IMPORTED_TARGET octomap)      # .bt / .ot map files
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)          # PNG figures
# LBFGS++ (liblbfgspp-dev) is header-only: <LBFGS.h> on the default include path.

# One static library per layer, each linking only the layers below it:
# geometry < world < sensing < global, local < sim < eval < io < apps.
function(asip_layer name)
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/${name}/*.cpp)
  if(srcs)
    add_library(asip_${name} STATIC ${srcs})
    target_include_directories(asip_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
    target_compile_options(asip_${name} PRIVATE -Wall -Wextra -Wpedantic)
    target_link_libraries(asip_${name} PUBLIC ${ARGN})
  else()  # a layer with no sources yet: only passes its dependencies on
    add_library(asip_${name} INTERFACE)
    target_include_directories(asip_${name} INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/src)
    target_link_libraries(asip_${name} INTERFACE ${ARGN})
  endif()
endfunction()

asip_layer(geometry Eigen3::Eigen fmt::fmt)
asip_layer(world asip_geometry nlohmann_json::nlohmann_json)
asip_layer(sensing asip_world PkgConfig::OCTOMAP)
asip_layer(global asip_sensing)
asip_layer(local asip_sensing)
asip_layer(sim asip_global asip_local)
asip_layer(eval asip_sim)
asip_layer(io asip_eval ${OpenCV_LIBS} yaml-cpp PkgConfig::GEOGRAPHICLIB PkgConfig::DXFLIB
           PkgConfig::CAIRO)

file(GLOB app_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/apps/asip/*.cpp)
add_executable(asip ${app_srcs})
target_compile_options(asip PRIVATE -Wall -Wextra -Wpedantic)
target_link_libraries(asip PRIVATE asip_io CLI11::CLI11)

option(ASIP_BUILD_TESTS "Build the test suite" ON)
if(ASIP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

add_subdirectory(viewer)  # the 3D viewer's assets, linked into asip_io, and its browser test

option(ASIP_BUILD_BENCH "Build the Google Benchmark programs" ON)
if(ASIP_BUILD_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  endif()
endif()
