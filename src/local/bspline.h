// Uniform B-splines in 3D: evaluation by de Boor's algorithm, derivative splines, sampling, and
// conversions between samples at the knots and control points (the static planner's trajectory).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "geometry/types.h"

namespace asip {

/// A uniform B-spline of degree p over control points P_0..P_{n-1} with knot interval dt:
/// knots t_j = (j - p) dt, so that the curve is defined on [0, (n - p) dt] and segment
/// i = floor(t / dt) depends on P_i..P_{i+p} only. With the first p control points equal the
/// curve starts there at rest (zero velocity and acceleration for p = 3), likewise at the end.
class UniformBSpline {
 public:
  /// @throws std::invalid_argument when the degree is not in 0..7, there are fewer than degree + 1
  /// control points, the interval is not positive or a control point is not finite.
  UniformBSpline(Eigen::Matrix3Xd control_points, double interval, int degree = 3);

  int degree() const { return degree_; }
  double interval() const { return dt_; }
  int num_control_points() const { return static_cast<int>(ctrl_.cols()); }
  int num_segments() const { return num_control_points() - degree_; }
  /// Length of the time domain [s].
  double duration() const { return num_segments() * dt_; }
  const Eigen::Matrix3Xd& control_points() const { return ctrl_; }

  /// Changes the knot interval (time scaling: velocities scale by old / new) [s].
  void set_interval(double interval);

  /// Position at time t [s], t clamped to [0, duration()].
  Vec3 Evaluate(double t) const;
  /// The derivative: degree p - 1, control points (P_{i+1} - P_i) / dt, same domain.
  /// @throws std::logic_error for a degree-0 (piecewise constant) spline.
  UniformBSpline Derivative() const;

  /// Positions every `step` seconds from 0 to duration() (the end always included).
  std::vector<Vec3> Sample(double step) const;
  /// Positions at the knots t = 0, dt, ..., duration(): num_segments() + 1 points.
  std::vector<Vec3> KnotSamples() const;

  /// Largest norm of the control points of the `order`-th derivative (an upper bound of the
  /// speed for order 1, of the acceleration for order 2, by the convex hull property).
  double MaxDerivativeBound(int order) const;

 private:
  Eigen::Matrix3Xd ctrl_;
  double dt_;
  int degree_;
};

/// Matrix M of a uniform cubic segment: p(u) = [1 u u^2 u^3] M [P_i P_{i+1} P_{i+2} P_{i+3}]'
/// for u in [0, 1].
Eigen::Matrix4d CubicBasisMatrix();

/// Control points of the cubic uniform B-spline with knot interval `interval` that passes
/// through `samples` at the knots t = 0, dt, ..., with the given end velocities and
/// accelerations (least squares over the K + 5 conditions, K + 3 control points for K + 1
/// samples). @throws std::invalid_argument for fewer than 2 samples or a non-positive interval.
Eigen::Matrix3Xd CubicControlPointsFromSamples(const std::vector<Vec3>& samples, double interval,
                                               const Vec3& start_velocity = Vec3::Zero(),
                                               const Vec3& end_velocity = Vec3::Zero(),
                                               const Vec3& start_acceleration = Vec3::Zero(),
                                               const Vec3& end_acceleration = Vec3::Zero());

/// Positions along a polyline at the given arc lengths [m] (clamped to its ends).
/// @throws std::invalid_argument for an empty polyline.
std::vector<Vec3> PointsAtArcLengths(const std::vector<Vec3>& polyline,
                                     const std::vector<double>& arc_lengths);

/// Arc lengths at times 0, dt, 2 dt, ... of a rest-to-rest trapezoidal (or triangular) speed
/// profile over a path of `length` [m] with speed limit v_max [m/s] and acceleration a_max
/// [m/s^2], ceil(duration / interval) + 1 entries, the last one `length`.
/// @throws std::invalid_argument for non-positive limits or interval, or a negative length.
std::vector<double> TrapezoidalArcLengths(double length, double v_max, double a_max,
                                          double interval);

/// Duration of that profile [s].
double TrapezoidalDuration(double length, double v_max, double a_max);

}  // namespace asip
