// Basic value types shared by every layer: 2D/3D points and vectors in metres (world frame,
// z up, yaw measured from +x toward +y), and small angle helpers.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <vector>

namespace asip {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
using Polyline2 = std::vector<Vec2>;

// Written out rather than std::numbers::pi: this header is also compiled as C++17, by the ROS 1
// adapter (ros/), whose message headers do not compile as C++20.
constexpr double kPi = 3.14159265358979323846;

inline double DegToRad(double deg) { return deg * kPi / 180.0; }
inline double RadToDeg(double rad) { return rad * 180.0 / kPi; }

/// Wraps an angle to [-pi, pi].
inline double WrapAngle(double a) {
  constexpr double kTwoPi = 2.0 * kPi;
  double x = a + kPi;
  // fmod's result is exact, so the two common cases skip it for the same bits: x already in
  // [0, 2 pi), or in [2 pi, 4 pi) where x - 2 pi is exact (Sterbenz).
  if (x >= kTwoPi && x < 2.0 * kTwoPi) {
    x -= kTwoPi;
  } else if (!(x >= 0.0 && x < kTwoPi)) {  // far out, or NaN
    x = std::fmod(x, kTwoPi);
    if (x < 0) x += kTwoPi;
  }
  return x - kPi;
}

/// z component of the 2D cross product a x b.
inline double Cross2(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

/// Left-hand perpendicular (rotation by +90 degrees).
inline Vec2 Perp(const Vec2& v) { return {-v.y(), v.x()}; }

inline Vec2 Xy(const Vec3& p) { return {p.x(), p.y()}; }

}  // namespace asip
