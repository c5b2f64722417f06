// What the baseline planners (fc-style, hcpp-style) share: candidates offset from down-sampled
// surface points along their normals, lazy greedy set cover by area, and the hand-over to a plan.
#pragma once

#include <cstdint>
#include <vector>

#include "global/planning_context.h"
#include "global/subspaces.h"

namespace asip {

struct SurfaceCandidateOptions {
  double sample_step_m = 0.5;  ///< spacing of the surface samples along each chain of faces, m
  /// Offsets along the normal, m: 1.0 m to the default camera's useful range (4.0 m) every
  /// 0.25 m, the standoffs every method may use.
  std::vector<double> distances_m = {1.0,  1.25, 1.5,  1.75, 2.0,  2.25, 2.5,
                                     2.75, 3.0,  3.25, 3.5,  3.75, 4.0};
  std::vector<double> heights_m = {0.5, 1.5, 2.5};  ///< flight heights tried, m
  double margin_m = 0.1;  ///< clearance a candidate keeps beyond the UAV radius, m
  std::vector<double> yaw_offsets_deg = {0.0};  ///< yaws tried around facing the normal, deg
  bool mean_direction_yaw = true;  ///< turn to the mean direction of the cells first seen
  /// Set by GsdPlanning (global/gsd_target.h), not read from a config: candidates at the
  /// highest height are also tried pitched up by this, at the lowest pitched down by
  /// gsd_pitch_down_rad (negative); 0: level only [rad].
  double gsd_pitch_up_rad = 0.0;
  double gsd_pitch_down_rad = 0.0;
};

nlohmann::ordered_json SurfaceCandidateOptionsToJson(const SurfaceCandidateOptions& o);

/// A candidate viewpoint and the target cells it sees in the reference map.
struct CoverCandidate {
  Vec3 p = Vec3::Zero();  ///< m
  double yaw = 0.0;       ///< rad
  double pitch = 0.0;     ///< rad, up positive
  std::vector<uint32_t> seen;
};

/// Surface samples: along every chain of target columns (consecutive columns less than two
/// cells apart whose normals differ by under 60 degrees), max(1, round(L / sample_step_m))
/// evenly spaced columns. For each sample, distance d and height z, the candidate stands d
/// along the sample's normal at height z, facing the sample (plus each yaw offset); with
/// mean_direction_yaw, it then turns to the area-weighted mean direction of the cells it sees.
/// Kept only when it keeps the UAV radius + margin_m from every solid, its travel raster cell is
/// free and in the start's region, and it sees at least one cell. With `cut_off`, instead the
/// ones that would be kept but for lying in another region (a closed room, a blocked corridor).
std::vector<CoverCandidate> SurfaceCandidates(const PlanningContext& context,
                                              const SurfaceCandidateOptions& options = {},
                                              bool cut_off = false);

/// The indices of the surface samples' columns (for tests and figures).
std::vector<int> SampleColumns(const TargetSurface& surface, double sample_step_m);

struct GreedyCoverOptions {
  double min_gain_m2 = 0.005;  ///< stop when the best set adds less new area than this, m^2
  int max_picks = -1;          ///< stop after this many picks; < 0: no limit
};

nlohmann::ordered_json GreedyCoverOptionsToJson(const GreedyCoverOptions& o);

/// Greedy set cover: repeatedly picks, among `pool` (indices into sets), the set adding the
/// most area not yet flagged in `covered` (ties: the lower index), flags its cells and goes on
/// while the gain is at least min_gain_m2. Lazy evaluation, exact greedy result. Returns the
/// picks in order. `cell_area` and `covered` have one entry per cell; the caller keeps
/// `covered` between calls (e.g. one call per sub-space).
std::vector<int> GreedySetCover(const std::vector<std::vector<uint32_t>>& sets,
                                const std::vector<int>& pool, const std::vector<double>& cell_area,
                                std::vector<uint8_t>* covered,
                                const GreedyCoverOptions& options = {});

/// Lists why the cells still unflagged in `covered` that only free space closed off from the
/// start can see go unseen: the cut-off candidates greedily chosen over them are appended to
/// draft->unreachable with the reason (not flown; a plan without them would say nothing).
void ListCutOff(const PlanningContext& context, const SurfaceCandidateOptions& options,
                const GreedyCoverOptions& cover, std::vector<uint8_t> covered, PlanDraft* draft);

/// Drops chosen sets whose area seen by no other chosen set is at most max_unique_m2,
/// smallest sets first; returns the kept ones in their original order.
std::vector<int> RemoveRedundant(const std::vector<std::vector<uint32_t>>& sets,
                                 const std::vector<int>& chosen,
                                 const std::vector<double>& cell_area, double max_unique_m2);

/// CellArea of every target cell, m^2.
std::vector<double> CellAreas(const TargetSurface& surface);

/// Picked viewpoints that have a collision-free path from the start, their sub-spaces, and
/// the SubspaceTravelMatrix over them.
struct BaselineViewpoints {
  std::vector<Vec3> p;         ///< m
  std::vector<double> yaw;     ///< rad
  std::vector<double> pitch;   ///< rad
  std::vector<int> subspace;   ///< per viewpoint
  std::vector<double> travel;  ///< (1 + V + K)^2 travel lengths, m
};

/// Splits `picks` (indices into candidates) into those reachable from the start (returned)
/// and the others (appended to draft->unreachable with the reason).
BaselineViewpoints SplitReachable(const PlanningContext& context, const Subspaces& subspaces,
                                  const std::vector<CoverCandidate>& candidates,
                                  const std::vector<int>& picks, PlanDraft* draft);

/// Appends the tour's viewpoints to draft->viewpoints in order: segment = sub-space, cluster =
/// the sub-space's visiting rank.
void AppendTour(const SubspaceTour& tour, const BaselineViewpoints& vps, PlanDraft* draft);

}  // namespace asip
