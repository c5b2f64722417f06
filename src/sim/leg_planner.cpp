// Leg planning on the live map (see leg_planner.h).
#include "sim/leg_planner.h"

namespace asip {
namespace {

// The guide search stays this far below the wall top [m].
constexpr double kGuideCeilingMargin = 0.3;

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

bool LegPlanner::Connected(const Vec3& from, const Vec3& to) const {
  return BuildGuidePath({from, to}, field_, GuideOptions(0.0)).size() >= 2;
}

}  // namespace asip
