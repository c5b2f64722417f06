// Leg planning on the live map (see leg_planner.h).
#include "sim/leg_planner.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace asip {
namespace {

// The guide search stays this far below the wall top [m].
constexpr double kGuideCeilingMargin = 0.3;
// A marked waypoint is looked for on the path up to this far past its guide arc length [m].
constexpr double kArcSearchSlack = 2.0;

// Index in `guide` of each waypoints[marked[k]] (searched forward), -1 where it is not a vertex.
std::vector<int> MarkedVertices(const std::vector<Vec3>& guide, const std::vector<Vec3>& waypoints,
                                const std::vector<int>& marked) {
  std::vector<int> out;
  size_t from = 0;
  for (int m : marked) {
    int found = -1;
    for (size_t j = from; j < guide.size(); ++j) {
      if ((guide[j] - waypoints[m]).norm() < 1e-6) {
        found = static_cast<int>(j);
        from = j + 1;
        break;
      }
    }
    out.push_back(found);
  }
  return out;
}

std::vector<double> ArcLengths(const std::vector<Vec3>& p) {
  std::vector<double> arc(p.size(), 0.0);
  for (size_t i = 1; i < p.size(); ++i) arc[i] = arc[i - 1] + (p[i] - p[i - 1]).norm();
  return arc;
}

// Per target, the arc length of the nearest point of `path` searched forward in order, each
// within its guide arc length plus kArcSearchSlack; fills the largest distance in *error.
std::vector<double> TargetArcs(const std::vector<Vec3>& path, const std::vector<Vec3>& targets,
                               const std::vector<double>& guide_arcs, double* error) {
  const std::vector<double> arc = ArcLengths(path);
  std::vector<double> out;
  size_t from = 0;
  *error = 0.0;
  for (size_t k = 0; k < targets.size(); ++k) {
    size_t best = from;
    double best_d = std::numeric_limits<double>::infinity();
    for (size_t j = from; j < path.size() && arc[j] <= guide_arcs[k] + kArcSearchSlack; ++j) {
      const double d = (path[j] - targets[k]).norm();
      if (d < best_d) {
        best_d = d;
        best = j;
      }
    }
    out.push_back(arc[best]);
    *error = std::max(*error, std::isfinite(best_d) ? best_d : 0.0);
    from = best;
  }
  return out;
}

}  // namespace

LegPlanner::LegPlanner(const CollisionField& field, const UavLimits& uav, double wall_height,
                       const LegPlannerOptions& options)
    : field_(field), uav_(uav), wall_height_(wall_height), options_(options) {}

BsplineOptimizerOptions LegPlanner::GuideOptions(double margin) const {
  BsplineOptimizerOptions bo;
  bo.uav = uav_;
  bo.safety_margin = margin;
  bo.search.z_max = wall_height_ - kGuideCeilingMargin;
  return bo;
}

std::vector<Vec3> LegPlanner::Plan(const std::vector<Vec3>& waypoints) {
  if (waypoints.size() < 2) return waypoints;
  BsplineOptimizerOptions bo = GuideOptions(options_.guide_margin_m);
  std::vector<Vec3> guide = BuildGuidePath(waypoints, field_, bo);
  if (guide.size() < 2) {  // in a tight spot: any path that keeps the radius
    bo.safety_margin = 0.0;
    guide = BuildGuidePath(waypoints, field_, bo);
  }
  if (guide.size() < 2) return waypoints;
  if (!options_.static_planner) return guide;
  // The static planner smooths the guide into a B-spline; the MPC tracks its samples. A
  // spline that still collides (kFallback) is not flown: the guide polyline is.
  const StaticPlanResult sp = OptimizeBspline(guide, field_, bo);
  ++static_plans_;
  if (sp.status != StaticPlanStatus::kOptimized || !sp.trajectory) {
    ++static_fallbacks_;
    return guide;
  }
  std::vector<Vec3> smooth = sp.trajectory->Sample(options_.static_sample_s);
  smooth.front() = guide.front();
  smooth.back() = guide.back();
  return smooth;
}

ClusterPath LegPlanner::PlanCluster(const std::vector<Vec3>& waypoints,
                                    const std::vector<int>& marked) {
  ClusterPath out;
  BsplineOptimizerOptions bo = GuideOptions(options_.guide_margin_m);
  bo.waypoint_tolerance = options_.waypoint_tolerance_m;
  std::vector<Vec3> guide =
      waypoints.size() < 2 ? std::vector<Vec3>{} : BuildGuidePath(waypoints, field_, bo);
  if (waypoints.size() >= 2 && guide.size() < 2) {  // in a tight spot: any path keeping the radius
    bo.safety_margin = 0.0;
    guide = BuildGuidePath(waypoints, field_, bo);
  }
  const bool guided = guide.size() >= 2;
  if (!guided) guide = waypoints;
  const std::vector<int> vertices = MarkedVertices(guide, waypoints, marked);
  std::vector<int> found;  // the marked waypoints that are guide vertices
  for (int v : vertices) {
    if (v >= 0) found.push_back(v);
  }
  out.points = guide;
  if (options_.static_planner && guided) {
    const StaticPlanResult sp = OptimizeBspline(guide, field_, bo, found);
    ++static_plans_;
    if (sp.status == StaticPlanStatus::kOptimized && sp.trajectory) {
      out.points = sp.trajectory->Sample(options_.cluster_sample_s);
      out.points.front() = guide.front();
      out.points.back() = guide.back();
      out.optimized = true;
    } else {
      ++static_fallbacks_;
    }
  }
  std::vector<Vec3> targets;
  std::vector<double> guide_arcs;
  const std::vector<double> garc = ArcLengths(guide);
  for (size_t k = 0; k < marked.size(); ++k) {
    targets.push_back(waypoints[marked[k]]);
    guide_arcs.push_back(vertices[k] >= 0 ? garc[vertices[k]] : garc.back());
  }
  out.viewpoint_arcs = TargetArcs(out.points, targets, guide_arcs, &out.waypoint_error_m);
  return out;
}

std::vector<Vec3> LegPlanner::Guide(const std::vector<Vec3>& waypoints) const {
  if (waypoints.size() < 2) return waypoints;
  std::vector<Vec3> guide =
      BuildGuidePath(waypoints, field_, GuideOptions(options_.guide_margin_m));
  if (guide.size() < 2) guide = BuildGuidePath(waypoints, field_, GuideOptions(0.0));
  return guide.size() < 2 ? waypoints : guide;
}

bool LegPlanner::Connected(const Vec3& from, const Vec3& to) const {
  return BuildGuidePath({from, to}, field_, GuideOptions(0.0)).size() >= 2;
}

}  // namespace asip
