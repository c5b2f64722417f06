// The walking person (see moving_obstacle.h).
#include "sim/moving_obstacle.h"

#include <algorithm>
#include <cmath>

#include "geometry/raycast.h"

namespace asip {

MovingObstacle::MovingObstacle(const FaultOptions& f) : f_(f) {
  const std::vector<Vec2>& path = f.person_path;
  if (f.person_speed_m_s > 0 && path.size() >= 2) {
    arc_.push_back(0.0);
    for (size_t i = 1; i < path.size(); ++i)
      arc_.push_back(arc_.back() + (path[i] - path[i - 1]).norm());
    active_ = arc_.back() > 0;
    at_ = path.front();
  }
}

Vec2 MovingObstacle::PointAt(double s) const {
  const double length = arc_.back();
  double u = std::fmod(s, 2.0 * length);
  if (u > length) u = 2.0 * length - u;  // walking back
  const std::vector<Vec2>& path = f_.person_path;
  const size_t i =
      static_cast<size_t>(std::upper_bound(arc_.begin(), arc_.end(), u) - arc_.begin());
  if (i >= arc_.size()) return path.back();
  const double seg = arc_[i] - arc_[i - 1];
  const double w = seg > 0 ? (u - arc_[i - 1]) / seg : 0.0;
  return path[i - 1] + w * (path[i] - path[i - 1]);
}

void MovingObstacle::Step(double dt, const Vec3& uav) {
  if (!active_) return;
  if (f_.person_yield_m > 0) {
    // Waits while the UAV is near where it would step to.
    const Vec2 ahead = PointAt(walked_ + f_.person_speed_m_s * dt);
    const Vec3 half = 0.5 * f_.person_size_m;
    const Vec3 lo(ahead.x() - half.x(), ahead.y() - half.y(), 0.0);
    const Vec3 hi(ahead.x() + half.x(), ahead.y() + half.y(), f_.person_size_m.z());
    const Vec3 d = (lo - uav).cwiseMax(uav - hi).cwiseMax(0.0);
    if (d.norm() < f_.person_yield_m) return;
  }
  walked_ += f_.person_speed_m_s * dt;
  at_ = PointAt(walked_);
}

Aabb3 MovingObstacle::box() const {
  const Vec3 half = 0.5 * f_.person_size_m;
  return {Vec3(at_.x() - half.x(), at_.y() - half.y(), 0.0),
          Vec3(at_.x() + half.x(), at_.y() + half.y(), f_.person_size_m.z())};
}

double MovingObstacle::Clearance(const Vec3& p) const {
  if (!active_) return std::numeric_limits<double>::infinity();
  const Aabb3 b = box();
  const Vec3 d = (b.min - p).cwiseMax(p - b.max);
  return d.cwiseMax(0.0).norm() + std::min(0.0, d.maxCoeff());
}

void MovingObstacle::Occlude(Scan* scan) const {
  if (!active_) return;
  const Aabb3 b = box();
  for (size_t i = 0; i < scan->points.size(); ++i) {
    const Vec3 ray = scan->points[i] - scan->origin;
    const double range = ray.norm();
    if (!(range > 0)) continue;
    const Vec3 dir = ray / range;
    const double t = RayBoxEntry(scan->origin, dir, b);
    if (t < range) {
      scan->points[i] = scan->origin + t * dir;
      scan->hit[i] = 1;
    }
  }
}

}  // namespace asip
