// The flight logic's watch over its data (see link_watch.h).
#include "sim/link_watch.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace asip {

namespace {

// Gains of the hold at the stopping point [1/s^2, 1/s] and of the descent's speed [1/s].
constexpr double kHoldKp = 2.0, kHoldKd = 2.5, kDescentKv = 2.0;
// The landing ends this near its height and this slow [m, m/s].
constexpr double kLandedWithin = 0.02, kLandedSpeed = 0.05;
// The landing stops this far above the UAV radius over what is below [m].
constexpr double kLandingMargin = 0.05;
// While blind the UAV keeps this far beyond its radius from the LiDAR's returns at its height,
// and counts returns within this height of the sensor as at its height [m].
constexpr double kKeepOutMargin = 0.2;

// The offset from the sensor of the scan's nearest return within `band` of its height
// (returns above and below belong to the ceiling, the floor or the landing surface).
bool NearestSideReturn(const Scan& scan, double band, Vec3* offset) {
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < scan.points.size(); ++i) {
    if (!scan.hit[i]) continue;
    const Vec3 d = scan.points[i] - scan.origin;
    if (std::abs(d.z()) > band) continue;
    const double n = d.head<2>().norm();
    if (n < best) {
      best = n;
      *offset = d;
    }
  }
  return std::isfinite(best);
}

// The height of the sensor over the scan's nearest return below it.
bool NearestBelow(const Scan& scan, double* height) {
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < scan.points.size(); ++i) {
    if (scan.hit[i]) best = std::min(best, scan.origin.z() - scan.points[i].z());
  }
  if (!std::isfinite(best)) return false;
  *height = best;
  return true;
}

}  // namespace

LinkWatch::LinkWatch(const SimOptions& o, LiveMaps* maps, bool enabled)
    : o_(o), maps_(*maps), enabled_(enabled), dt_(1.0 / o.control.physics_hz) {}

void LinkWatch::Insert(const Scan& scan, Sensor sensor) {
  if (sensor == Sensor::kLidar) {
    lidar_seen_ = true;
    Vec3 offset = Vec3::Zero();
    nearest_valid_ = NearestSideReturn(scan, o_.uav.radius_m, &offset);
    if (nearest_valid_) nearest_ = p_.head<2>() + offset.head<2>();
  }
  if (sensor == Sensor::kDown) below_valid_ = NearestBelow(scan, &below_);
  if (sensor == Sensor::kDepth) depth_seen_ = true;
  if (!blind_) maps_.Insert(scan, sensor);  // without odometry a scan has no pose to go in at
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
  const bool was_blind = blind_;
  blind_ = s.odom_age_s > 0;
  if (blind_) {  // dead reckoning from the last fresh estimate
    const Vec3 acc = s.has_imu ? s.imu_accel : a;
    const double dt = s.t - t_;
    p_ += v_ * dt + 0.5 * acc * dt * dt;
    v_ += acc * dt;
  } else {
    p_ = s.p;
    v_ = s.v;
  }
  t_ = s.t;
  if (action_ != Action::kFly) held_s_ += dt_;
  if (blind_ && action_ != Action::kFly) KeepOff();
  if (action_ == Action::kLand) {
    if (was_blind && !blind_ && stop_reason_.empty()) {  // land where the UAV is found to be
      hold_p_ = Vec3(p_.x(), p_.y(), std::min(hold_p_.z(), LandingHeight()));
    }
    if (std::abs(HeightToGo()) <= kLandedWithin && v_.norm() < kLandedSpeed &&
        stop_reason_.empty()) {
      stop_reason_ = fmt::format(
          "odometry lost for more than {:g} s: landed in place at ({:.2f}, {:.2f}, {:.2f})",
          f.land_after_s, p_.x(), p_.y(), p_.z());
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
    const double vz = std::clamp(-kDescentKv * HeightToGo(), -speed, speed);
    a.z() = kDescentKv * (vz - v_.z());
  }
  return a.cwiseMax(-a_max).cwiseMin(a_max);
}

double LinkWatch::HeightToGo() const {
  if (blind_ && below_valid_) return below_ - (o_.uav.radius_m + kLandingMargin);
  return p_.z() - hold_p_.z();
}

void LinkWatch::KeepOff() {
  if (!nearest_valid_) return;
  const double keep_out = o_.uav.radius_m + kKeepOutMargin;
  const Vec2 d = nearest_ - p_.head<2>();
  const double n = d.norm();
  if (n >= keep_out || n <= 0) return;
  // The hold point goes back to keep_out from the return, along the line from it to the UAV.
  const Vec2 away = -d / n;
  const double along = (hold_p_.head<2>() - nearest_).dot(away);
  if (along < keep_out) hold_p_.head<2>() += away * (keep_out - along);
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
