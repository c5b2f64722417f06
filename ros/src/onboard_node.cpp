// The onboard planner node (see onboard_node.h).
#include "onboard_node.h"

#include <fmt/format.h>
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/TwistStamped.h>
#include <std_msgs/String.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <thread>

#include "config/plan_source.h"
#include "config/sim_options_json.h"
#include "conversions.h"
#include "eval/run_metrics.h"
#include "formats/plan_json.h"
#include "formats/scene_json.h"
#include "sim/live_maps.h"

namespace asip::ros1 {

namespace {

// How long a cloud or image waits for its transform [s].
constexpr double kTfWait = 0.1;
// Flown-path samples per second [Hz].
constexpr double kFlownHz = 2.0;

double Percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<size_t>(q * (v.size() - 1) + 0.5))];
}

}  // namespace

OnboardParams ReadOnboardParams(ros::NodeHandle& pnh) {
  OnboardParams p;
  pnh.param("scene", p.scene, p.scene);
  pnh.param("plan", p.plan, p.plan);
  pnh.param("plan_config", p.plan_config, p.plan_config);
  pnh.param("method", p.method, p.method);
  pnh.param("sim_config", p.sim_config, p.sim_config);
  pnh.param("frame", p.frame, p.frame);
  pnh.param("auto_start", p.auto_start, p.auto_start);
  pnh.param("use_depth", p.use_depth, p.use_depth);
  pnh.param("depth_stride", p.depth_stride, p.depth_stride);
  pnh.param("run_out", p.run_out, p.run_out);
  pnh.param("odom_timeout_s", p.odom_timeout_s, p.odom_timeout_s);
  pnh.param("cloud_timeout_s", p.cloud_timeout_s, p.cloud_timeout_s);
  if (p.scene.empty()) throw std::runtime_error("parameter ~scene is required");
  return p;
}

OnboardNode::OnboardNode(ros::NodeHandle& nh, ros::NodeHandle& pnh, const OnboardParams& params)
    : params_(params),
      scene_(LoadScene(params.scene)),
      plan_(LoadOrMakePlan(scene_, params.plan, params.method, params.plan_config)),
      options_(params.sim_config.empty() ? SimOptions{} : LoadSimOptions(params.sim_config)) {
  ValidateSimOptions(options_);
  const LinkOptions lo{options_.control.physics_hz, options_.control.control_hz,
                       params.odom_timeout_s, params.cloud_timeout_s, options_.uav.a_max_m_s2};
  link_ = std::make_unique<LinkVehicle>(lo, this, [this](const Setpoint& sp) { Publish(sp); });
  const EvalOptions eval = EvalOptionsFromSettings(plan_.settings);
  camera_rate_hz_ = eval.camera_rate_hz;
  camera_ = eval.camera;  // the plan's camera, as the flight logic uses it
  coverage_ = std::make_unique<CoverageSoFar>(scene_, eval);
  options_.observer = [this](const FlightProgress& p) { Observe(p); };
  tf_listener_ = std::make_unique<tf2_ros::TransformListener>(tf_buffer_);
  const auto fast = ros::TransportHints().tcpNoDelay();
  pose_pub_ = nh.advertise<geometry_msgs::PoseStamped>("setpoint/pose", 10);
  twist_pub_ = nh.advertise<geometry_msgs::TwistStamped>("setpoint/twist", 10);
  status_pub_ = pnh.advertise<std_msgs::String>("status", 10, true);
  plan_pub_ = pnh.advertise<std_msgs::String>("plan", 1, true);
  path_pub_ = pnh.advertise<nav_msgs::Path>("plan_path", 1, true);
  flown_pub_ = pnh.advertise<nav_msgs::Path>("flown", 1, true);
  ref_pub_ = pnh.advertise<trajectory_msgs::MultiDOFJointTrajectory>("trajectory", 5);
  marker_pub_ = pnh.advertise<visualization_msgs::MarkerArray>("markers", 1, true);
  ros::SubscribeOptions odom = ros::SubscribeOptions::create<nav_msgs::Odometry>(
      "odom", 50, [this](const nav_msgs::Odometry::ConstPtr& m) { OnOdometry(*m); }, ros::VoidPtr(),
      &odom_queue_);
  odom.transport_hints = fast;
  subs_.push_back(nh.subscribe(odom));
  odom_spinner_ = std::make_unique<ros::AsyncSpinner>(1, &odom_queue_);
  odom_spinner_->start();
  subs_.push_back(nh.subscribe("points", 5, &OnboardNode::OnCloud, this, fast));
  if (params_.use_depth) {
    subs_.push_back(nh.subscribe("depth/image", 5, &OnboardNode::OnDepth, this, fast));
    subs_.push_back(nh.subscribe("depth/camera_info", 5, &OnboardNode::OnCameraInfo, this));
  }
  const auto service = [&](const char* name, std::function<std::string()> act) {
    services_.push_back(
        pnh.advertiseService<std_srvs::Trigger::Request, std_srvs::Trigger::Response>(
            name, [this, act](std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
              return Trigger(res, act);
            }));
  };
  service("start", [this] {
    start_ = true;
    return std::string("starting");
  });
  service("pause", [this] {
    link_->Pause();
    return std::string("pausing: brake and hold");
  });
  service("resume", [this] {
    link_->Resume();
    return std::string("resuming");
  });
  service("abort", [this] {
    link_->Abort();
    start_ = true;  // an abort before the start ends the node's mission too
    return std::string("aborting: brake and hold");
  });
  std_msgs::String plan_msg;
  plan_msg.data = PlanToJson(plan_).dump();
  plan_pub_.publish(plan_msg);
  path_pub_.publish(ToPath(plan_.path, {}, params_.frame, Now()));
  status_timer_ = nh.createWallTimer(ros::WallDuration(0.5),
                                     [this](const ros::WallTimerEvent&) { OnStatusTimer(); });
}

bool OnboardNode::Trigger(std_srvs::Trigger::Response& res,
                          const std::function<std::string()>& act) {
  res.message = act();
  res.success = true;
  return true;
}

void OnboardNode::SleepUntil(double t) {
  if (!ros::ok()) link_->Abort();  // shutting down: the mission ends where it is
  const double wait = t - Now();
  if (wait > 0) std::this_thread::sleep_for(std::chrono::duration<double>(wait));
}

void OnboardNode::OnOdometry(const nav_msgs::Odometry& msg) {
  OdomState o;
  try {
    o = FromOdometry(msg);
  } catch (const std::exception& e) {
    ROS_WARN_THROTTLE(1.0, "asip_node: odometry refused: %s", e.what());
    return;
  }
  link_->OnOdometry({o.t, o.p, o.v, o.yaw}, o.t);
  const LinkState st = link_->link_state();
  if (st == LinkState::kIdle || st == LinkState::kDone || st == LinkState::kAborted) return;
  std::lock_guard<std::mutex> lock(mu_);
  // Camera samples at the evaluator's camera rate (docs/spec.md section 4).
  const double every = 1.0 / camera_rate_hz_;
  if (o.t - pose_at_ >= every - 1e-6) {
    poses_.push_back({o.p, o.yaw, 0.0});
    pose_at_ = o.t;
  }
  if (flown_.empty() || o.t - flown_at_ >= 1.0 / kFlownHz) {
    flown_.push_back(o.p);
    flown_at_ = o.t;
  }
}

std::optional<Eigen::Isometry3d> OnboardNode::SensorToWorld(const std::string& frame,
                                                            const ros::Time& t) {
  try {
    const geometry_msgs::TransformStamped m =
        tf_buffer_.lookupTransform(params_.frame, frame, t, ros::Duration(kTfWait));
    return FromTransform(m.transform);
  } catch (const tf2::TransformException& e) {
    ROS_WARN_THROTTLE(1.0, "asip_node: no transform %s -> %s: %s", frame.c_str(),
                      params_.frame.c_str(), e.what());
    return std::nullopt;
  }
}

void OnboardNode::OnCloud(const sensor_msgs::PointCloud2& msg) {
  const std::optional<Eigen::Isometry3d> t = SensorToWorld(msg.header.frame_id, msg.header.stamp);
  if (!t) return;
  try {
    const LidarModel lidar;
    link_->OnScan(ScanFromCloud(msg, *t, lidar.range_min_m, lidar.range_max_m),
                  ScanSink::Sensor::kLidar, msg.header.stamp.toSec());
  } catch (const std::exception& e) {
    ROS_WARN_THROTTLE(1.0, "asip_node: cloud refused: %s", e.what());
  }
}

void OnboardNode::OnCameraInfo(const sensor_msgs::CameraInfo& msg) {
  try {
    const Intrinsics k = FromCameraInfo(msg);
    std::lock_guard<std::mutex> lock(mu_);
    depth_k_ = k;
  } catch (const std::exception& e) {
    ROS_WARN_THROTTLE(1.0, "asip_node: camera info refused: %s", e.what());
  }
}

void OnboardNode::OnDepth(const sensor_msgs::Image& msg) {
  std::optional<Intrinsics> k;
  {
    std::lock_guard<std::mutex> lock(mu_);
    k = depth_k_;
  }
  if (!k) return;
  const std::optional<Eigen::Isometry3d> t = SensorToWorld(msg.header.frame_id, msg.header.stamp);
  if (!t) return;
  try {
    const DepthCameraModel depth = DepthFromCamera(camera_);
    link_->OnScan(
        ScanFromDepthImage(msg, *k, *t, depth.range_min_m, depth.range_max_m, params_.depth_stride),
        ScanSink::Sensor::kDepth, msg.header.stamp.toSec());
  } catch (const std::exception& e) {
    ROS_WARN_THROTTLE(1.0, "asip_node: depth image refused: %s", e.what());
  }
}

void OnboardNode::Publish(const Setpoint& sp) {
  TrajectorySample s;
  s.t = sp.stamp;
  s.p = sp.p;
  s.v = sp.v;
  s.yaw = sp.yaw;
  pose_pub_.publish(ToPoseSetpoint(s, params_.frame, sp.stamp));
  twist_pub_.publish(ToTwistSetpoint(s, 0.0, params_.frame, sp.stamp));
}

// On the flight thread at every control period: what the status and the markers show.
void OnboardNode::Observe(const FlightProgress& p) {
  const double now = Now();
  std::vector<TrajectorySample> ref;
  const double dt = 1.0 / options_.control.control_hz;
  for (size_t k = 0; p.reference && k < p.reference->size(); ++k) {
    TrajectorySample s;
    s.t = now + static_cast<double>(k) * dt;
    s.p = (*p.reference)[k].p;
    s.v = (*p.reference)[k].v;
    ref.push_back(s);
  }
  if (!ref.empty()) ref_pub_.publish(ToTrajectory(ref, params_.frame, now));
  std::lock_guard<std::mutex> lock(mu_);
  viewpoint_ = p.viewpoint;
  visited_.clear();
  for (const Visit& v : *p.visits) visited_.push_back(v.viewpoint);
  if (p.skips) skipped_ = *p.skips;
  // The obstacles the reference map lacks, as they appear (incrementally: no map scans).
  if (p.maps) {
    const VoxelMap& unexplained = p.maps->unexplained();
    const std::vector<Vec3i>& found = p.maps->unexplained_voxels();
    for (; voxels_seen_ < found.size(); ++voxels_seen_) {
      voxels_.push_back({unexplained.CenterOf(found[voxels_seen_]), true});
    }
  }
}

std::string OnboardNode::StatusJson() {
  nlohmann::ordered_json j;
  j["format"] = "asip-status/1";
  j["state"] = LinkStateName(link_->link_state());
  j["reason"] = link_->reason();
  {
    std::lock_guard<std::mutex> lock(mu_);
    j["viewpoint"] = viewpoint_;
    j["visited"] = visited_;
    nlohmann::ordered_json skipped = nlohmann::ordered_json::array();
    for (const Unreachable& u : skipped_)
      skipped.push_back({{"id", u.viewpoint}, {"reason", u.reason}});
    j["skipped"] = skipped;
  }
  j["coverage"] = coverage_->coverage();
  const LinkStats st = link_->stats();
  j["setpoints"] = st.setpoints;
  j["setpoint_rate_hz"] = st.flying_s > 0 ? st.setpoints / st.flying_s : 0.0;
  j["control_p99_ms"] = 1e3 * Percentile(st.control_s, 0.99);
  j["round_trip_median_ms"] = 1e3 * Percentile(st.round_trip_s, 0.5);
  return j.dump();
}

void OnboardNode::OnStatusTimer(bool wait) {
  std::unique_lock<std::mutex> cov(cov_mu_, std::defer_lock);
  if (wait) {
    cov.lock();
  } else if (!cov.try_lock()) {
    return;
  }
  std::vector<CameraPose> poses;
  {
    std::lock_guard<std::mutex> lock(mu_);
    poses.swap(poses_);
  }
  coverage_->Add(poses);
  std_msgs::String m;
  m.data = StatusJson();
  status_pub_.publish(m);
  if (++status_ticks_ % 2 == 0) PublishMarkers();
}

void OnboardNode::PublishMarkers() {
  std::set<int> visited, skipped;
  std::vector<VoxelMark> voxels;
  std::vector<Vec3> flown;
  {
    std::lock_guard<std::mutex> lock(mu_);
    visited.insert(visited_.begin(), visited_.end());
    for (const Unreachable& u : skipped_) skipped.insert(u.viewpoint);
    voxels = voxels_;
    flown = flown_;
  }
  const double now = Now();
  marker_pub_.publish(LiveMarkers(*coverage_, plan_, camera_, visited, skipped, voxels,
                                  options_.map.resolution_m, params_.frame, now));
  flown_pub_.publish(ToPath(flown, {}, params_.frame, now));
}

void OnboardNode::Run() {
  link_->HoldUntil(
      [this] { return start_ || (params_.auto_start && link_->HasOdometry()) || !ros::ok(); },
      LinkState::kIdle);
  if (!ros::ok()) return;
  SimResult r = FlyMission(scene_, plan_, options_, link_.get());
  link_->Finish();
  OnStatusTimer(true);
  if (!params_.run_out.empty()) {
    FillRunMetrics(scene_, &r);
    SaveRun(r.run, params_.run_out);
    ROS_INFO("asip_node: wrote %s", params_.run_out.c_str());
  }
  link_->HoldUntil([] { return !ros::ok(); }, link_->link_state());
}

}  // namespace asip::ros1
