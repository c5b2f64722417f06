<!-- The onboard planner on a vehicle. Remap its inputs and outputs onto the vehicle's topics,
     e.g. FAST-LIO2 and mavros:
       roslaunch asip asip.launch scene:=$PWD/site.json plan:=$PWD/site.plan.json \
         odom:=/Odometry points:=/cloud_registered \
         setpoint_pose:=/mavros/setpoint_position/local \
         setpoint_twist:=/mavros/setpoint_velocity/cmd_vel
     then `rosservice call /asip/start`. Parameters and topics: docs/spec.md section 17. -->
<launch>
  <arg name="scene"/>
  <arg name="plan" default=""/>
  <arg name="plan_config" default=""/>
  <arg name="sim_config" default=""/>
  <arg name="frame" default="map"/>
  <arg name="auto_start" default="false"/>
  <arg name="use_depth" default="true"/>
  <arg name="run_out" default=""/>
  <arg name="odom" default="odom"/>
  <arg name="points" default="points"/>
  <arg name="depth_image" default="depth/image"/>
  <arg name="camera_info" default="depth/camera_info"/>
  <arg name="setpoint_pose" default="setpoint/pose"/>
  <arg name="setpoint_twist" default="setpoint/twist"/>
  <node pkg="asip" type="asip_node" name="asip" output="screen" required="true">
    <param name="scene" value="$(arg scene)"/>
    <param name="plan" value="$(arg plan)"/>
    <param name="plan_config" value="$(arg plan_config)"/>
    <param name="sim_config" value="$(arg sim_config)"/>
    <param name="frame" value="$(arg frame)"/>
    <param name="auto_start" value="$(arg auto_start)"/>
    <param name="use_depth" value="$(arg use_depth)"/>
    <param name="run_out" value="$(arg run_out)"/>
    <remap from="odom" to="$(arg odom)"/>
    <remap from="points" to="$(arg points)"/>
    <remap from="depth/image" to="$(arg depth_image)"/>
    <remap from="depth/camera_info" to="$(arg camera_info)"/>
    <remap from="setpoint/pose" to="$(arg setpoint_pose)"/>
    <remap from="setpoint/twist" to="$(arg setpoint_twist)"/>
  </node>
</launch>
