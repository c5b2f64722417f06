// The viewpoint stages of the ASIP planner (asip_planner.cpp): the pattern of viewpoints per
// segment, viewpoints aimed at the cells the pattern misses, and pruning of viewpoints whose
// cells others see. Each viewpoint travels with the target cells it sees.
#pragma once

#include <cstdint>
#include <vector>

#include "global/asip_planner.h"

namespace asip::asip_stages {

/// A viewpoint of the plan being built and the target cells it sees.
struct Candidate {
  Viewpoint vp;
  std::vector<uint32_t> seen;
};

/// The pattern of viewpoints per segment, each with the cells it sees; *cut_off receives the
/// dropped pattern viewpoints that lack a path rather than room (see CutOff).
std::vector<Candidate> PatternViewpoints(const PlanningContext& ctx,
                                         const std::vector<SurfaceSegment>& segs,
                                         const AsipOptions& o, ViewpointSet* pattern,
                                         std::vector<UnreachableViewpoint>* cut_off);

/// Per cell: the number of viewpoints that see it.
std::vector<uint32_t> ViewCounts(const TargetSurface& ts, const std::vector<Candidate>& vps);

/// Share of the target area in cells seen at least once.
double CoveredShare(const TargetSurface& ts, const std::vector<uint32_t>& count);

/// What dropping the colliding viewpoints costs: the share of the target area only they would
/// have seen.
double DroppedCoverageLoss(const PlanningContext& ctx, const std::vector<SegmentViewpoint>& dropped,
                           const std::vector<uint32_t>& count);

/// Appends gap viewpoints (FillGaps) to *vps and *count; returns how many it added.
int AddGapViewpoints(const PlanningContext& ctx, const std::vector<SurfaceSegment>& segs,
                     const AsipOptions& o, std::vector<uint32_t>* count,
                     std::vector<Candidate>* vps);

/// Drops viewpoints, least useful first, whose cells are (almost) all seen by others: at most
/// prune_max_unique_m2 seen by them alone. Returns how many it dropped.
int PruneRedundant(const TargetSurface& ts, const AsipOptions& o, std::vector<uint32_t>* count,
                   std::vector<Candidate>* vps);

}  // namespace asip::asip_stages
