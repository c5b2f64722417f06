// Whether a plan or a run is what it claims to be, for files from any planner: a plan's path
// starts at the scene's start, passes its viewpoints in order and keeps the UAV radius from
// every wall along its segments; a run's trajectory keeps the radius between samples too and
// moves as the UAV can (no teleports, no acceleration beyond the limit). Each failure is a
// violation; `asip evaluate --strict` refuses a file with any.
#pragma once

#include <string>
#include <vector>

#include "world/plan.h"
#include "world/scene.h"
#include "world/uav.h"

namespace asip {

struct ConformityOptions {
  double start_tolerance_m = 0.1;  ///< the path's first point may lie this far from the start [m]
  double viewpoint_tolerance_m = 0.05;  ///< the path passes a viewpoint this close to it [m]
  double sample_step_m = 0.02;          ///< segments are checked for clearance this often [m]
  double step_factor = 1.5;             ///< a run step longer than this x v_max x dt teleports
  double accel_factor = 2.0;            ///< a run acceleration beyond this x a_max is infeasible
  int listed = 5;                       ///< violations listed in full; the rest are counted
};

/// One failure: its kind ("path_start", "viewpoint_not_passed", "path_collision",
/// "trajectory_collision", "teleport", "acceleration", "time_order") and where it is.
struct Violation {
  std::string kind;
  std::string detail;
};

/// The checks of a plan in the reference map (walls only; the scene's obstacles are hidden).
std::vector<Violation> CheckPlan(const Scene& scene, const Plan& plan, const UavLimits& uav,
                                 const ConformityOptions& options = {});

/// The checks of a run's trajectory in the true world (walls and obstacles).
std::vector<Violation> CheckRun(const Scene& scene, const Run& run, const UavLimits& uav,
                                const ConformityOptions& options = {});

}  // namespace asip
