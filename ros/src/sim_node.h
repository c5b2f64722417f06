// asip_sim_node: the simulator's true world as a ROS node. It takes the planner's setpoints
// (geometry_msgs/PoseStamped + TwistStamped, paired by stamp) through the flight controller's
// model (SetpointTracker), integrates the same dynamics as `asip simulate` at the physics rate
// on the wall clock, and publishes odometry and tf at that rate, the LiDAR's and the down
// sensor's clouds and the depth camera's images at theirs, and its own status (true-world
// collisions and clearance). Topics and parameters: docs/spec.md section 17.
#pragma once

#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/TwistStamped.h>
#include <ros/ros.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <tf2_ros/transform_broadcaster.h>

#include <memory>
#include <mutex>
#include <string>

#include "conversions.h"
#include "setpoint_tracking.h"
#include "sim/sim_options.h"
#include "sim/sim_vehicle.h"
#include "world/scene.h"

namespace asip::ros1 {

/// The simulator node's parameters (private, ~name), with their defaults.
struct SimNodeParams {
  std::string scene;                     ///< ~scene: the true world (asip-scene/1), required
  std::string sim_config;                ///< ~sim_config: simulator options (JSON), optional
  std::string frame = "map";             ///< ~frame: the world frame (the scene's)
  std::string body_frame = "base_link";  ///< ~body_frame
  std::string camera_frame = "camera_depth_optical_frame";  ///< ~camera_frame (REP 103 optical)
  double failsafe_s = 0.5;  ///< ~failsafe_s: no setpoint for this long: brake to rest [s]
  /// ~odom_gap_start_s, ~odom_gap_s: no odometry from this time after the first setpoint, for
  /// this long (a dropout of the state estimate, to test the planner's hold); < 0: none [s].
  double odom_gap_start_s = -1.0;
  double odom_gap_s = 1.0;
};

/// The parameters from the private node handle (missing ones keep their defaults).
SimNodeParams ReadSimNodeParams(ros::NodeHandle& pnh);

class SimNode : public ScanSink {
 public:
  /// Reads the parameters and the files; throws InputError / std::runtime_error for bad ones.
  SimNode(ros::NodeHandle& nh, const SimNodeParams& params);
  /// Steps the world on the wall clock until ROS shuts down.
  void Run();
  void Insert(const Scan& scan, Sensor sensor) override;

 private:
  void OnPose(const geometry_msgs::PoseStamped& msg);
  void OnTwist(const geometry_msgs::TwistStamped& msg);
  void TrackIfPaired();
  void PublishState(double now);
  void PublishStatus();

  SimNodeParams params_;
  Scene truth_;
  SimOptions options_;
  std::unique_ptr<SimVehicle> world_;
  SetpointTracker tracker_;
  Intrinsics depth_k_;
  std::mutex mu_;
  geometry_msgs::PoseStamped pose_;
  geometry_msgs::TwistStamped twist_;
  double now_ = 0.0;              // the clock time of the step being taken
  double first_setpoint_ = -1.0;  // when the first setpoint came
  ros::Publisher odom_pub_, cloud_pub_, depth_pub_, info_pub_, status_pub_;
  ros::Subscriber pose_sub_, twist_sub_;
  std::unique_ptr<tf2_ros::TransformBroadcaster> tf_;
  std::unique_ptr<tf2_ros::StaticTransformBroadcaster> static_tf_;
};

}  // namespace asip::ros1
