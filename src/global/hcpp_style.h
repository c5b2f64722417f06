// The hcpp-style baseline: hierarchical coverage planning (sub-space partition, sub-space order,
// greedy coverage-priority viewpoint selection per sub-space, a length TSP inside each).
#pragma once

#include "global/greedy_cover.h"
#include "global/planning_context.h"
#include "global/subspaces.h"

namespace asip {

/// Candidate standoffs 1.0 m to the camera range every 0.25 m (as every method may use), the
/// rest tuned for the least flight time at full coverage on configs 1-5; hcpp_style.cpp says
/// why.
struct HcppStyleOptions {
  SubspaceOptions subspaces;                                           ///< free-space decomposition
  SurfaceCandidateOptions candidates = {.mean_direction_yaw = false};  ///< facing the surface
  GreedyCoverOptions cover;          ///< per-sub-space coverage-priority selection
  bool prune_redundant = true;       ///< drop picks made redundant by later sub-spaces' picks
  double prune_max_unique_m2 = 0.0;  ///< a pick seeing at most this alone is dropped, m^2
  SubspaceTourOptions tour;          ///< sub-space order and per-sub-space TSP
};

nlohmann::ordered_json HcppStyleOptionsToJson(const HcppStyleOptions& o);

/// Plans with the hcpp-style method: candidates from SurfaceCandidates, each assigned to the
/// sub-space holding it; the sub-spaces ordered by an open path over their centres from the
/// start; in that order, greedy set cover over each sub-space's candidates (most not yet
/// covered area first, coverage carried from sub-space to sub-space); then SequenceBySubspace
/// with travel length as cost, keeping that order. Viewpoint `segment` = sub-space, `cluster`
/// = sub-space visiting rank. `t0_s` (SteadySeconds()) is when planning began.
Plan PlanHcppStyle(const PlanningContext& context, const HcppStyleOptions& options, double t0_s);

}  // namespace asip
