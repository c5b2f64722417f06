// The simulator node (see sim_node.h).
#include "sim_node.h"

#include <fmt/format.h>
#include <std_msgs/String.h>

#include <chrono>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <thread>

#include "config/sim_options_json.h"
#include "formats/scene_json.h"

namespace asip::ros1 {

SimNodeParams ReadSimNodeParams(ros::NodeHandle& pnh) {
  SimNodeParams p;
  pnh.param("scene", p.scene, p.scene);
  pnh.param("sim_config", p.sim_config, p.sim_config);
  pnh.param("frame", p.frame, p.frame);
  pnh.param("body_frame", p.body_frame, p.body_frame);
  pnh.param("camera_frame", p.camera_frame, p.camera_frame);
  pnh.param("failsafe_s", p.failsafe_s, p.failsafe_s);
  pnh.param("odom_gap_start_s", p.odom_gap_start_s, p.odom_gap_start_s);
  pnh.param("odom_gap_s", p.odom_gap_s, p.odom_gap_s);
  if (p.scene.empty()) throw std::runtime_error("parameter ~scene is required");
  return p;
}

SimNode::SimNode(ros::NodeHandle& nh, const SimNodeParams& params)
    : params_(params),
      truth_(LoadScene(params.scene)),
      options_(params.sim_config.empty() ? SimOptions{} : LoadSimOptions(params.sim_config)) {
  ValidateSimOptions(options_);
  world_ = std::make_unique<SimVehicle>(truth_, options_);
  tracker_ = SetpointTracker({options_.control.control_hz, options_.uav.a_max_m_s2,
                              params.failsafe_s, TrackingOptions{}.position_gain});
  depth_k_ = IntrinsicsOf(world_->sensors().depth());
  odom_pub_ = nh.advertise<nav_msgs::Odometry>("odom", 10);
  cloud_pub_ = nh.advertise<sensor_msgs::PointCloud2>("points", 5);
  depth_pub_ = nh.advertise<sensor_msgs::Image>("depth/image", 5);
  info_pub_ = nh.advertise<sensor_msgs::CameraInfo>("depth/camera_info", 5);
  status_pub_ = nh.advertise<std_msgs::String>("asip_sim/status", 5, true);
  pose_sub_ =
      nh.subscribe("setpoint/pose", 10, &SimNode::OnPose, this, ros::TransportHints().tcpNoDelay());
  twist_sub_ = nh.subscribe("setpoint/twist", 10, &SimNode::OnTwist, this,
                            ros::TransportHints().tcpNoDelay());
  tf_ = std::make_unique<tf2_ros::TransformBroadcaster>();
  static_tf_ = std::make_unique<tf2_ros::StaticTransformBroadcaster>();
  // The depth camera looks along the body x axis from the body's origin.
  static_tf_->sendTransform(ToTransformStamped(OpticalToWorld(CameraPose{Vec3::Zero(), 0.0, 0.0}),
                                               params_.body_frame, params_.camera_frame,
                                               ros::Time::now().toSec()));
}

void SimNode::OnPose(const geometry_msgs::PoseStamped& msg) {
  std::lock_guard<std::mutex> lock(mu_);
  pose_ = msg;
  TrackIfPaired();
}

void SimNode::OnTwist(const geometry_msgs::TwistStamped& msg) {
  std::lock_guard<std::mutex> lock(mu_);
  twist_ = msg;
  TrackIfPaired();
}

// A pose and a twist of one stamp are one setpoint; it is answered with odometry at once.
void SimNode::TrackIfPaired() {
  if (pose_.header.stamp != twist_.header.stamp || pose_.header.stamp.isZero()) return;
  Setpoint sp;
  sp.stamp = pose_.header.stamp.toSec();
  sp.p = Vec3(pose_.pose.position.x, pose_.pose.position.y, pose_.pose.position.z);
  const auto& q = pose_.pose.orientation;
  sp.yaw = YawOf(Eigen::Quaterniond(q.w, q.x, q.y, q.z));
  sp.v = Vec3(twist_.twist.linear.x, twist_.twist.linear.y, twist_.twist.linear.z);
  const double now = ros::Time::now().toSec();
  if (first_setpoint_ < 0) first_setpoint_ = now;
  tracker_.OnSetpoint(sp, world_->state(), now);
  pose_.header.stamp = ros::Time(0);  // consumed
  PublishState(now);
}

void SimNode::PublishState(double now) {
  const VehicleState s = world_->state();
  const double since = first_setpoint_ < 0 ? -1.0 : now - first_setpoint_;
  if (params_.odom_gap_start_s >= 0 && since >= params_.odom_gap_start_s &&
      since < params_.odom_gap_start_s + params_.odom_gap_s) {
    return;  // the odometry dropout
  }
  OdomState o;
  o.t = now;
  o.p = s.p;
  o.v = s.v;
  o.yaw = s.yaw;
  o.q = LevelAttitude(s.yaw);
  odom_pub_.publish(ToOdometry(o, params_.frame, params_.body_frame));
  tf_->sendTransform(
      ToTransformStamped(BodyToWorldFrame(s.p, s.yaw), params_.frame, params_.body_frame, now));
}

void SimNode::Insert(const Scan& scan, Sensor sensor) {
  const VehicleState s = world_->state();
  if (sensor == Sensor::kDepth) {
    const Eigen::Isometry3d cam = OpticalToWorld(CameraPose{s.p, s.yaw, 0.0});
    sensor_msgs::Image img = DepthImageFromScan(scan, depth_k_, cam, params_.camera_frame, now_);
    info_pub_.publish(ToCameraInfo(depth_k_, params_.camera_frame, now_));
    depth_pub_.publish(img);
    return;
  }
  // The LiDAR and the down sensor sit at the body's origin: their clouds in the body frame.
  const Eigen::Isometry3d world_to_body = BodyToWorldFrame(s.p, s.yaw).inverse();
  cloud_pub_.publish(CloudFromScan(scan, world_to_body, params_.body_frame, now_));
}

void SimNode::PublishStatus() {
  nlohmann::ordered_json j;
  j["format"] = "asip-sim-status/1";
  j["t"] = world_->state().t;
  j["collisions"] = world_->collisions();
  j["min_clearance_m"] = std::isfinite(world_->min_clearance_m()) ? world_->min_clearance_m() : -1;
  std_msgs::String m;
  m.data = j.dump();
  status_pub_.publish(m);
}

void SimNode::Run() {
  using Clock = std::chrono::steady_clock;
  const auto dt = std::chrono::duration<double>(1.0 / options_.control.physics_hz);
  const int status_every = StepsPer(options_.control.physics_hz, 2.0);
  {
    std::lock_guard<std::mutex> lock(mu_);
    now_ = ros::Time::now().toSec();
    PublishState(now_);
    world_->Start(this);
  }
  auto next = Clock::now();
  for (int64_t step = 1; ros::ok(); ++step) {
    next += std::chrono::duration_cast<Clock::duration>(dt);
    std::this_thread::sleep_until(next);
    std::lock_guard<std::mutex> lock(mu_);
    now_ = ros::Time::now().toSec();
    const VehicleState s = world_->state();
    world_->Step(tracker_.Acceleration(s, now_), tracker_.yaw_goal(s), false, this);
    PublishState(now_);
    if (step % status_every == 0) PublishStatus();
  }
  std::lock_guard<std::mutex> lock(mu_);
  PublishStatus();
}

}  // namespace asip::ros1
