// The live occupancy map: a bounded voxel grid in flat arrays with OctoMap's log-odds sensor
// model (SPEC section 6), a 3D DDA per beam, seeding from the reference map, fast queries.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <vector>

#include "sensing/lidar.h"
#include "world/scene.h"

namespace asip {

using Vec3i = Eigen::Vector3i;

enum class VoxelState : uint8_t { kUnknown, kFree, kOccupied };

/// How a query treats voxels that were never observed.
enum class UnknownAs : uint8_t { kFree, kOccupied };

struct VoxelMapOptions {
  double resolution_m = 0.1;         ///< voxel side, m
  double prob_hit = 0.7;             ///< occupancy probability of a return's voxel
  double prob_miss = 0.35;           ///< occupancy probability of a voxel a ray passes through
  double clamp_min = 0.12;           ///< lower probability clamp
  double clamp_max = 0.97;           ///< upper probability clamp
  double occupancy_threshold = 0.5;  ///< observed voxels at or above it are occupied
  double insert_max_range_m = -1.0;  ///< returns beyond it count as free up to it, m; <= 0: none
  int64_t max_voxels = 32'000'000;   ///< larger grids are refused (5 bytes a voxel)
};

/// Reads the fields present in j (others keep base's values); throws std::runtime_error naming
/// the field for a wrong type, a non-finite number or a value out of range.
VoxelMapOptions VoxelMapOptionsFromJson(const nlohmann::json& j, const VoxelMapOptions& base = {});
nlohmann::json VoxelMapOptionsToJson(const VoxelMapOptions& o);

/// Probability -> log-odds, as OctoMap computes it (single precision).
float LogOdds(double probability);

/// Voxel (i, j, k) covers [i, i+1) x [j, j+1) x [k, k+1) times the resolution in world metres,
/// the same lattice as OctoMap's keys, so maps of equal resolution line up voxel for voxel.
/// Each scan updates a voxel at most once and a return wins over a pass-through (as OctoMap's
/// insertPointCloud does). Outside the grid everything is unknown and nothing is stored.
class VoxelMap {
 public:
  /// A grid covering [min_m, max_m], widened to whole voxels. Throws std::invalid_argument for
  /// inconsistent options or a grid of more than options.max_voxels voxels (naming its size).
  VoxelMap(const Vec3& min_m, const Vec3& max_m, const VoxelMapOptions& options = {});

  /// Inserts one scan: free along every ray (the end voxel excluded), occupied at returns.
  void InsertScan(const Scan& scan);
  /// The same from raw arrays: hit[i] != 0 marks points[i] as a return.
  void InsertRays(const Vec3& origin, const std::vector<Vec3>& points,
                  const std::vector<uint8_t>& hit);
  /// Marks the known reference map as occupied at the clamp: every voxel column whose centre
  /// lies inside a wall, a footprint or outside the boundary, or within half a voxel diagonal
  /// of one of their edges (so that thin and slanted walls stay watertight), over all heights;
  /// and every voxel whose centre lies below z = 0 or above wall_height (floor and ceiling).
  void SeedFromScene(const Scene& scene);

  VoxelState State(const Vec3& p) const { return StateAt(IndexOf(p)); }
  bool IsOccupied(const Vec3& p) const { return StateAt(IndexOf(p)) == VoxelState::kOccupied; }
  /// True when no voxel on the segment [a, b] (both end voxels included) is occupied, or
  /// unknown when unknown = kOccupied. Parts of the segment outside the grid count as unknown.
  bool RayFree(const Vec3& a, const Vec3& b, UnknownAs unknown = UnknownAs::kFree) const;
  /// Distance from a along [a, b] to where it enters the first occupied voxel (0 when a's own
  /// voxel is occupied), if any, m.
  std::optional<double> FirstOccupied(const Vec3& a, const Vec3& b) const;

  /// Global voxel index of a point (may lie outside the grid).
  Vec3i IndexOf(const Vec3& p) const;
  Vec3 CenterOf(const Vec3i& index) const;
  bool Contains(const Vec3i& index) const {
    return index.x() >= lo_.x() && index.y() >= lo_.y() && index.z() >= lo_.z() &&
           index.x() < lo_.x() + n_.x() && index.y() < lo_.y() + n_.y() &&
           index.z() < lo_.z() + n_.z();
  }
  VoxelState StateAt(const Vec3i& index) const {
    if (!Contains(index)) return VoxelState::kUnknown;
    const size_t li = Linear(index - lo_);
    if (!(flags_[li] & kObserved)) return VoxelState::kUnknown;
    return log_odds_[li] >= l_occ_ ? VoxelState::kOccupied : VoxelState::kFree;
  }
  /// Log-odds of an observed voxel inside the grid; 0 otherwise.
  float LogOddsAt(const Vec3i& index) const;
  /// Sets a voxel's log-odds (clamped) and marks it observed; ignored outside the grid.
  void SetLogOdds(const Vec3i& index, float log_odds);

  const VoxelMapOptions& options() const { return options_; }
  double resolution() const { return options_.resolution_m; }
  /// First voxel index of the grid and its size in voxels.
  const Vec3i& lo() const { return lo_; }
  const Vec3i& size() const { return n_; }
  Vec3 min_corner() const { return lo_.cast<double>() * options_.resolution_m; }
  Vec3 max_corner() const { return (lo_ + n_).cast<double>() * options_.resolution_m; }
  int64_t voxel_count() const { return static_cast<int64_t>(n_.x()) * n_.y() * n_.z(); }
  int64_t CountState(VoxelState state) const;

  /// Number of voxel state changes (unknown, free, occupied) recorded since construction.
  uint64_t change_count() const { return change_start_ + change_log_.size(); }
  /// Appends to out the global indices of the voxels whose state changed since change number
  /// `from` (a value change_count() returned), in order, possibly repeated. False (out
  /// untouched) when the log no longer holds all of them: it keeps at most kChangeLogMax
  /// entries, dropping the oldest half when full, so a reader that fell behind rebuilds.
  bool ChangesSince(uint64_t from, std::vector<Vec3i>* out) const;
  static constexpr size_t kChangeLogMax = size_t{1} << 18;

  float hit_log_odds() const { return l_hit_; }
  float miss_log_odds() const { return l_miss_; }
  float min_log_odds() const { return l_min_; }
  float max_log_odds() const { return l_max_; }
  float threshold_log_odds() const { return l_occ_; }

  static constexpr uint8_t kObserved = 1;  ///< flag bit of a voxel that has been observed

 private:
  size_t Linear(const Vec3i& local) const {
    return static_cast<size_t>(local.x()) +
           static_cast<size_t>(n_.x()) * (local.y() + static_cast<size_t>(n_.y()) * local.z());
  }
  VoxelState StateOfLinear(size_t li) const {
    if (!(flags_[li] & kObserved)) return VoxelState::kUnknown;
    return log_odds_[li] >= l_occ_ ? VoxelState::kOccupied : VoxelState::kFree;
  }
  // Records voxel li in the change log when its state differs from `before`.
  void NoteChange(size_t li, VoxelState before);
  template <typename Visit>
  void Walk(const Vec3& a, const Vec3& b, bool include_end, Visit&& visit) const;

  VoxelMapOptions options_;
  double inv_res_ = 10.0;
  Vec3i lo_ = Vec3i::Zero();
  Vec3i n_ = Vec3i::Zero();
  float l_hit_ = 0, l_miss_ = 0, l_min_ = 0, l_max_ = 0, l_occ_ = 0;
  std::vector<float> log_odds_;
  std::vector<uint8_t> flags_;        // bit 0: observed; bits 1-2: marks of the scan being inserted
  std::vector<size_t> touched_;       // voxels marked by the scan being inserted
  std::vector<uint32_t> change_log_;  // linear indices of the last state changes
  uint64_t change_start_ = 0;         // change number of change_log_[0]
};

/// A map covering the scene's boundary with margin_m on each side, from one voxel below the
/// floor to one above wall_height. Throws std::invalid_argument when it would be too large.
VoxelMap MakeSceneMap(const Scene& scene, const VoxelMapOptions& options = {},
                      double margin_m = 0.3);

}  // namespace asip
