// The static planner: a rest-to-rest uniform cubic B-spline along a collision-free guide path,
// its free control points optimised by L-BFGS, with collision-weight retries and a fallback.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "local/bspline.h"
#include "local/bspline_costs.h"
#include "local/collision_field.h"
#include "local/grid_search.h"
#include "world/uav.h"

namespace asip {

struct BsplineOptimizerOptions {
  BsplineCostWeights weights;            ///< a_control, a_smooth, a_collision, a_feasibility
  UavLimits uav;                         ///< the radius the result keeps, its v / a limits
  double safety_margin = 0.2;            ///< J_collision asks for the radius + this [m]
  double knot_interval = 0.3;            ///< longest knot interval of the time allocation [s]
  int max_iterations = 100;              ///< L-BFGS iterations per attempt
  double gradient_tolerance = 1e-3;      ///< L-BFGS stops when ||grad J|| is below this
  double relative_decrease = 1e-4;       ///< ... or when J fell by less than this fraction over
                                         ///< the last 5 iterations [-]
  int max_retries = 3;                   ///< extra attempts with a larger collision weight
  double collision_weight_growth = 4.0;  ///< factor on a_collision per retry [-]
  double check_step = 0.05;              ///< time step of the result's collision check [s]
  double waypoint_tolerance = 0.1;       ///< J_waypoint keeps the curve this near each waypoint
                                         ///< vertex given to OptimizeBspline [m]
  GridSearchOptions search;              ///< the grid search joining blocked waypoint pairs
};

enum class StaticPlanStatus {
  kOptimized,  ///< optimised spline, collision-free (keeps the radius) and within v/a limits
  kFallback,   ///< every attempt still collided: the spline follows the guide path closely
  kNoPath,     ///< the grid search found no collision-free guide path; no trajectory
};
std::string ToString(StaticPlanStatus status);

struct StaticPlanResult {
  StaticPlanStatus status = StaticPlanStatus::kNoPath;
  /// Rest-to-rest cubic spline from the first to the last waypoint (absent for kNoPath).
  std::optional<UniformBSpline> trajectory;
  /// Collision-free polyline the spline was built from (the waypoints, blocked pairs replaced
  /// by grid-search detours).
  std::vector<Vec3> guide_path;
  BsplineCostTerms cost;          ///< terms of the last optimised control points
  int attempts = 0;               ///< optimisation attempts (1 + retries used)
  int iterations = 0;             ///< L-BFGS iterations over all attempts
  double collision_weight = 0.0;  ///< a_collision of the last attempt
  double min_clearance = 0.0;     ///< smallest field distance along the trajectory [m]
  double waypoint_error = 0.0;    ///< largest distance from a waypoint vertex to the curve [m]
  double time_scale = 1.0;        ///< knot interval stretch applied for the v/a limits [-]
  double time_s = 0.0;            ///< wall-clock time [s]
};

/// Guide polyline through `waypoints`: consecutive pairs joined straight when that keeps the
/// UAV's radius + safety_margin from the field, else by GridSearch. Empty if a pair has no path.
std::vector<Vec3> BuildGuidePath(const std::vector<Vec3>& waypoints, const CollisionField& field,
                                 const BsplineOptimizerOptions& options = {});

/// Initial control points: samples of a trapezoidal (v_max, a_max) motion along `guide` at a
/// uniform knot interval of at most knot_interval, the ends tripled (the first and last k - 1 =
/// 3 control points fixed to start and goal). Returns the interval through `*interval`. Each
/// guide vertex index in `waypoint_vertices` moves its nearest sample onto it and is returned
/// in `*waypoints` (when not null) as a target at that sample's knot.
Eigen::Matrix3Xd GuideControlPoints(const std::vector<Vec3>& guide,
                                    const BsplineOptimizerOptions& options, double* interval,
                                    const std::vector<int>& waypoint_vertices = {},
                                    std::vector<WaypointTarget>* waypoints = nullptr);

/// Optimises the spline along an already collision-free `guide` (at least 2 points): L-BFGS
/// over the free control points, retried with a_collision x growth while the sampled curve
/// comes closer than the UAV's radius to the field, then the knot interval stretched until the
/// speed and acceleration bounds hold. The guide vertices listed in `waypoint_vertices`
/// (viewpoints inside a cluster) add J_waypoint, which keeps the curve within
/// waypoint_tolerance of them. @throws std::invalid_argument for fewer than 2 points, bad options
/// or a waypoint vertex outside the guide.
StaticPlanResult OptimizeBspline(const std::vector<Vec3>& guide, const CollisionField& field,
                                 const BsplineOptimizerOptions& options = {},
                                 const std::vector<int>& waypoint_vertices = {});

/// The static planner: BuildGuidePath then OptimizeBspline. Inside a cluster `waypoints` are its
/// ordered viewpoints; between clusters {current position, first viewpoint of the next one}.
StaticPlanResult PlanStaticTrajectory(const std::vector<Vec3>& waypoints,
                                      const CollisionField& field,
                                      const BsplineOptimizerOptions& options = {});

}  // namespace asip
