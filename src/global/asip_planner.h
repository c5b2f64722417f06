// The ASIP segment-based global planner (the paper's Algorithm 1) and its flat ablation:
// segmentation, viewpoints per segment, one TSP over all viewpoints, Remap, MergeOutlier with
// the tau loop, LocalReorder; beyond the paper, gap-filling and redundancy pruning.
#pragma once

#include "global/clusters.h"
#include "global/planning_context.h"
#include "global/segmentation.h"
#include "global/tsp.h"
#include "global/viewpoints.h"

namespace asip {

struct AsipOptions {
  SegmentationOptions segmentation;
  ViewpointOptions viewpoints;
  ClusterOptions clusters;
  bool clustering = true;             ///< false: the `flat` ablation (one TSP, no clusters)
  bool fill_gaps = true;              ///< add viewpoints aimed at cells the pattern misses
  double gap_min_gain_m2 = 0.02;      ///< smallest new area a gap viewpoint must add, m^2
  int max_gap_viewpoints = 400;       ///< cap on gap-filling viewpoints
  bool prune_redundant = true;        ///< drop viewpoints that add (almost) nothing
  double prune_max_unique_m2 = 0.02;  ///< a viewpoint seeing at most this alone is dropped, m^2
  double yaw_weight_m_per_rad = 1.0;  ///< TSP cost of turning, metres per radian of |dyaw|
  double tsp_time_limit_s = 2.0;      ///< safety budget of the global TSP, s
  int64_t tsp_iterations = -1;        ///< ILS rounds of the global TSP; < 0: 20 per viewpoint
  int64_t tsp_min_iterations = 500;   ///< floor of the automatic round count
  uint64_t seed = 1;                  ///< TSP seed (plans are deterministic for a seed)
};

nlohmann::ordered_json AsipOptionsToJson(const AsipOptions& o);

/// Plans with the ASIP method on a context built for the scene; `t0_s` (SteadySeconds()) is
/// when planning began, for plan_time_s.
Plan PlanAsip(const PlanningContext& context, const AsipOptions& options, double t0_s);

}  // namespace asip
