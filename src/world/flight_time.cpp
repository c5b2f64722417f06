#include "world/flight_time.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace asip {

namespace {

constexpr double kAngleEps = 1e-9;  // turning angles closer than this to 0 or pi are those [rad]

void CheckInputs(const UavLimits& uav, const FlightTimeOptions& o) {
  if (!(uav.v_max_m_s > 0) || !(uav.a_max_m_s2 > 0) || !(uav.yaw_rate_max_rad_s > 0)) {
    throw std::invalid_argument(fmt::format(
        "flight time: v_max ({:g}), a_max ({:g}) and yaw_rate_max ({:g}) must be positive",
        uav.v_max_m_s, uav.a_max_m_s2, uav.yaw_rate_max_rad_s));
  }
  if (!(o.viewpoint_tolerance_m >= 0) || !(o.corner_tolerance_m >= 0) ||
      !(o.reach_tolerance_m >= 0) || !(o.viewpoint_match_m >= 0)) {
    throw std::invalid_argument(fmt::format(
        "flight time: tolerances must be non-negative (viewpoint {:g}, corner {:g}, "
        "reach {:g}, match {:g} m)",
        o.viewpoint_tolerance_m, o.corner_tolerance_m, o.reach_tolerance_m, o.viewpoint_match_m));
  }
}

// Time of one straight piece of length len entered at speed u and left at speed w, under
// v_max and a (|u^2 - w^2| <= 2 a len holds after the two passes): trapezoidal where the
// piece reaches v_max, triangular where it does not.
double PieceTime(double u, double w, double len, double v_max, double a) {
  if (len <= 0) return 0.0;
  const double peak = std::min(v_max, std::sqrt((2 * a * len + u * u + w * w) / 2));
  if (peak <= 0) return 0.0;
  const double ramps = (2 * peak * peak - u * u - w * w) / (2 * a);  // distance accelerating
  const double cruise = std::max(0.0, len - ramps);
  return std::max(0.0, peak - u) / a + std::max(0.0, peak - w) / a + cruise / peak;
}

// The turning angle at vertex i of `pts` (0 = straight on, pi = reversal).
double TurnAngle(const std::vector<Vec3>& pts, size_t i) {
  const Vec3 a = (pts[i] - pts[i - 1]).normalized();
  const Vec3 b = (pts[i + 1] - pts[i]).normalized();
  return std::acos(std::clamp(a.dot(b), -1.0, 1.0));
}

// The path flown: the plan's path, or its viewpoints in order; consecutive repeats dropped.
std::vector<Vec3> FlownPath(const Plan& plan) {
  std::vector<Vec3> raw = plan.path;
  if (raw.empty()) {
    for (const Viewpoint& v : plan.viewpoints) raw.push_back(v.p);
  }
  std::vector<Vec3> pts;
  for (const Vec3& p : raw) {
    if (pts.empty() || (p - pts.back()).norm() > 1e-9) pts.push_back(p);
  }
  return pts;
}

// For each viewpoint in order, the path vertex that is its stop (vertices never go back), or
// -1 when no vertex from the previous stop on lies within match_m of it.
std::vector<int> MatchViewpoints(const std::vector<Vec3>& pts, const std::vector<Viewpoint>& vps,
                                 double match_m) {
  std::vector<int> at(vps.size(), -1);
  size_t from = 0;
  for (size_t k = 0; k < vps.size(); ++k) {
    for (size_t j = from; j < pts.size(); ++j) {
      if ((pts[j] - vps[k].p).norm() <= match_m) {
        at[k] = static_cast<int>(j);
        from = j;
        break;
      }
    }
  }
  return at;
}

}  // namespace

std::string FlightModeName(FlightMode mode) {
  return mode == FlightMode::kFlyThrough ? "fly-through" : "stop";
}

FlightMode ParseFlightMode(const std::string& name) {
  if (name == "stop") return FlightMode::kStopAtViewpoints;
  if (name == "fly-through") return FlightMode::kFlyThrough;
  throw std::invalid_argument(
      fmt::format("flight mode '{}' is not one of: stop, fly-through", name));
}

double CornerSpeed(double turn_rad, double len_in, double len_out, double tolerance_m,
                   const UavLimits& uav) {
  if (tolerance_m <= 0 || turn_rad >= kPi - kAngleEps) return 0.0;
  if (turn_rad <= kAngleEps) return uav.v_max_m_s;
  // The arc tangent to both pieces whose midpoint lies tolerance_m from the vertex has radius
  // tol cos(turn / 2) / (1 - cos(turn / 2)); its tangent points lie r tan(turn / 2) from the
  // vertex, which must fit in half of the shorter piece.
  const double c = std::cos(turn_rad / 2);
  const double r_tol = tolerance_m * c / (1 - c);
  const double r_fit = 0.5 * std::min(len_in, len_out) / std::tan(turn_rad / 2);
  return std::min(uav.v_max_m_s, std::sqrt(uav.a_max_m_s2 * std::min(r_tol, r_fit)));
}

std::vector<double> PieceTimes(const std::vector<Vec3>& pts,
                               const std::vector<double>& vertex_tolerance_m,
                               const std::vector<double>& vertex_speed_cap, const UavLimits& uav) {
  const size_t n = pts.size();
  if (n < 2) return {};
  const double a = uav.a_max_m_s2;
  std::vector<double> len(n - 1);
  for (size_t i = 0; i + 1 < n; ++i) len[i] = (pts[i + 1] - pts[i]).norm();
  // Speed limits at the vertices: rest at both ends, the corner speed inside.
  std::vector<double> v(n, 0.0);
  for (size_t i = 1; i + 1 < n; ++i) {
    v[i] = std::min(vertex_speed_cap[i],
                    CornerSpeed(TurnAngle(pts, i), len[i - 1], len[i], vertex_tolerance_m[i], uav));
  }
  // Forward pass (what acceleration reaches), backward pass (what braking allows).
  for (size_t i = 0; i + 1 < n; ++i)
    v[i + 1] = std::min(v[i + 1], std::sqrt(v[i] * v[i] + 2 * a * len[i]));
  for (size_t i = n - 1; i > 0; --i)
    v[i - 1] = std::min(v[i - 1], std::sqrt(v[i] * v[i] + 2 * a * len[i - 1]));
  std::vector<double> t(n - 1);
  for (size_t i = 0; i + 1 < n; ++i) t[i] = PieceTime(v[i], v[i + 1], len[i], uav.v_max_m_s, a);
  return t;
}

FlightTimeEstimate EstimateFlightTime(const Plan& plan, const UavLimits& uav,
                                      const FlightTimeOptions& options) {
  CheckInputs(uav, options);
  FlightTimeEstimate e;
  const std::vector<Vec3> pts = FlownPath(plan);
  e.length_m = PathLength(pts);
  const std::vector<int> at = MatchViewpoints(pts, plan.viewpoints, options.viewpoint_match_m);
  // Tolerances: the corner one inside; at viewpoints the fly-through one, or when stopping
  // the reach tolerance with the speed that braking to rest leaves at that distance.
  std::vector<double> tol(pts.size(), options.corner_tolerance_m);
  std::vector<double> cap(pts.size(), uav.v_max_m_s);
  const bool stop = options.mode == FlightMode::kStopAtViewpoints;
  for (int j : at) {
    if (j < 0) continue;
    tol[j] = stop ? options.reach_tolerance_m : options.viewpoint_tolerance_m;
    if (stop) cap[j] = std::sqrt(2 * uav.a_max_m_s2 * options.reach_tolerance_m);
  }
  const std::vector<double> piece = PieceTimes(pts, tol, cap, uav);
  // Legs: from one matched viewpoint's vertex to the next; the yaw of every viewpoint in
  // between (an unmatched one too) is turned on the way.
  size_t from = 0;
  double yaw = options.start_yaw_rad;
  double turn = 0.0;  // yaw to turn before the next stop [rad]
  for (size_t k = 0; k < at.size(); ++k) {
    turn += std::abs(WrapAngle(plan.viewpoints[k].yaw - yaw));
    yaw = plan.viewpoints[k].yaw;
    if (at[k] < 0) {
      ++e.unmatched_viewpoints;
      continue;
    }
    const size_t to = static_cast<size_t>(at[k]);
    double move = 0.0;
    for (size_t i = from; i < to; ++i) move += piece[i];
    const double turn_s = turn / uav.yaw_rate_max_rad_s;
    e.moving_s += move;
    if (turn_s > move) {
      e.yaw_wait_s += turn_s - move;
      ++e.yaw_limited_legs;
    }
    ++e.legs;
    from = to;
    turn = 0.0;
  }
  // After the last stop: the rest of the path, and any yaw still to turn.
  double tail = 0.0;
  for (size_t i = from; i < piece.size(); ++i) tail += piece[i];
  e.moving_s += tail;
  e.yaw_wait_s += std::max(0.0, turn / uav.yaw_rate_max_rad_s - tail);
  e.total_s = e.moving_s + e.yaw_wait_s;
  return e;
}

}  // namespace asip
