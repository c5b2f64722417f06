// The legs' paths on the live map: a collision-free guide polyline through a leg's waypoints,
// smoothed by the static planner into a B-spline that the MPC tracks.
#pragma once

#include <vector>

#include "local/bspline_optimizer.h"
#include "local/collision_field.h"
#include "world/uav.h"

namespace asip {

/// How the legs are planned.
struct LegPlannerOptions {
  double guide_margin_m = 0.15;  ///< guide paths keep the UAV radius + this from the map [m]
  bool static_planner = true;    ///< smooth each guide path into a B-spline
  double static_sample_s = 0.1;  ///< the spline is handed to the MPC sampled this often [s]
  /// A cluster's spline keeps within this of each of its viewpoints (J_waypoint) [m].
  double waypoint_tolerance_m = 0.1;
  double cluster_sample_s = 0.05;  ///< a cluster's spline is sampled this often [s]
};

/// A cluster's path on the live map: a dense polyline through its viewpoints and where along it
/// each viewpoint lies.
struct ClusterPath {
  std::vector<Vec3> points;            ///< the B-spline sampled, else the guide polyline
  std::vector<double> viewpoint_arcs;  ///< per marked waypoint, the arc length nearest it [m]
  bool optimized = false;              ///< the B-spline was flown (not the guide polyline)
  double waypoint_error_m = 0.0;       ///< largest distance from a marked waypoint to the path
};

/// Plans legs on `field` (which must outlive it) for a UAV of `uav`, below a ceiling at
/// `wall_height`, counting the static planner's optimisations and fallbacks.
class LegPlanner {
 public:
  LegPlanner(const CollisionField& field, const UavLimits& uav, double wall_height,
             const LegPlannerOptions& options);

  /// The collision-free polyline through `waypoints` (the B-spline's samples when the static
  /// planner succeeds), or the waypoints themselves when the grid search finds none (the MPC
  /// still keeps clear).
  std::vector<Vec3> Plan(const std::vector<Vec3>& waypoints);

  /// The path through `waypoints` (the UAV's position first) as one B-spline that keeps within
  /// waypoint_tolerance_m of the waypoints listed in `marked` (increasing indices), or the guide
  /// polyline when the spline still collides, or the waypoints when no guide is found.
  ClusterPath PlanCluster(const std::vector<Vec3>& waypoints, const std::vector<int>& marked);

  /// The guide polyline alone (the grid search, no B-spline) through `waypoints`, or the
  /// waypoints themselves when it finds none.
  std::vector<Vec3> Guide(const std::vector<Vec3>& waypoints) const;

  /// Whether the grid search finds any path from `from` to `to` that keeps the bare radius.
  bool Connected(const Vec3& from, const Vec3& to) const;

  int static_plans() const { return static_plans_; }          ///< B-spline optimisations
  int static_fallbacks() const { return static_fallbacks_; }  ///< of which the guide was flown

 private:
  // The guide search and the static planner for the UAV keeping `margin` beyond its radius [m].
  BsplineOptimizerOptions GuideOptions(double margin) const;

  const CollisionField& field_;
  UavLimits uav_;
  double wall_height_;
  LegPlannerOptions options_;
  int static_plans_ = 0, static_fallbacks_ = 0;
};

}  // namespace asip
