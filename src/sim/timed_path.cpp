// The cluster trajectory's time law, projection and reference sampling (see timed_path.h).
#include "sim/timed_path.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "geometry/arc_length.h"

namespace asip {

namespace {
// Below this speed a segment's time comes from the acceleration limit alone [m/s].
constexpr double kSlowest = 1e-3;
}  // namespace

TimedPath::TimedPath(std::vector<Vec3> points, std::vector<YawAnchor> yaws,
                     const std::vector<SpeedCap>& caps, const UavLimits& uav,
                     const TimedPathOptions& options)
    : opts_(options) {
  if (points.empty()) throw std::invalid_argument("TimedPath: empty path");
  if (!(uav.v_max_m_s > 0) || !(uav.a_max_m_s2 > 0) || !(uav.yaw_rate_max_rad_s > 0) ||
      !(options.lateral_accel_m_s2 > 0)) {
    throw std::invalid_argument("TimedPath: v_max, a_max, yaw rate and lateral acceleration > 0");
  }
  for (const Vec3& p : points) {
    if (pts_.empty() || (p - pts_.back()).norm() > 1e-9) pts_.push_back(p);
  }
  arc_ = ArcLengths(pts_);
  // The yaw anchors unwrapped from the start yaw, so that interpolation turns the shorter way.
  yaws_.push_back({0.0, options.start_yaw_rad});
  std::stable_sort(yaws.begin(), yaws.end(),
                   [](const YawAnchor& a, const YawAnchor& b) { return a.s < b.s; });
  for (const YawAnchor& y : yaws) {
    const double s = std::clamp(y.s, 0.0, length());
    yaws_.push_back({s, yaws_.back().yaw + WrapAngle(y.yaw - yaws_.back().yaw)});
  }
  SpeedLimits(caps, uav);
  Profile(uav);
}

void TimedPath::SpeedLimits(const std::vector<SpeedCap>& caps, const UavLimits& uav) {
  const size_t n = pts_.size();
  speed_.assign(n, uav.v_max_m_s);
  for (size_t i = 1; i + 1 < n; ++i) {  // curvature: the turn over the mean adjacent length
    const Vec3 a = pts_[i] - pts_[i - 1], b = pts_[i + 1] - pts_[i];
    const double turn = std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0));
    const double kappa = turn / (0.5 * (a.norm() + b.norm()));
    if (kappa > 0) speed_[i] = std::min(speed_[i], std::sqrt(opts_.lateral_accel_m_s2 / kappa));
  }
  for (size_t i = 0; i + 1 < n; ++i) {  // yaw rate along each segment, at both its ends
    const double l = arc_[i + 1] - arc_[i];
    const double turn = std::abs(UnwrappedYawAt(arc_[i + 1]) - UnwrappedYawAt(arc_[i]));
    if (turn <= 0 || l <= 0) continue;
    const double v = uav.yaw_rate_max_rad_s * l / turn;
    speed_[i] = std::min(speed_[i], v);
    speed_[i + 1] = std::min(speed_[i + 1], v);
  }
  for (const SpeedCap& c : caps) {
    const int i = SegmentOf(c.s);
    const int j = std::min(i + 1, static_cast<int>(n) - 1);
    const int nearest = std::abs(arc_[j] - c.s) < std::abs(c.s - arc_[i]) ? j : i;
    speed_[nearest] = std::min(speed_[nearest], std::max(c.v, kSlowest));
  }
  speed_.front() = std::min(speed_.front(), opts_.start_speed_m_s);
  speed_.back() = std::min(speed_.back(), opts_.end_speed_m_s);
}

void TimedPath::Profile(const UavLimits& uav) {
  const size_t n = pts_.size();
  const double a = uav.a_max_m_s2;
  for (size_t i = 1; i < n; ++i) {
    const double l = arc_[i] - arc_[i - 1];
    speed_[i] = std::min(speed_[i], std::sqrt(speed_[i - 1] * speed_[i - 1] + 2 * a * l));
  }
  for (size_t i = n - 1; i > 0; --i) {
    const double l = arc_[i] - arc_[i - 1];
    speed_[i - 1] = std::min(speed_[i - 1], std::sqrt(speed_[i] * speed_[i] + 2 * a * l));
  }
  time_.assign(n, 0.0);
  for (size_t i = 1; i < n; ++i) {
    const double l = arc_[i] - arc_[i - 1];
    const double v = speed_[i - 1] + speed_[i];
    time_[i] = time_[i - 1] + (v > kSlowest ? 2.0 * l / v : 2.0 * std::sqrt(l / a));
  }
}

int TimedPath::SegmentOf(double s) const { return SegmentAt(arc_, s); }

Vec3 TimedPath::PointAt(double s) const { return PointAtArc(pts_, arc_, s); }

double TimedPath::SpeedAt(double s) const {
  if (pts_.size() == 1) return 0.0;
  s = std::clamp(s, 0.0, length());
  const int i = SegmentOf(s);
  const double len = arc_[i + 1] - arc_[i];
  const double u = len > 0 ? (s - arc_[i]) / len : 0.0;
  // Constant acceleration along the segment: v^2 is linear in s.
  const double v0 = speed_[i], v1 = speed_[i + 1];
  return std::sqrt(std::max(0.0, v0 * v0 + u * (v1 * v1 - v0 * v0)));
}

double TimedPath::UnwrappedYawAt(double s) const {
  if (s <= yaws_.front().s) return yaws_.front().yaw;
  for (size_t k = 1; k < yaws_.size(); ++k) {
    if (s <= yaws_[k].s) {
      const double len = yaws_[k].s - yaws_[k - 1].s;
      const double u = len > 0 ? (s - yaws_[k - 1].s) / len : 1.0;
      return yaws_[k - 1].yaw + u * (yaws_[k].yaw - yaws_[k - 1].yaw);
    }
  }
  return yaws_.back().yaw;
}

double TimedPath::YawAt(double s) const { return WrapAngle(UnwrappedYawAt(s)); }

double TimedPath::TimeAt(double s) const {
  if (pts_.size() == 1) return 0.0;
  s = std::clamp(s, 0.0, length());
  const int i = SegmentOf(s);
  const double v0 = speed_[i], v = SpeedAt(s);
  const double d = s - arc_[i];
  return time_[i] + (v0 + v > kSlowest ? 2.0 * d / (v0 + v) : 0.0);
}

double TimedPath::ArcAt(double t) const {
  if (pts_.size() == 1 || t <= 0) return 0.0;
  if (t >= duration()) return length();
  const auto it = std::upper_bound(time_.begin(), time_.end(), t);
  const int i =
      std::clamp(static_cast<int>(it - time_.begin()) - 1, 0, static_cast<int>(pts_.size()) - 2);
  const double l = arc_[i + 1] - arc_[i], T = time_[i + 1] - time_[i];
  if (!(T > 0)) return arc_[i + 1];
  const double acc = (speed_[i + 1] - speed_[i]) / T;  // constant along the segment
  const double tau = t - time_[i];
  return std::min(arc_[i] + speed_[i] * tau + 0.5 * acc * tau * tau, arc_[i] + l);
}

void TimedPath::Advance(const Vec3& p) {
  s_ = ProjectForward(pts_, arc_, p, s_, s_ + opts_.lookahead_m);
}

double TimedPath::Remaining(const Vec3& p) const {
  return (p - PointAt(s_)).norm() + (length() - s_);
}

std::vector<MpcState> TimedPath::Reference(int horizon, double dt, double cap) const {
  std::vector<MpcState> ref(static_cast<size_t>(horizon) + 1);
  // Under a cap the law runs slower: time advances by dt * min(1, cap / v) per step.
  double t = TimeAt(s_);
  for (int k = 0; k <= horizon; ++k) {
    const double s = ArcAt(t);
    const double v = s >= length() ? 0.0 : SpeedAt(s);
    const double flown = std::min(v, cap);
    ref[k].p = PointAt(s);
    const Vec3 ahead = PointAt(std::min(length(), s + 0.05)) - ref[k].p;
    ref[k].v = ahead.norm() > 1e-9 ? Vec3(ahead.normalized() * flown) : Vec3::Zero();
    t += v > kSlowest && flown < v ? dt * flown / v : dt;
  }
  return ref;
}

std::vector<Vec3> TimedPath::PointsAhead(double distance) const {
  std::vector<Vec3> out;
  for (size_t i = 0; i < pts_.size(); ++i) {
    if (arc_[i] > s_ + 1e-9 && arc_[i] <= s_ + distance) out.push_back(pts_[i]);
  }
  return out;
}

}  // namespace asip
