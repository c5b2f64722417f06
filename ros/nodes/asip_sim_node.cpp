// asip_sim_node: the simulator's true world as a ROS node (ros/src/sim_node.h).
#include <ros/ros.h>

#include <exception>

#include "sim_node.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "asip_sim");
  ros::NodeHandle nh, pnh("~");
  try {
    asip::ros1::SimNodeParams p;
    pnh.param("scene", p.scene, p.scene);
    pnh.param("sim_config", p.sim_config, p.sim_config);
    pnh.param("frame", p.frame, p.frame);
    pnh.param("body_frame", p.body_frame, p.body_frame);
    pnh.param("camera_frame", p.camera_frame, p.camera_frame);
    pnh.param("failsafe_s", p.failsafe_s, p.failsafe_s);
    pnh.param("odom_gap_start_s", p.odom_gap_start_s, p.odom_gap_start_s);
    pnh.param("odom_gap_s", p.odom_gap_s, p.odom_gap_s);
    if (p.scene.empty()) throw std::runtime_error("parameter ~scene is required");
    asip::ros1::SimNode node(nh, p);
    ros::AsyncSpinner spinner(1);
    spinner.start();
    node.Run();
    spinner.stop();
  } catch (const std::exception& e) {
    ROS_FATAL("asip_sim_node: %s", e.what());
    return 2;
  }
  return 0;
}
