// The fc-style baseline: FC-Planner's strategy in our world model (surface-offset candidates,
// greedy pruning by coverage, sub-space decomposition, global centre order, per-sub-space ATSP).
#pragma once

#include "global/greedy_cover.h"
#include "global/planning_context.h"
#include "global/subspaces.h"

namespace asip {

/// Candidate standoffs 1.0 m to the camera range every 0.25 m (as every method may use), the
/// rest tuned for the least flight time at full coverage on configs 1-5; fc_style.cpp says why.
struct FcStyleOptions {
  SubspaceOptions subspaces;           ///< free-space decomposition
  SurfaceCandidateOptions candidates;  ///< offsets along the normals; yaw = mean seen direction
  GreedyCoverOptions cover;            ///< greedy pruning by coverage
  bool prune_redundant = true;         ///< drop picks made redundant by later ones
  double prune_max_unique_m2 = 0.0;    ///< a pick seeing at most this alone is dropped, m^2
  SubspaceTourOptions tour;            ///< centre order and per-sub-space ATSP
};

/// The method's settings, with the UAV's speed and yaw rate of its time cost (`v_max`,
/// `yaw_rate_max`) among them.
nlohmann::ordered_json FcStyleOptionsToJson(const FcStyleOptions& o, const UavLimits& uav);

/// Plans with the fc-style method: candidates from SurfaceCandidates, greedy set cover over all
/// of them, each pick assigned to the sub-space holding it, then SequenceBySubspace with
/// cost max(travel length / v_max, |dyaw| / yaw_rate_max) in seconds, with the context's UAV
/// limits. Viewpoint `segment` =
/// sub-space, `cluster` = sub-space visiting rank. `t0_s` (SteadySeconds()) is when planning
/// began.
Plan PlanFcStyle(const PlanningContext& context, const FcStyleOptions& options, double t0_s);

}  // namespace asip
