// Following a polyline with the MPC: a monotone projection of the UAV onto it and the N + 1
// reference states ahead, slowing for sharp corners and coming to rest at its end.
#pragma once

#include <limits>
#include <vector>

#include "local/mpc.h"

namespace asip {

struct FollowOptions {
  double v_ref = 0.9;             ///< cruise speed of the reference [m/s]
  double a_ref = 0.6;             ///< deceleration the reference plans with [m/s^2]
  double corner_speed_min = 0.2;  ///< reference speed at a reversal of direction [m/s]
  double lookahead_m = 2.0;       ///< the projection searches this far past the last one [m]
};

class PathFollower {
 public:
  /// @throws std::invalid_argument for an empty polyline.
  explicit PathFollower(std::vector<Vec3> polyline, const FollowOptions& options = {});

  /// Moves the projection to the point of the polyline nearest p within the look-ahead (never
  /// backwards).
  void Advance(const Vec3& p);

  /// Arc length of the projection [m].
  double progress() const { return s_; }
  double length() const { return arc_.back(); }
  const std::vector<Vec3>& polyline() const { return pts_; }
  /// Distance left: from p to the projection plus the arc length after it [m].
  double Remaining(const Vec3& p) const;

  Vec3 PointAt(double s) const;
  /// Reference states k = 0..horizon, dt apart, starting at the projection.
  std::vector<MpcState> Reference(int horizon, double dt) const;

  /// Caps the reference speed (on top of v_ref and the corners) until changed; infinity
  /// lifts the cap [m/s].
  void set_speed_cap(double v) { cap_ = v; }

  /// Points of the polyline after the projection (the end included).
  std::vector<Vec3> PointsAhead() const;

 private:
  int SegmentOf(double s) const;
  double SpeedAt(double s) const;

  std::vector<Vec3> pts_;
  std::vector<double> arc_;           // arc length at each vertex [m]
  std::vector<double> vertex_speed_;  // reference speed allowed at each vertex [m/s]
  FollowOptions opts_;
  double s_ = 0.0;
  double cap_ = std::numeric_limits<double>::infinity();
};

}  // namespace asip
