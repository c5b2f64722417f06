// asip_node: the onboard planner (ros/src/onboard_node.h).
#include <ros/ros.h>

#include <exception>

#include "onboard_node.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "asip");
  ros::NodeHandle nh, pnh("~");
  try {
    asip::ros1::OnboardNode node(nh, pnh, asip::ros1::ReadOnboardParams(pnh));
    ros::AsyncSpinner spinner(2);
    spinner.start();
    node.Run();
    spinner.stop();
  } catch (const std::exception& e) {
    ROS_FATAL("asip_node: %s", e.what());
    return 2;
  }
  return 0;
}
