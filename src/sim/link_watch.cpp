// The flight logic's watch over its data (see link_watch.h).
#include "sim/link_watch.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace asip {

namespace {

// Gains of the hold at the stopping point [1/s^2, 1/s] and of the descent's speed [1/s].
constexpr double kHoldKp = 2.0, kHoldKd = 2.5, kDescentKv = 2.0;
// The landing ends this near its height and this slow [m, m/s].
constexpr double kLandedWithin = 0.02, kLandedSpeed = 0.05;
// The landing stops this far above the UAV radius over what is below [m].
constexpr double kLandingMargin = 0.05;

}  // namespace

LinkWatch::LinkWatch(const SimOptions& o, LiveMaps* maps, bool enabled)
    : o_(o), maps_(*maps), enabled_(enabled), dt_(1.0 / o.control.physics_hz) {}

void LinkWatch::Insert(const Scan& scan, Sensor sensor) {
  if (sensor == Sensor::kLidar) lidar_seen_ = true;
  if (sensor == Sensor::kDepth) depth_seen_ = true;
  maps_.Insert(scan, sensor);
}

std::string LinkWatch::StaleReason(const VehicleState& s) const {
  const FaultOptions& f = o_.faults;
  if (s.odom_age_s > f.odom_stale_after_s) {
    return fmt::format("odometry is {:.2f} s old (limit {:g} s)", s.odom_age_s,
                       f.odom_stale_after_s);
  }
  if (s.t - lidar_at_ > f.scan_stale_after_s) {
    return fmt::format("the last LiDAR scan is {:.2f} s old (limit {:g} s)", s.t - lidar_at_,
                       f.scan_stale_after_s);
  }
  if (o_.sensors.depth_hz > 0 && s.t - depth_at_ > f.scan_stale_after_s) {
    return fmt::format("the last depth image is {:.2f} s old (limit {:g} s)", s.t - depth_at_,
                       f.scan_stale_after_s);
  }
  return "";
}

LinkWatch::Action LinkWatch::Observe(const VehicleState& s, const Vec3& a) {
  if (!enabled_) return action_;
  const FaultOptions& f = o_.faults;
  if (lidar_seen_) lidar_at_ = s.t;
  if (depth_seen_) depth_at_ = s.t;
  lidar_seen_ = depth_seen_ = false;
  if (s.odom_age_s > 0) {  // dead reckoning from the last fresh estimate
    const double dt = s.t - t_;
    p_ += v_ * dt + 0.5 * a * dt * dt;
    v_ += a * dt;
  } else {
    p_ = s.p;
    v_ = s.v;
  }
  t_ = s.t;
  if (action_ != Action::kFly) held_s_ += dt_;
  if (action_ == Action::kLand) {
    if (std::abs(p_.z() - hold_p_.z()) <= kLandedWithin && v_.norm() < kLandedSpeed &&
        stop_reason_.empty()) {
      stop_reason_ = fmt::format(
          "odometry lost for more than {:g} s: landed in place at ({:.2f}, {:.2f}, {:.2f})",
          f.land_after_s, hold_p_.x(), hold_p_.y(), hold_p_.z());
    }
    return action_;
  }
  const std::string why = StaleReason(s);
  if (why.empty()) {
    action_ = Action::kFly;
    reason_.clear();
    return action_;
  }
  if (action_ == Action::kFly) {  // brake to the stopping point from the known state
    ++holds_;
    hold_p_ = p_ + v_ * (v_.norm() / (2.0 * o_.uav.a_max_m_s2));
  }
  reason_ = why;
  action_ = Action::kHold;
  if (s.odom_age_s > f.land_after_s) {
    action_ = Action::kLand;
    hold_p_.z() = std::min(hold_p_.z(), LandingHeight());
    reason_ = fmt::format("odometry lost for {:.2f} s (limit {:g} s): landing in place",
                          s.odom_age_s, f.land_after_s);
  }
  return action_;
}

Vec3 LinkWatch::Input() const {
  const double a_max = o_.uav.a_max_m_s2;
  Vec3 a = kHoldKp * (hold_p_ - p_) - kHoldKd * v_;
  if (action_ == Action::kLand) {
    const double speed = o_.faults.land_speed_m_s;
    const double vz = std::clamp(kDescentKv * (hold_p_.z() - p_.z()), -speed, speed);
    a.z() = kDescentKv * (vz - v_.z());
  }
  return a.cwiseMax(-a_max).cwiseMin(a_max);
}

double LinkWatch::LandingHeight() const {
  const VoxelMap& m = maps_.obstacles();
  const double res = m.resolution();
  const double r = o_.uav.radius_m;
  double surface = 0.0;
  for (double z = p_.z() - r; z > 0; z -= res) {
    const Vec3i idx = m.IndexOf(Vec3(p_.x(), p_.y(), z));
    if (m.StateAt(idx) == VoxelState::kOccupied) {
      surface = m.CenterOf(idx).z() + 0.5 * res;  // the voxel's top
      break;
    }
  }
  return surface + r + kLandingMargin;
}

}  // namespace asip
