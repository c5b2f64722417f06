// The flight controller's side of a setpoint link, as the simulator node models it: each
// setpoint (position and velocity due one control period later) becomes a constant
// acceleration until the next, and a vehicle left without setpoints brakes.
#pragma once

#include "link_vehicle.h"

namespace asip::ros1 {

struct TrackingOptions {
  double control_hz = 10.0;    ///< the rate setpoints come at [Hz]
  double a_max_m_s2 = 2.0;     ///< acceleration limit per axis [m/s^2]
  double failsafe_s = 0.5;     ///< no setpoint for this long: brake to rest [s]
  double position_gain = 0.1;  ///< k of the position correction [-]
};

/// A setpoint (p*, v*) is due one control period after its stamp (the time of the state it
/// was computed from). Received at `now` in state (p, v), with T the time left until it is due
/// (1/control_hz less the latency, kept within [1/2, 1] of it), the acceleration is the one
/// that reaches v* in T, (v* - v) / T, plus a gentle correction of the position that constant
/// acceleration would miss, k (p* - p - (v + v*) T / 2) / T^2 with k = position_gain, clamped
/// per axis. The correction vanishes when the vehicle moved as the planner assumed since the
/// stamp (it then flies the planner's input exactly, latency included); for a hold (v* = 0)
/// the loop is overdamped (a = k/T^2 e - (1 + k/2)/T v: no overshoot at a_max).
class SetpointTracker {
 public:
  explicit SetpointTracker(const TrackingOptions& o = {}) : o_(o) {}
  /// A setpoint received at time now with the vehicle in state s.
  void OnSetpoint(const Setpoint& sp, const VehicleState& s, double now);
  /// The acceleration to apply at time now in state s, and the yaw to turn toward.
  Vec3 Acceleration(const VehicleState& s, double now) const;
  double yaw_goal(const VehicleState& s) const { return have_ ? yaw_ : s.yaw; }

 private:
  TrackingOptions o_;
  bool have_ = false;
  Vec3 a_ = Vec3::Zero();
  double yaw_ = 0.0;
  double at_ = 0.0;  // when the last setpoint came
};

}  // namespace asip::ros1
