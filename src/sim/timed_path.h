// A cluster's trajectory as the MPC tracks it: a dense path with its time law (a speed profile
// under the speed, tangential and lateral acceleration and yaw-rate limits), the yaw profile
// between the viewpoints' yaws, and the reference states sampled along that time law.
#pragma once

#include <vector>

#include "local/mpc.h"
#include "world/uav.h"

namespace asip {

/// A yaw the path must hold at an arc length (a viewpoint's).
struct YawAnchor {
  double s = 0.0;    ///< arc length [m]
  double yaw = 0.0;  ///< [rad]
};

/// A speed limit at one arc length (a viewpoint flown at its capture speed).
struct SpeedCap {
  double s = 0.0;  ///< arc length [m]
  double v = 0.0;  ///< [m/s]
};

/// What the time law respects besides the UAV's v_max, a_max and yaw-rate limit.
struct TimedPathOptions {
  double lateral_accel_m_s2 = 1.0;  ///< centripetal acceleration allowed in curves [m/s^2]
  double start_speed_m_s = 0.0;     ///< speed at the start (the UAV's, re-planning in motion)
  double end_speed_m_s = 0.0;       ///< speed at the end [m/s]
  double start_yaw_rad = 0.0;       ///< yaw at the start; the profile turns from it [rad]
  double lookahead_m = 2.0;         ///< the projection searches this far past the last one [m]
};

/// The time law: per vertex of the path the largest speed that the curvature (v^2 kappa <=
/// lateral_accel), the yaw profile (v |dyaw/ds| <= yaw_rate_max), the caps and v_max allow,
/// then a forward and a backward pass (v^2 changes by at most 2 a_max ds per segment), the
/// time from constant acceleration along each segment. The yaw is linear in arc length between
/// anchors (the shorter way round), held after the last one.
class TimedPath {
 public:
  /// @throws std::invalid_argument for an empty path or non-positive limits.
  TimedPath(std::vector<Vec3> points, std::vector<YawAnchor> yaws,
            const std::vector<SpeedCap>& caps, const UavLimits& uav,
            const TimedPathOptions& options = {});

  double length() const { return arc_.back(); }
  double duration() const { return time_.back(); }  ///< [s]
  const std::vector<Vec3>& points() const { return pts_; }
  /// Arc length of the projection [m].
  double progress() const { return s_; }

  /// Moves the projection to the point nearest p within the look-ahead (never backwards).
  void Advance(const Vec3& p);
  /// Distance from p to the projection plus the arc length after it [m].
  double Remaining(const Vec3& p) const;

  Vec3 PointAt(double s) const;
  double SpeedAt(double s) const;  ///< the time law's speed [m/s]
  double YawAt(double s) const;    ///< [rad]
  double TimeAt(double s) const;   ///< time of the law at arc length s [s]
  double ArcAt(double t) const;    ///< its inverse [m]

  /// States k = 0..horizon, dt apart in the time law, from the projection's time; `cap`
  /// bounds their speed (the path is then flown more slowly) [m/s].
  std::vector<MpcState> Reference(int horizon, double dt, double cap) const;

  /// Vertices within `distance` after the projection [m].
  std::vector<Vec3> PointsAhead(double distance) const;

 private:
  int SegmentOf(double s) const;
  double UnwrappedYawAt(double s) const;
  void SpeedLimits(const std::vector<SpeedCap>& caps, const UavLimits& uav);
  void Profile(const UavLimits& uav);

  std::vector<Vec3> pts_;
  std::vector<double> arc_;    // arc length at each vertex [m]
  std::vector<double> speed_;  // the time law's speed at each vertex [m/s]
  std::vector<double> time_;   // its time at each vertex [s]
  std::vector<YawAnchor> yaws_;
  TimedPathOptions opts_;
  double s_ = 0.0;
};

}  // namespace asip
