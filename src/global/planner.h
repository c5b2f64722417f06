// One entry point for every global planning method (asip, flat, and the baselines), so that
// the CLI, the benchmark harness and a ROS node plan the same way.
#pragma once

#include <string>
#include <vector>

#include "global/asip_planner.h"
#include "global/fc_style.h"
#include "global/hcpp_style.h"

namespace asip {

struct GlobalPlanOptions {
  CommonPlanOptions common;  ///< camera, cell size, UAV radius (shared by every method)
  AsipOptions asip;          ///< the asip method; flat uses it with clustering off
  FcStyleOptions fc;         ///< the fc-style baseline
  HcppStyleOptions hcpp;     ///< the hcpp-style baseline
};

/// The method names PlanScene accepts.
std::vector<std::string> PlannerMethods();

/// Throws std::invalid_argument "unknown method 'rrt' (one of: asip, asip-paper, flat,
/// fc-style, hcpp-style)" unless `method` is one of PlannerMethods().
void RequirePlannerMethod(const std::string& method);

/// The `asip-paper` method's options: the paper's Algorithm 1 alone (segments, per-segment
/// viewpoints, one TSP, Remap, MergeOutlier, LocalReorder), without what this planner adds
/// beyond it: no gap viewpoints, no redundancy pruning, no yaw term in the TSP cost. The
/// other settings are `options`' (the `asip` section).
AsipOptions PaperAlgorithmOne(const AsipOptions& options);

/// Plans a scene with the named method. The scene's obstacles are ignored by design (the
/// reference map only). With options.common.gsd on, the method plans to that GSD
/// (GsdPlanning) and the plan's metrics hold its record (metrics.gsd, GsdReport). Throws
/// std::invalid_argument for an unknown method or an unreachable GSD.
Plan PlanScene(const Scene& scene, const std::string& method, const GlobalPlanOptions& options);

}  // namespace asip
