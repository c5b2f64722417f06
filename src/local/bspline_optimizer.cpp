// Static planner: guide path (straight or grid search), trapezoidal time allocation into
// control points, L-BFGS (LBFGS++) over the free ones, collision retries, time stretching.
#include "local/bspline_optimizer.h"

#include <LBFGS.h>
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace asip {

std::string ToString(StaticPlanStatus status) {
  switch (status) {
    case StaticPlanStatus::kOptimized:
      return "optimized";
    case StaticPlanStatus::kFallback:
      return "fallback";
    case StaticPlanStatus::kNoPath:
      return "no path";
  }
  return "unknown";
}

namespace {

constexpr int kFixed = 3;  // k - 1 fixed control points at each end of the cubic (order k = 4)

void Validate(const BsplineOptimizerOptions& o) {
  if (!(o.uav.radius_m >= 0) || !(o.safety_margin >= 0) || !(o.uav.v_max_m_s > 0) ||
      !(o.uav.a_max_m_s2 > 0) || !(o.knot_interval > 0) || o.max_iterations < 1 ||
      o.max_retries < 0 || !(o.collision_weight_growth >= 1) || !(o.check_step > 0) ||
      !(o.relative_decrease >= 0) || !(o.waypoint_tolerance >= 0)) {
    throw std::invalid_argument(
        "BsplineOptimizerOptions: radius and margin must be >= 0, v_max, a_max, knot_interval "
        "and check_step > 0, max_iterations >= 1, max_retries >= 0, growth >= 1, "
        "relative_decrease and waypoint_tolerance >= 0");
  }
}

double PolylineLength(const std::vector<Vec3>& p) {
  double len = 0.0;
  for (size_t i = 1; i < p.size(); ++i) len += (p[i] - p[i - 1]).norm();
  return len;
}

// Largest distance from a target to the curve sampled every `step` seconds [m].
double WaypointError(const UniformBSpline& s, const std::vector<WaypointTarget>& targets,
                     double step) {
  const std::vector<Vec3> pts = s.Sample(step);
  double worst = 0.0;
  for (const WaypointTarget& w : targets) {
    double best = std::numeric_limits<double>::infinity();
    for (const Vec3& p : pts) best = std::min(best, (p - w.p).norm());
    worst = std::max(worst, best);
  }
  return worst;
}

double MinClearance(const UniformBSpline& s, const CollisionField& field, double step) {
  double best = std::numeric_limits<double>::infinity();
  for (const Vec3& p : s.Sample(step)) best = std::min(best, field.Distance(p));
  return best;
}

// The L-BFGS objective over the free control points, remembering the best point it has seen
// (a failing line search leaves x at its last trial).
class FreePointObjective {
 public:
  FreePointObjective(Eigen::Matrix3Xd* ctrl, const BsplineCostContext& ctx)
      : ctrl_(ctrl), ctx_(ctx), n_free_(static_cast<int>(ctrl->cols()) - 2 * kFixed) {}

  double operator()(const Eigen::VectorXd& x, Eigen::VectorXd& grad) {
    ctrl_->middleCols(kFixed, n_free_) = Eigen::Map<const Eigen::Matrix3Xd>(x.data(), 3, n_free_);
    g_.setZero(3, ctrl_->cols());
    const BsplineCostTerms t = TotalCost(*ctrl_, ctx_, &g_);
    grad = Eigen::Map<const Eigen::VectorXd>(g_.middleCols(kFixed, n_free_).eval().data(),
                                             3 * n_free_);
    if (t.total < best_cost_) {
      best_cost_ = t.total;
      best_x_ = x;
    }
    return t.total;
  }
  Eigen::VectorXd Initial() const {
    const Eigen::Matrix3Xd free = ctrl_->middleCols(kFixed, n_free_);
    return Eigen::Map<const Eigen::VectorXd>(free.data(), 3 * n_free_);
  }
  void StoreBest() {
    if (best_x_.size()) {
      ctrl_->middleCols(kFixed, n_free_) =
          Eigen::Map<const Eigen::Matrix3Xd>(best_x_.data(), 3, n_free_);
    }
  }

 private:
  Eigen::Matrix3Xd* ctrl_;
  const BsplineCostContext& ctx_;
  int n_free_;
  Eigen::Matrix3Xd g_;
  double best_cost_ = std::numeric_limits<double>::infinity();
  Eigen::VectorXd best_x_;
};

}  // namespace

std::vector<Vec3> BuildGuidePath(const std::vector<Vec3>& waypoints, const CollisionField& field,
                                 const BsplineOptimizerOptions& o) {
  if (waypoints.empty()) return {};
  std::vector<Vec3> guide = {waypoints.front()};
  const double wide = o.uav.radius_m + o.safety_margin;
  for (size_t i = 1; i < waypoints.size(); ++i) {
    const Vec3& a = guide.back();
    const Vec3& b = waypoints[i];
    if (field.SegmentFree(a, b, wide, o.search.line_step)) {
      guide.push_back(b);
      continue;
    }
    GridSearchResult found;
    for (double clearance : {wide, o.uav.radius_m}) {  // narrow passages: the hard radius only
      found = GridSearch(
          a, b, [&](const Vec3& p) { return field.Distance(p) < clearance; }, o.search);
      if (found.status == GridSearchStatus::kFound) break;
    }
    if (found.status != GridSearchStatus::kFound) return {};
    guide.insert(guide.end(), found.path.begin() + 1, found.path.end());
  }
  return guide;
}

Eigen::Matrix3Xd GuideControlPoints(const std::vector<Vec3>& guide,
                                    const BsplineOptimizerOptions& o, double* interval,
                                    const std::vector<int>& waypoint_vertices,
                                    std::vector<WaypointTarget>* waypoints) {
  if (guide.empty()) throw std::invalid_argument("GuideControlPoints: empty guide path");
  const double length = PolylineLength(guide);
  const double total = TrapezoidalDuration(length, o.uav.v_max_m_s, o.uav.a_max_m_s2);
  const int m = std::max(2, static_cast<int>(std::ceil(total / o.knot_interval - 1e-9)));
  const double dt = total > 0.0 ? total / m : o.knot_interval;
  std::vector<double> s(m + 1, 0.0);
  if (total > 0.0) {
    const std::vector<double> prof =
        TrapezoidalArcLengths(length, o.uav.v_max_m_s, o.uav.a_max_m_s2, dt);
    for (int j = 0; j <= m; ++j) s[j] = prof[std::min<size_t>(j, prof.size() - 1)];
    s[m] = length;
  }
  std::vector<Vec3> pts = PointsAtArcLengths(guide, s);
  pts.front() = guide.front();  // exactly, not up to rounding
  pts.back() = guide.back();
  if (waypoints) waypoints->clear();
  double arc = 0.0;
  int vertex = 0;
  for (int v : waypoint_vertices) {
    if (v < 0 || v >= static_cast<int>(guide.size())) {
      throw std::invalid_argument(
          fmt::format("GuideControlPoints: waypoint vertex {} outside the guide of {} points", v,
                      guide.size()));
    }
    for (; vertex < v; ++vertex) arc += (guide[vertex + 1] - guide[vertex]).norm();
    for (; vertex > v; --vertex) arc -= (guide[vertex] - guide[vertex - 1]).norm();
    // The sample nearest the vertex's arc length moves onto it; the curve passes the ends
    // exactly, so they need no target.
    const int j = static_cast<int>(std::lower_bound(s.begin(), s.end(), arc) - s.begin());
    int best = std::clamp(j, 0, m);
    if (best > 0 && arc - s[best - 1] < s[best] - arc) --best;
    if (best == 0 || best == m) continue;
    pts[best] = guide[v];
    if (waypoints) waypoints->push_back({best + 1, guide[v]});
  }
  Eigen::Matrix3Xd ctrl(3, m + 1 + 2 * (kFixed - 1));
  for (int c = 0; c < kFixed - 1; ++c) {
    ctrl.col(c) = pts.front();
    ctrl.col(ctrl.cols() - 1 - c) = pts.back();
  }
  for (int j = 0; j <= m; ++j) ctrl.col(kFixed - 1 + j) = pts[j];
  if (interval) *interval = dt;
  return ctrl;
}

StaticPlanResult OptimizeBspline(const std::vector<Vec3>& guide, const CollisionField& field,
                                 const BsplineOptimizerOptions& o,
                                 const std::vector<int>& waypoint_vertices) {
  Validate(o);
  if (guide.size() < 2) {
    throw std::invalid_argument(
        fmt::format("OptimizeBspline: guide path has {} points, need at least 2", guide.size()));
  }
  const auto t0 = std::chrono::steady_clock::now();
  StaticPlanResult r;
  r.guide_path = guide;
  double dt = o.knot_interval;
  std::vector<WaypointTarget> targets;
  const Eigen::Matrix3Xd reference = GuideControlPoints(guide, o, &dt, waypoint_vertices, &targets);
  Eigen::Matrix3Xd ctrl = reference;

  BsplineCostContext ctx;
  ctx.reference = &reference;
  ctx.field = &field;
  ctx.clearance = o.uav.radius_m + o.safety_margin;
  ctx.interval = dt;
  ctx.v_max = o.uav.v_max_m_s;
  ctx.a_max = o.uav.a_max_m_s2;
  ctx.weights = o.weights;
  ctx.waypoints = &targets;
  ctx.waypoint_tolerance = o.waypoint_tolerance;

  LBFGSpp::LBFGSParam<double> param;
  param.epsilon = o.gradient_tolerance;
  param.epsilon_rel = 0.0;
  param.max_iterations = o.max_iterations;
  param.past = 5;
  param.delta = o.relative_decrease;
  param.linesearch = LBFGSpp::LBFGS_LINESEARCH_BACKTRACKING_WOLFE;
  LBFGSpp::LBFGSSolver<double> solver(param);

  bool clear = false;
  for (int attempt = 0; attempt <= o.max_retries; ++attempt) {
    r.attempts = attempt + 1;
    r.collision_weight = ctx.weights.collision;
    FreePointObjective objective(&ctrl, ctx);
    Eigen::VectorXd x = objective.Initial();
    double fx = 0.0;
    try {
      r.iterations += solver.minimize(objective, x, fx);
    } catch (const std::exception&) {
      r.iterations += o.max_iterations;  // line search failure: keep the best point seen
    }
    objective.StoreBest();
    r.cost = TotalCost(ctrl, ctx, nullptr);
    const UniformBSpline s(ctrl, dt);
    if (MinClearance(s, field, o.check_step) >= o.uav.radius_m) {
      clear = true;
      break;
    }
    ctx.weights.collision *= o.collision_weight_growth;
  }

  UniformBSpline spline(clear ? ctrl : reference, dt);
  r.status = clear ? StaticPlanStatus::kOptimized : StaticPlanStatus::kFallback;
  // Time allocation: stretch the knot interval until the derivative control points (which
  // bound speed and acceleration) are within the limits.
  const double ratio = std::max({1.0, spline.MaxDerivativeBound(1) / o.uav.v_max_m_s,
                                 std::sqrt(spline.MaxDerivativeBound(2) / o.uav.a_max_m_s2)});
  if (ratio > 1.0) spline.set_interval(dt * ratio * (1.0 + 1e-9));
  r.time_scale = ratio;
  r.min_clearance = MinClearance(spline, field, o.check_step);
  r.waypoint_error = WaypointError(spline, targets, o.check_step);
  r.trajectory = std::move(spline);
  r.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

StaticPlanResult PlanStaticTrajectory(const std::vector<Vec3>& waypoints,
                                      const CollisionField& field,
                                      const BsplineOptimizerOptions& o) {
  Validate(o);
  if (waypoints.size() < 2) {
    throw std::invalid_argument(
        fmt::format("PlanStaticTrajectory: {} waypoints, need at least 2", waypoints.size()));
  }
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<Vec3> guide = BuildGuidePath(waypoints, field, o);
  if (guide.size() < 2) {
    StaticPlanResult r;
    r.status = StaticPlanStatus::kNoPath;
    r.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return r;
  }
  StaticPlanResult r = OptimizeBspline(guide, field, o);
  r.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace asip
