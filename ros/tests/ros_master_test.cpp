// The test's own ROS master: it comes up on a free port, carries a message between two
// processes' worth of handles, and is gone when the test ends.
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <std_msgs/String.h>

#include <filesystem>

#include "ros_test_env.h"

namespace asip::test {
namespace {

TEST(RosMaster, StartsCarriesAMessageAndStops) {
  const std::string logs =
      (std::filesystem::temp_directory_path() / ("ros_master_test_" + std::to_string(::getpid())))
          .string();
  int port = 0;
  {
    RosMaster master(logs);
    ASSERT_TRUE(master.up()) << "rosmaster did not come up on port " << master.port();
    port = master.port();
    int argc = 0;
    ros::init(argc, nullptr, "asip_ros_master_test",
              ros::init_options::NoSigintHandler | ros::init_options::AnonymousName);
    ASSERT_TRUE(ros::master::check());
    ros::NodeHandle nh;
    std::string got;
    ros::Subscriber sub = nh.subscribe<std_msgs::String>(
        "/asip_test/chatter", 1, [&](const std_msgs::String::ConstPtr& m) { got = m->data; });
    ros::Publisher pub = nh.advertise<std_msgs::String>("/asip_test/chatter", 1);
    std_msgs::String msg;
    msg.data = "hello";
    for (int i = 0; i < 200 && got.empty(); ++i) {  // until the connection is made (<= 10 s)
      pub.publish(msg);
      ros::spinOnce();
      ros::Duration(0.05).sleep();
    }
    EXPECT_EQ(got, "hello");
    ros::shutdown();
  }
  EXPECT_FALSE(Listening(port)) << "the master outlived the test";
  std::filesystem::remove_all(logs);
}

}  // namespace
}  // namespace asip::test
