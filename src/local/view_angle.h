// The adaptive view-angle planner (the paper's Algorithm 2): scores on the reference map's
// target cells, raised where an upcoming viewpoint's nominal view is blocked in the live map and
// lowered where the camera has looked; a 360-degree set of candidate yaws raycast in the live
// map, each summed over the cells it would see and weighted by w = (cos(phi - phi_i) + 1) / 2.
#pragma once

#include <cstdint>
#include <nlohmann/json_fwd.hpp>
#include <unordered_map>
#include <vector>

#include "geometry/occlusion_index.h"
#include "sensing/camera.h"
#include "sensing/voxel_map.h"
#include "world/target_surface.h"

namespace asip {

struct ViewAngleOptions {
  double score_initial = 1.0;    ///< score of every reference cell at the start [-]
  double score_occluded = 30.0;  ///< raised score of a cell hidden from a blocked nominal view [-]
  double score_scanned = 0.05;   ///< lowered score of a cell the camera has looked at [-]
  int candidates = 360;          ///< candidate view angles spread over the full circle [-]
  double update_hz = 5.0;        ///< decisions per second in the simulator [Hz]
  double yaw_rate_max = 0.8;     ///< yaw rate the commanded angle is flown with [rad/s]
  /// Adapt only when the best candidate sees at least this much weighted occluded score
  /// (score_occluded x cells x weight); below it the nominal yaw is kept [-].
  double min_score = 20.0;
  double min_gain = 1.05;  ///< ... and beats the nominal angle's weighted sum by this factor [-]
  int cell_stride = 1;     ///< the planner scores every k-th cell column and row [-]
  double ray_end_margin_m = 0.12;  ///< rays stop this far in front of the cell's face [m]
  int lookahead_viewpoints = 3;    ///< viewpoints, from the current one, checked for blocking
  /// A viewpoint counts as blocked when at least this fraction of its nominal cells is hidden
  /// by occupied voxels of the live map [-].
  double blocked_fraction = 0.02;
  /// A cell counts as scanned only when its whole ray runs through voxels observed free in
  /// the `observed` map given to MarkScanned (false: unobserved voxels count as free, as they
  /// do for the candidate scores).
  bool scanned_needs_observed = true;
};

nlohmann::json ViewAngleOptionsToJson(const ViewAngleOptions& o);

/// One decision.
struct ViewDecision {
  double yaw = 0.0;             ///< commanded view angle [rad]
  bool adapted = false;         ///< false: the nominal angle was kept
  double score = 0.0;           ///< weighted score of the chosen angle [-]
  double nominal_score = 0.0;   ///< weighted score of the nominal angle [-]
  double occluded_score = 0.0;  ///< weighted score of occluded cells at the best angle [-]
  int cells_considered = 0;     ///< sampled cells in range and free of the live map's voxels
};

class ViewAnglePlanner {
 public:
  /// `surface` and `reference` (occluders of the reference map) are kept by reference and must
  /// outlive the planner. @throws std::invalid_argument for bad options.
  ViewAnglePlanner(const TargetSurface& surface, const OcclusionIndex& reference,
                   const CameraModel& camera, const ViewAngleOptions& options = {});

  /// IdentifyBlockedViewpoints + GetOccludedRegions for one viewpoint: its nominal view's
  /// sampled cells (seen in the reference map) whose rays from the viewpoint cross an occupied
  /// voxel of `map` are raised to score_occluded unless already scanned. Returns whether the
  /// viewpoint is blocked (blocked_fraction). `key` identifies the viewpoint for caching.
  bool MarkBlocked(const VoxelMap& map, int key, const CameraPose& nominal);

  /// Lowers to score_scanned every sampled cell the camera sees from `pose` in `map`; with
  /// scanned_needs_observed and an `observed` map, the ray must also run through voxels that
  /// map has observed free (the occupancy map that the sensors' free rays update).
  /// Returns the number of cells newly marked.
  int MarkScanned(const VoxelMap& map, const CameraPose& pose, const VoxelMap* observed = nullptr);

  /// The weighted argmax over the candidate angles from position p with the nominal angle
  /// phi_nominal (pitch 0), or phi_nominal when no candidate passes min_score / min_gain.
  ViewDecision Decide(const VoxelMap& map, const Vec3& p, double phi_nominal) const;

  /// Weighted sums of all scores and of the occluded cells' scores per candidate angle k
  /// (yaw = 2 pi k / candidates); the core of Decide, exposed for figures and tests.
  void CandidateScores(const VoxelMap& map, const Vec3& p, double phi_nominal,
                       std::vector<double>* total, std::vector<double>* occluded,
                       int* cells_considered = nullptr) const;

  /// Sampled cell count, and the occluded-but-not-scanned ones among the nominal view of `key`
  /// (0 if MarkBlocked was never called for it).
  size_t sample_count() const { return samples_.size(); }
  int OpenOccludedCells(int key) const;
  double Score(size_t sample) const { return samples_[sample].score; }
  uint32_t SampleCell(size_t sample) const { return samples_[sample].cell; }
  bool IsOccluded(size_t sample) const { return samples_[sample].occluded; }
  bool IsScanned(size_t sample) const { return samples_[sample].scanned; }
  const ViewAngleOptions& options() const { return options_; }

 private:
  struct Sample {
    uint32_t cell = 0;
    double score = 1.0;
    bool occluded = false, scanned = false;
  };
  template <typename Emit>
  void ForEachInRange(const Vec3& p, Emit&& emit) const;  // samples within range_max of p
  bool RayFree(const VoxelMap& map, const Vec3& p, size_t sample, UnknownAs unknown) const;
  void Rescore(Sample* s) const;

  const TargetSurface& surface_;
  const OcclusionIndex& reference_;
  CameraModel camera_;
  CameraFrustum frustum_;
  ViewAngleOptions options_;
  std::vector<Sample> samples_;
  std::vector<int> sample_of_cell_;                         // -1 for cells that are not sampled
  std::unordered_map<int, std::vector<uint32_t>> nominal_;  // key -> sampled cells it sees
  // 1 m buckets of samples by column position, for the range query.
  Vec2 origin_ = Vec2::Zero();
  int nx_ = 1, ny_ = 1;
  std::vector<std::vector<uint32_t>> buckets_;
};

}  // namespace asip
