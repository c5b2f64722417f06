// Online coverage repair: when a viewpoint is skipped, or its view is blocked by an obstacle
// the reference map lacks, replacement viewpoints for the target cells that no other viewpoint
// will see. The cells lost are the viewpoint's nominal cells (seen from it in the reference
// map) that the camera has not seen so far and that no viewpoint still to fly sees in the
// reference map; a replacement is a pose in the live map's free space from which the most of
// them are in the camera's frustum, range and incidence limits, not behind a reference wall,
// and with a free ray through the live map's unexplained returns, its yaw facing the cells.
#pragma once

#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <unordered_map>
#include <vector>

#include "geometry/occlusion_index.h"
#include "local/collision_field.h"
#include "sensing/camera.h"
#include "sensing/visibility.h"
#include "sensing/voxel_map.h"
#include "world/plan.h"
#include "world/scene.h"
#include "world/target_surface.h"

namespace asip {

struct CoverageRepairOptions {
  bool enabled = true;         ///< replace skipped and blocked viewpoints
  int max_per_viewpoint = 3;   ///< replacements for one viewpoint at most [1]
  int min_cells = 8;           ///< a replacement recovers at least this many cells [1]
  double track_hz = 2.0;       ///< the camera's coverage so far is marked at this rate [Hz]
  double search_m = 2.0;       ///< candidates up to this far along the face from the cells [m]
  double step_m = 0.25;        ///< spacing of the candidate positions [m]
  double clearance_m = 0.2;    ///< candidates keep the UAV radius + this from the live map [m]
  double ray_margin_m = 0.12;  ///< rays to a cell stop this far in front of its face [m]
};

nlohmann::ordered_json CoverageRepairOptionsToJson(const CoverageRepairOptions& o);
/// @throws std::invalid_argument for a non-positive rate, step or search, negative counts or
/// clearance.
void ValidateCoverageRepairOptions(const CoverageRepairOptions& o);

/// A replacement viewpoint and what it is for.
struct Replacement {
  Viewpoint viewpoint;   ///< the pose (its id follows the plan's largest)
  int replaces = 0;      ///< id of the viewpoint whose cells it recovers
  int cells = 0;         ///< target cells it sees of those lost [1]
  double area_m2 = 0.0;  ///< their area [m^2]
  bool skipped = false;  ///< for a skipped viewpoint (else one whose view was blocked)
};

/// What a proposal needs of the live map.
struct LiveView {
  const VoxelMap* unexplained = nullptr;  ///< returns the reference map does not explain
  const VoxelMap* hits = nullptr;         ///< every return (a candidate keeps clear of them)
  const CollisionField* field = nullptr;  ///< distance to what the planners avoid
  double uav_radius_m = 0.0;
  double wall_height_m = 0.0;
};

class CoverageRepair {
 public:
  /// Cells of `reference` at `cell_size_m`, seen with `camera`.
  CoverageRepair(const Scene& reference, const CameraModel& camera, double cell_size_m,
                 const CoverageRepairOptions& options);
  CoverageRepair(const CoverageRepair&) = delete;  // the evaluator refers to the members
  CoverageRepair& operator=(const CoverageRepair&) = delete;

  /// The cells `vp` sees in the reference map are expected from it until Done(vp.id).
  void Expect(const Viewpoint& vp);
  /// `id` is visited or skipped: its cells are no longer expected from it.
  void Done(int id);
  /// Marks the cells the camera sees from `pose` through `unexplained` as seen.
  void Track(const CameraPose& pose, const VoxelMap& unexplained);

  /// The cells lost with `vp` (after Done(vp.id)): its nominal cells not seen and no longer
  /// expected; with blocked_only, only those hidden from vp by `unexplained`.
  std::vector<uint32_t> LostCells(const Viewpoint& vp, const VoxelMap& unexplained,
                                  bool blocked_only) const;

  /// Up to max_per_viewpoint replacement poses for `lost` (cells of viewpoint `vp`), best
  /// first, each recovering at least min_cells not recovered by the ones before, reachable
  /// (the predicate) and clear in `live`. Ids and `replaces` are left for the caller.
  std::vector<Replacement> Propose(const Viewpoint& vp, std::vector<uint32_t> lost,
                                   const LiveView& live,
                                   const std::function<bool(const Vec3&)>& reachable) const;

  const TargetSurface& surface() const { return surface_; }
  /// Reference walls, for the insertion's line-of-sight test.
  const OcclusionIndex& walls() const { return walls_; }

 private:
  // Whether the ray from p to the cell, stopped ray_margin_m in front of its face, crosses no
  // occupied voxel of `map` (unknown as free).
  bool RayFree(const VoxelMap& map, const Vec3& p, uint32_t cell) const;
  // Candidate positions in front of the lost cells, clear in `live`.
  std::vector<Vec3> Candidates(const Viewpoint& vp, const std::vector<uint32_t>& lost,
                               const LiveView& live) const;
  // A candidate pose and the cells of a sample of the lost ones it sees.
  struct Scored {
    CameraPose pose;
    std::vector<uint32_t> cells;
  };
  // The candidates that see a sample of `lost` (at least min_cells in proportion).
  std::vector<Scored> ScoreCandidates(const Viewpoint& vp, const std::vector<uint32_t>& lost,
                                      const LiveView& live) const;
  // The cells of `lost` seen from `pose` through `unexplained`.
  std::vector<uint32_t> Recovered(const CameraPose& pose, const std::vector<uint32_t>& lost,
                                  const VoxelMap& unexplained) const;
  const std::vector<uint32_t>& NominalCells(const Viewpoint& vp) const;

  CoverageRepairOptions options_;
  TargetSurface surface_;
  OcclusionIndex walls_;
  VisibilityEvaluator vis_;
  std::vector<uint8_t> seen_;       // per cell: seen so far
  std::vector<uint16_t> expected_;  // per cell: viewpoints still expected to see it
  mutable std::unordered_map<int, std::vector<uint32_t>> nominal_;  // per viewpoint id
  std::unordered_map<int, Viewpoint> pending_;                      // expected, not done
};

/// Where to insert q in the route from (the UAV's position) -> seq[0] -> ... -> seq[m-1]: the
/// k in [0, m] (before seq[k]; m: after the last) of least detour |a q| + |q b| - |a b| (b
/// absent at the end) among the places whose legs no reference wall blocks in plan view;
/// 0 when every place is blocked.
size_t CheapestInsertion(const Vec3& from, const std::vector<Vec3>& seq, const Vec3& q,
                         const OcclusionIndex& walls);

}  // namespace asip
