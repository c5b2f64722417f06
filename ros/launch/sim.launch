<!-- The whole loop over ROS: the simulator node (the true world: obstacles included) and the
     onboard planner (which sees only the reference map, its sensors and odometry).
       source build/ros/setup.sh
       roslaunch asip sim.launch scene:=$PWD/out/demo/scene.json plan:=$PWD/out/demo/plan.json
     Add rviz:=true to watch (RViz config rviz/asip.rviz). -->
<launch>
  <arg name="scene"/>
  <arg name="reference" default="$(arg scene)"/>
  <arg name="plan" default=""/>
  <arg name="sim_config" default=""/>
  <arg name="auto_start" default="true"/>
  <arg name="run_out" default=""/>
  <arg name="rviz" default="false"/>
  <arg name="odom_gap_start_s" default="-1"/>
  <node pkg="asip" type="asip_sim_node" name="asip_sim" output="screen">
    <param name="scene" value="$(arg scene)"/>
    <param name="sim_config" value="$(arg sim_config)"/>
    <param name="odom_gap_start_s" value="$(arg odom_gap_start_s)"/>
  </node>
  <include file="$(find asip)/launch/asip.launch">
    <arg name="scene" value="$(arg reference)"/>
    <arg name="plan" value="$(arg plan)"/>
    <arg name="sim_config" value="$(arg sim_config)"/>
    <arg name="auto_start" value="$(arg auto_start)"/>
    <arg name="run_out" value="$(arg run_out)"/>
  </include>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find asip)/rviz/asip.rviz"/>
</launch>
