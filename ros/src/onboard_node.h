// asip_node: the onboard planner. It flies a plan with the same flight logic as `asip
// simulate` (live map, cluster trajectories or legs, MPC, view angle, skips and their
// reasons) on a vehicle's odometry, LiDAR cloud (through tf2) and optionally a depth image,
// and sends setpoints (PoseStamped + TwistStamped, e.g. onto mavros' setpoint topics) at the
// control rate. Stale data or a pause brake and hold; services start, pause, resume and
// abort it. It publishes its status (asip-status/1), the plan, the MPC's reference, the flown
// path and RViz markers. Topics and parameters: docs/spec.md section 17.
#pragma once

#include <nav_msgs/Odometry.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/PointCloud2.h>
#include <std_srvs/Trigger.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <atomic>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "conversions.h"
#include "link_vehicle.h"
#include "live_view.h"
#include "sim/mission.h"
#include "world/plan.h"
#include "world/scene.h"

namespace asip::ros1 {

/// The onboard node's parameters (private, ~name), with their defaults.
struct OnboardParams {
  std::string scene;             ///< ~scene: the reference map (asip-scene/1), required
  std::string plan;              ///< ~plan: the plan (asip-plan/1); empty: plan the scene at start
  std::string plan_config;       ///< ~plan_config: planner options (JSON) when planning here
  std::string method = "asip";   ///< ~method: planner when planning here
  std::string sim_config;        ///< ~sim_config: the flight logic's options (JSON), optional
  std::string frame = "map";     ///< ~frame: the world frame (the scene's)
  bool auto_start = false;       ///< ~auto_start: start without the start service
  bool use_depth = true;         ///< ~use_depth: subscribe to the depth image
  int depth_stride = 1;          ///< ~depth_stride: every n-th pixel of the depth image [1]
  std::string run_out;           ///< ~run_out: write the flown run (asip-run/1) here at the end
  double odom_timeout_s = 0.3;   ///< ~odom_timeout_s
  double cloud_timeout_s = 0.5;  ///< ~cloud_timeout_s
};

class OnboardNode : public LinkClock {
 public:
  /// Reads the parameters and the files (and plans when no plan is given); throws InputError /
  /// std::runtime_error for bad ones.
  OnboardNode(ros::NodeHandle& nh, ros::NodeHandle& pnh, const OnboardParams& params);
  /// Waits for the start, flies the mission, then holds until ROS shuts down.
  void Run();

  double Now() override { return ros::Time::now().toSec(); }
  void SleepUntil(double t) override;

 private:
  void OnOdometry(const nav_msgs::Odometry& msg);
  void OnCloud(const sensor_msgs::PointCloud2& msg);
  void OnDepth(const sensor_msgs::Image& msg);
  void OnCameraInfo(const sensor_msgs::CameraInfo& msg);
  void Publish(const Setpoint& sp);
  void Observe(const FlightProgress& p);
  // The coverage so far and the status (and every second the markers); `wait`: for a timer
  // tick in progress rather than skip.
  void OnStatusTimer(bool wait = false);
  void PublishMarkers();
  std::optional<Eigen::Isometry3d> SensorToWorld(const std::string& frame, const ros::Time& t);
  std::string StatusJson();
  bool Trigger(std_srvs::Trigger::Response& res, const std::function<std::string()>& act);

  OnboardParams params_;
  Scene scene_;
  Plan plan_;
  SimOptions options_;
  std::unique_ptr<LinkVehicle> link_;
  std::unique_ptr<CoverageSoFar> coverage_;  // used by the status timer only, under cov_mu_
  std::mutex cov_mu_;
  int status_ticks_ = 0;
  std::atomic<bool> start_{false};
  // What the observer saw, for the status and the markers.
  std::mutex mu_;
  int viewpoint_ = 0;
  std::vector<int> visited_;
  std::vector<Unreachable> skipped_;
  std::vector<VoxelMark> voxels_;
  size_t voxels_seen_ = 0;         // of the live maps' unexplained voxels
  std::vector<CameraPose> poses_;  // camera samples not yet in the coverage
  double pose_at_ = -1.0;
  double camera_rate_hz_ = 10.0;  // the evaluator's camera samples per second [Hz]
  CameraModel camera_;            // the plan's inspection camera
  double flown_at_ = -1.0;
  std::vector<Vec3> flown_;
  std::optional<Intrinsics> depth_k_;
  // Odometry has a queue and a thread of its own: sensor callbacks waiting for their transform
  // never delay the state the flight logic sees.
  ros::CallbackQueue odom_queue_;
  std::unique_ptr<ros::AsyncSpinner> odom_spinner_;
  tf2_ros::Buffer tf_buffer_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
  ros::Publisher pose_pub_, twist_pub_, status_pub_, plan_pub_, path_pub_, flown_pub_, ref_pub_,
      marker_pub_;
  std::vector<ros::Subscriber> subs_;
  std::vector<ros::ServiceServer> services_;
  ros::WallTimer status_timer_;
};

/// The parameters from the private node handle (missing ones keep their defaults).
OnboardParams ReadOnboardParams(ros::NodeHandle& pnh);

}  // namespace asip::ros1
