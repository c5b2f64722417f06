// Polyline following for the MPC: projection, corner speeds, reference sampling.
#include "sim/path_follow.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "geometry/arc_length.h"

namespace asip {

PathFollower::PathFollower(std::vector<Vec3> polyline, const FollowOptions& options)
    : opts_(options) {
  if (polyline.empty()) throw std::invalid_argument("PathFollower: empty polyline");
  for (const Vec3& p : polyline) {
    if (pts_.empty() || (p - pts_.back()).norm() > 1e-9) pts_.push_back(p);
  }
  arc_ = ArcLengths(pts_);
  vertex_speed_.assign(pts_.size(), opts_.v_ref);
  vertex_speed_.back() = 0.0;
  for (size_t i = 1; i + 1 < pts_.size(); ++i) {
    const Vec3 a = (pts_[i] - pts_[i - 1]).normalized();
    const Vec3 b = (pts_[i + 1] - pts_[i]).normalized();
    const double c = a.dot(b);  // cosine of the turn
    vertex_speed_[i] = std::max(opts_.corner_speed_min, opts_.v_ref * std::max(0.0, c));
  }
}

int PathFollower::SegmentOf(double s) const { return SegmentAt(arc_, s); }

Vec3 PathFollower::PointAt(double s) const { return PointAtArc(pts_, arc_, s); }

double PathFollower::SpeedAt(double s) const {
  // Limited by every vertex ahead within stopping reach: v^2 <= v_i^2 + 2 a (s_i - s).
  double v = opts_.v_ref;
  for (size_t i = static_cast<size_t>(SegmentOf(s)) + 1; i < pts_.size(); ++i) {
    const double d = arc_[i] - s;
    if (d < 0) continue;
    v = std::min(v, std::sqrt(vertex_speed_[i] * vertex_speed_[i] + 2.0 * opts_.a_ref * d));
    if (d > opts_.v_ref * opts_.v_ref / (2.0 * opts_.a_ref)) break;
  }
  return v;
}

void PathFollower::Advance(const Vec3& p) {
  s_ = ProjectForward(pts_, arc_, p, s_, s_ + opts_.lookahead_m);
}

double PathFollower::Remaining(const Vec3& p) const {
  return (p - PointAt(s_)).norm() + (length() - s_);
}

std::vector<MpcState> PathFollower::Reference(int horizon, double dt) const {
  std::vector<MpcState> ref(static_cast<size_t>(horizon) + 1);
  double s = s_;
  for (int k = 0; k <= horizon; ++k) {
    const double v = s >= length() ? 0.0 : std::min(cap_, SpeedAt(s));
    ref[k].p = PointAt(s);
    const Vec3 ahead = PointAt(std::min(length(), s + 0.05)) - ref[k].p;
    ref[k].v = ahead.norm() > 1e-9 ? Vec3(ahead.normalized() * v) : Vec3::Zero();
    s = std::min(length(), s + v * dt);
  }
  return ref;
}

std::vector<Vec3> PathFollower::PointsAhead() const {
  std::vector<Vec3> out;
  for (size_t i = 0; i < pts_.size(); ++i) {
    if (arc_[i] > s_ + 1e-9) out.push_back(pts_[i]);
  }
  if (out.empty()) out.push_back(pts_.back());
  return out;
}

}  // namespace asip
