// What the mission's flight logic flies: a vehicle that takes an acceleration and a yaw goal
// per physics step and reports its state, with range scans arriving into the live maps. The
// in-process simulator's true world (SimVehicle) is one; the ROS node's link to a real or a
// simulated vehicle over topics is another. The flight logic never sees the true world.
#pragma once

#include <string>

#include "geometry/types.h"
#include "sensing/lidar.h"

namespace asip {

/// The vehicle's state as the flight logic knows it (the estimate, on a real vehicle).
struct VehicleState {
  double t = 0.0;         ///< time since the start of the mission [s]
  Vec3 p = Vec3::Zero();  ///< position, world frame [m]
  Vec3 v = Vec3::Zero();  ///< velocity, world frame [m/s]
  double yaw = 0.0;       ///< heading from +x toward +y [rad]
  /// Age of the odometry that p, v and yaw come from, at t; 0: fresh [s].
  double odom_age_s = 0.0;
  /// The accelerometer's reading over the last step, world frame, gravity removed: what
  /// carries dead reckoning while the odometry is lost; valid when `has_imu` [m/s^2].
  Vec3 imu_accel = Vec3::Zero();
  bool has_imu = false;
};

/// Where range scans go (the live maps).
class ScanSink {
 public:
  enum class Sensor { kLidar, kDepth, kDown };
  virtual ~ScanSink() = default;
  /// A sweep of `sensor` in the world frame.
  virtual void Insert(const Scan& scan, Sensor sensor) = 0;
};

class Vehicle {
 public:
  virtual ~Vehicle() = default;
  /// The state now.
  virtual VehicleState state() const = 0;
  /// The first look from the start: the scans taken there, into sink.
  virtual void Start(ScanSink* sink) = 0;
  /// One physics step under acceleration a (world frame, m/s^2) and toward yaw_goal (rad);
  /// `control` marks the first step of a control period (a new input). The scans that arrive
  /// during the step go into sink.
  virtual void Step(const Vec3& a, double yaw_goal, bool control, ScanSink* sink) = 0;
  /// Non-empty when the mission must end now (an operator's abort): the reason.
  virtual std::string StopReason() const { return ""; }
  /// Whether the flight logic must brake and hold on stale scans or odometry itself (the
  /// simulator); false for a vehicle that holds on them inside Step (a ROS link).
  virtual bool NeedsLinkWatch() const { return false; }
};

}  // namespace asip
