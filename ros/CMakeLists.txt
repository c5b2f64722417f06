# The ROS 1 adapter (asip_ros): message conversions and the bag import, over the library,
# built against Debian's ROS 1 packages with plain CMake (no catkin workspace). The core
# library (src/) never includes a ROS header; only this folder does.
#
# Debian 12's rosbag headers include pluginlib and class_loader from Debian's ROS 2 packages,
# whose headers sit one folder deeper (/usr/include/<pkg>/<pkg>/...); their folders are added
# to the include path of whatever includes rosbag.

find_path(ASIP_ROSCPP_INCLUDE ros/ros.h)
set(asip_ros_libs roscpp rosbag rosbag_storage roscpp_serialization rostime rosconsole
    console_bridge class_loader cpp_common tf2_ros tf2 message_filters actionlib)
set(ASIP_ROS_FOUND TRUE)
if(NOT ASIP_ROSCPP_INCLUDE)
  set(ASIP_ROS_FOUND FALSE)
endif()
set(asip_ros_link "")
foreach(lib ${asip_ros_libs})
  find_library(ASIP_ROS_LIB_${lib} ${lib})
  if(NOT ASIP_ROS_LIB_${lib})
    set(ASIP_ROS_FOUND FALSE)
  endif()
  list(APPEND asip_ros_link ${ASIP_ROS_LIB_${lib}})
endforeach()
find_package(Boost QUIET COMPONENTS system filesystem)
if(NOT Boost_FOUND)
  set(ASIP_ROS_FOUND FALSE)
endif()

if(NOT ASIP_ROS_FOUND)
  message(STATUS "asip: ROS 1 (roscpp, rosbag) not found: the ROS adapter (ros/) is not built; "
                 "scripts/install-deps installs it")
  set(ASIP_ROS_FOUND FALSE PARENT_SCOPE)
  return()
endif()
set(ASIP_ROS_FOUND TRUE PARENT_SCOPE)

# ROS 1's generated message headers need C++17: C++20 dropped std::allocator<void>::rebind,
# which they use. The adapter's files, and the library headers they include, compile as C++17.
file(GLOB ros_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(asip_ros STATIC EXCLUDE_FROM_ALL ${ros_srcs})
target_include_directories(asip_ros PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
# ROS headers are system headers: their warnings are not ours.
target_include_directories(asip_ros SYSTEM PUBLIC ${ASIP_ROSCPP_INCLUDE})
foreach(pkg pluginlib class_loader rcpputils rcutils ament_index_cpp)
  if(EXISTS ${ASIP_ROSCPP_INCLUDE}/${pkg}/${pkg})
    target_include_directories(asip_ros SYSTEM PUBLIC ${ASIP_ROSCPP_INCLUDE}/${pkg})
  endif()
endforeach()
set_target_properties(asip_ros PROPERTIES CXX_STANDARD 17)
target_compile_options(asip_ros PRIVATE ${ASIP_WARNINGS})
target_link_libraries(asip_ros PUBLIC asip_config asip_eval asip_sim asip_global asip_formats asip_sensing
                      ${asip_ros_link} Boost::system
                      Boost::filesystem)

# The nodes, and a ROS package folder for roslaunch and rosrun: build/ros/asip holds
# package.xml, the launch and RViz files and the node programs (`source build/ros/setup.sh`
# puts it on ROS_PACKAGE_PATH).
set(ASIP_ROS_PACKAGE_DIR ${PROJECT_BINARY_DIR}/ros/asip)
set(ASIP_ROS_PACKAGE_DIR ${ASIP_ROS_PACKAGE_DIR} PARENT_SCOPE)
foreach(node asip_node asip_sim_node)
  add_executable(${node} ${CMAKE_CURRENT_SOURCE_DIR}/nodes/${node}.cpp)
  set_target_properties(${node} PROPERTIES CXX_STANDARD 17 RUNTIME_OUTPUT_DIRECTORY
                                           ${ASIP_ROS_PACKAGE_DIR})
  target_compile_options(${node} PRIVATE ${ASIP_WARNINGS})
  target_link_libraries(${node} PRIVATE asip_ros)
endforeach()
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/package.xml ${ASIP_ROS_PACKAGE_DIR}/package.xml COPYONLY)
file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/launch ${ASIP_ROS_PACKAGE_DIR}/launch SYMBOLIC)
file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/rviz ${ASIP_ROS_PACKAGE_DIR}/rviz SYMBOLIC)
file(WRITE ${PROJECT_BINARY_DIR}/ros/setup.sh
     "# Puts asip's ROS package (nodes, launch and RViz files) on ROS_PACKAGE_PATH.\n"
     "export ROS_PACKAGE_PATH=${PROJECT_BINARY_DIR}/ros\${ROS_PACKAGE_PATH:+:\$ROS_PACKAGE_PATH}\n")

if(ASIP_BUILD_TESTS)
  file(GLOB ros_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/*_test.cpp)
  if(NOT ASIP_BUILD_APP)  # the *_cli_test files run the program
    list(FILTER ros_tests EXCLUDE REGEX "_cli_test\\.cpp$")
  endif()
  add_executable(asip_ros_tests ${ros_tests})
  set_target_properties(asip_ros_tests PROPERTIES CXX_STANDARD 17)
  target_compile_options(asip_ros_tests PRIVATE ${ASIP_WARNINGS})
  target_include_directories(asip_ros_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(asip_ros_tests PRIVATE asip_ros GTest::gtest_main)
  if(ASIP_BUILD_APP)
    target_compile_definitions(asip_ros_tests PRIVATE ASIP_BIN="$<TARGET_FILE:asip>")
    add_dependencies(asip_ros_tests asip)
  endif()
  gtest_discover_tests(asip_ros_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
  # The loop over ROS in real time: alone on the machine (RUN_SERIAL), so that its rate and
  # timing are those of the nodes and not of other tests.
  if(ASIP_BUILD_APP)
    add_executable(asip_ros_loop_tests ${CMAKE_CURRENT_SOURCE_DIR}/tests/loop/ros_loop_test.cpp)
    set_target_properties(asip_ros_loop_tests PROPERTIES CXX_STANDARD 17)
    target_compile_options(asip_ros_loop_tests PRIVATE ${ASIP_WARNINGS})
    target_include_directories(asip_ros_loop_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
    target_link_libraries(asip_ros_loop_tests PRIVATE asip_ros GTest::gtest_main)
    target_compile_definitions(asip_ros_loop_tests PRIVATE ASIP_BIN="$<TARGET_FILE:asip>"
                               ASIP_ROS_PACKAGE_PATH="${PROJECT_BINARY_DIR}/ros")
    add_dependencies(asip_ros_loop_tests asip asip_node asip_sim_node)
    gtest_discover_tests(asip_ros_loop_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 400
                         RUN_SERIAL TRUE)
  endif()
endif()
