<?xml version="1.0"?>
<!-- The ROS package roslaunch and rosrun find asip's nodes by (no catkin workspace: CMake
     assembles it under build/ros/asip; source build/ros/setup.sh). -->
<package format="2">
  <name>asip</name>
  <version>0.1.0</version>
  <description>Segment-based UAV surface inspection: the onboard planner and the simulator as ROS nodes</description>
  <maintainer email="asip@example.org">asip</maintainer>
  <license>unspecified</license>
  <depend>roscpp</depend>
  <depend>nav_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>trajectory_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>std_srvs</depend>
  <depend>tf2_ros</depend>
</package>
