// asip_sim_node: the simulator's true world as a ROS node (ros/src/sim_node.h).
#include <ros/ros.h>

#include <exception>

#include "sim_node.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "asip_sim");
  ros::NodeHandle nh, pnh("~");
  try {
    asip::ros1::SimNode node(nh, asip::ros1::ReadSimNodeParams(pnh));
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
