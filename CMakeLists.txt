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

# Warnings of our own targets; ASIP_WERROR (on in CI) makes them errors.
option(ASIP_WERROR "Treat compiler warnings as errors" OFF)
set(ASIP_WARNINGS -Wall -Wextra -Wpedantic)
if(ASIP_WERROR)
  list(APPEND ASIP_WARNINGS -Werror)
endif()

option(ASIP_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
if(ASIP_SANITIZE)
  # -O1 (after the build type's -O3, so it wins): half the compile time of -O3 and stack
  # traces that keep their frames, as the AddressSanitizer documentation advises.
  add_compile_options(-O1 -fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# The Python module (python/) links the layers' static libraries into a shared object, so
# their code is position-independent whenever the module may be built.
option(ASIP_BUILD_PYTHON
       "Build the Python module (python/) when pybind11, python3 and numpy are found" ON)
# -fno-semantic-interposition lets the compiler inline and optimise across the libraries'
# functions as it does in position-dependent code (-fPIC alone assumes any of them may be
# replaced when the shared object loads, and plans about a fifth slower).
if(ASIP_BUILD_PYTHON)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  add_compile_options(-fno-semantic-interposition)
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
# Open3D (libopen3d-dev): the reconstruction's down-sampling, outlier removal, normals and
# Poisson meshing; linked into asip_inspect alone (src/inspect/reconstruction_open3d.cpp is
# the one file that includes it).
find_package(Open3D REQUIRED)  # Debian 12: 0.16 (its config accepts only its exact version)
# LBFGS++ (liblbfgspp-dev) is header-only: <LBFGS.h> on the default include path.

# One static library per folder of src/, each linking only the layers below it. The order
# below is the layer order: a file may include headers of its own folder and of folders
# earlier in this list, never of a later one (scripts/check-layers checks it in CI).
#   common    errors, whole-file reading, atomic writing, markup escaping
#   geometry  polygons, raycasting, spatial indexes
#   world     scenes, plans, runs, free-space grids, the scene generator
#   formats   file formats: scene / plan / run JSON, DXF, ROS maps, CSV and QGroundControl export
#   sensing   LiDAR, depth camera, voxel maps, visibility
#   imaging   the inspection camera's frames: pinhole model, rendering, frame images
#   global    the global planners (ASIP, flat, fc-style, hcpp-style) and the TSP solver
#   local     B-spline static planner, MPC, view-angle planner
#   sim       the closed-loop simulator
#   eval      the evaluator: coverage, run metrics, their JSON and text
#   inspect   the inspection product: crack detection, lifting to 3D, fusion, the LiDAR
#             reconstruction (Open3D), scoring
#   config    plan and simulator option files
#   render    figures (SVG, PNG), the 3D viewer page, the coverage mesh (PLY)
#   harness   benchmarks: bench global / missions / occlusion / soak / tsp and their reports
#   apps      the command-line program (apps/asip)
set(ASIP_LAYERS common geometry world formats sensing imaging global local sim eval inspect config render harness)

# A layer's library is built when a program built needs it (EXCLUDE_FROM_ALL): a build of the
# unit tests alone compiles only the layers they link.
function(asip_layer name)
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/${name}/*.cpp)
  add_library(asip_${name} STATIC EXCLUDE_FROM_ALL ${srcs})
  target_include_directories(asip_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_compile_options(asip_${name} PRIVATE ${ASIP_WARNINGS})
  target_link_libraries(asip_${name} PUBLIC ${ARGN})
endfunction()

asip_layer(common fmt::fmt)
asip_layer(geometry Eigen3::Eigen fmt::fmt)
asip_layer(world asip_geometry nlohmann_json::nlohmann_json)
asip_layer(formats asip_world asip_common ${OpenCV_LIBS} yaml-cpp PkgConfig::GEOGRAPHICLIB
           PkgConfig::DXFLIB)
asip_layer(sensing asip_world PkgConfig::OCTOMAP)
asip_layer(imaging asip_sensing ${OpenCV_LIBS})
asip_layer(global asip_sensing)
asip_layer(local asip_sensing)
asip_layer(sim asip_local)
asip_layer(eval asip_sim asip_formats)
asip_layer(inspect asip_eval asip_imaging ${OpenCV_LIBS})
target_link_libraries(asip_inspect PRIVATE Open3D::Open3D)
# OpenCV's DNN module (libopencv-dnn-dev) runs the learned crack detector's ONNX model; linked
# into asip_inspect alone. The model committed in models/ is its default (learned_detector.h).
if(NOT TARGET opencv_dnn)
  message(FATAL_ERROR "OpenCV's dnn module is missing: install libopencv-dnn-dev (scripts/install-deps)")
endif()
target_link_libraries(asip_inspect PRIVATE opencv_dnn)
target_compile_definitions(asip_inspect
                           PRIVATE ASIP_SOURCE_MODEL="${CMAKE_CURRENT_SOURCE_DIR}/models/crack-seg.onnx")
asip_layer(config asip_global asip_sim asip_formats)
asip_layer(render asip_eval asip_formats asip_inspect PkgConfig::CAIRO)
asip_layer(harness asip_eval asip_global asip_render asip_config asip_inspect)

option(ASIP_BUILD_APP "Build the asip program (the CLI tests need it)" ON)
# Before ros/, whose tests it decides too.
option(ASIP_BUILD_TESTS "Build the test suite" ON)

# The ROS 1 adapter (ros/), when Debian's roscpp and rosbag are installed.
option(ASIP_BUILD_ROS "Build the ROS 1 adapter (ros/) when roscpp is found" ON)
set(ASIP_ROS_FOUND FALSE)
if(ASIP_BUILD_ROS)
  if(ASIP_BUILD_TESTS)
    enable_testing()
    find_package(GTest REQUIRED)
    include(GoogleTest)
  endif()
  add_subdirectory(ros)
endif()

if(ASIP_BUILD_APP)
  file(GLOB app_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/apps/asip/*.cpp)
  add_executable(asip ${app_srcs})
  target_compile_options(asip PRIVATE ${ASIP_WARNINGS})
  target_link_libraries(asip PRIVATE asip_harness CLI11::CLI11)
  if(ASIP_ROS_FOUND)  # asip import-bag
    target_link_libraries(asip PRIVATE asip_ros)
    target_compile_definitions(asip PRIVATE ASIP_WITH_ROS=1)
  endif()
endif()

if(ASIP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(ASIP_BUILD_PYTHON)
  add_subdirectory(python)  # `import asip` and its pytest suite
endif()

option(ASIP_BUILD_VIEWER "Embed the 3D viewer (three.js from viewer/node_modules)" ON)
add_subdirectory(viewer)  # the 3D viewer's assets, linked into asip_render, and its browser test

option(ASIP_BUILD_BENCH "Build the Google Benchmark programs" ON)
if(ASIP_BUILD_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  endif()
endif()
