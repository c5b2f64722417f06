// A signed Euclidean distance field over a whole voxel map, kept up to date from the map's
// change log: each voxel whose occupancy flips is applied as one site added to one transform
// and one site removed from the other, touching only the voxels whose distance can change.
//
// Design. Every voxel stores the squared distance (voxels squared, an integer) to the nearest
// voxel of the other kind: a free voxel to the nearest occupied one ("outside"), an occupied
// voxel to the nearest free one ("inside"). These are two exact EDTs, each with its own sites
// (occupied voxels for the outside one, free voxels for the inside one), stored in one array
// because each is needed only where the other is zero. A flip of voxel v adds v to the sites
// of one EDT and removes it from the other:
//  - Adding a site a lowers d to |q - a| exactly where q lies in a's new Voronoi cell, which
//    is convex. A breadth-first search from a visits voxel p while |p - a| - d(p) <= sqrt(3)
//    (in voxels): for any q of the cell, every voxel crossed by the segment [a, q] has its
//    centre within sqrt(3)/2 of the segment, and |x - a| - d(x) is 2-Lipschitz and <= 0 on it,
//    so the search reaches every q of the cell (the discrete cell alone need not be connected,
//    which is what makes FIESTA's and Voxblox's wavefronts approximate).
//  - Removing a site s can raise d only at voxels whose nearest site was s (d(q) = |q - s|):
//    the same search from s finds them all. Their new values come from the exact separable
//    transform (Felzenszwalb-Huttenlocher, SquaredEdt) of the sites in their bounding box
//    grown by M voxels; a value at most M^2 is exact, since every closer site lies in the box.
//    M starts at the region's largest old distance (a lower bound of the new ones) and doubles
//    until every value passes (at worst the box is the whole map).
// So the field equals a full transform of the current map after every update, to the bit:
// squared distances are integers and the signed metric value of a voxel is computed by the
// same float expression as DistanceField's. The first update, a different map, or a change log
// that dropped entries the field had not read run the full transform.
//
// Obstacles are seen over the whole map (not only in a window around the UAV), and the grid
// ends at the map's bounds: voxels outside it are not sites of either kind.
#pragma once

#include <cstdint>
#include <vector>

#include "sensing/distance_field.h"
#include "sensing/voxel_map.h"

namespace asip {

class IncrementalDistanceField {
 public:
  /// `unknown` says how never-observed voxels count.
  explicit IncrementalDistanceField(UnknownAs unknown = UnknownAs::kFree) : unknown_(unknown) {}

  /// Brings the field up to date with `map` (which it does not keep): applies the voxels that
  /// changed since the last call, or runs the full transform (see the file comment).
  void Update(const VoxelMap& map);

  /// Signed distance at a voxel centre, m: to the nearest occupied centre at a free voxel,
  /// minus the distance to the nearest free centre at an occupied one; max_distance() outside
  /// the grid or where no voxel of the other kind exists.
  double DistanceAt(const Vec3i& index) const {
    const Vec3i c = index - lo_;
    if ((c.array() < 0).any() || (c.array() >= n_.array()).any()) return max_distance_;
    return At(c.x(), c.y(), c.z());
  }
  /// The same by index local to the grid (0 <= x < size().x() and so on), unchecked.
  float At(int x, int y, int z) const {
    return dist_[static_cast<size_t>(x) +
                 static_cast<size_t>(n_.x()) * (y + static_cast<size_t>(n_.y()) * z)];
  }

  /// First voxel index of the grid (the map's) and its size (zero before the first Update).
  const Vec3i& lo() const { return lo_; }
  const Vec3i& size() const { return n_; }
  double resolution() const { return res_; }
  /// The grid's diagonal, m: the cap of every value.
  double max_distance() const { return max_distance_; }

  /// Voxels (global indices) whose occupancy the last Update flipped; empty after a full one.
  const std::vector<Vec3i>& flipped() const { return flipped_; }
  /// True when the last Update ran the full transform.
  bool rebuilt() const { return rebuilt_; }
  int64_t full_updates() const { return full_updates_; }  ///< full transforms run
  int64_t flips() const { return flip_count_; }           ///< flips applied incrementally

 private:
  struct Cell {
    int x, y, z;
  };
  bool Occupied(const VoxelMap& map, const Vec3i& index) const;
  void Rebuild(const VoxelMap& map);
  void Flip(const Cell& v);
  // Squared distance of voxel li in the EDT whose sites have occupancy `site_occ`.
  float Sq(size_t li, uint8_t site_occ) const { return occ_[li] == site_occ ? 0.0f : sq_[li]; }
  // Breadth-first search from `from` over voxels with |p - from| - d(p) <= sqrt(3) in the EDT
  // whose sites have occupancy site_occ; calls visit(p, li, |p - from|^2) on each.
  template <typename Visit>
  void Search(const Cell& from, uint8_t site_occ, Visit&& visit);
  // Exact new squared distances of the non-sites `region` in the EDT of site_occ, none of them
  // below old_max (voxels squared).
  void Recompute(const std::vector<Cell>& region, uint8_t site_occ, float old_max);
  void Store(size_t li, float sq);
  size_t Linear(const Cell& c) const {
    return static_cast<size_t>(c.x) +
           static_cast<size_t>(n_.x()) * (c.y + static_cast<size_t>(n_.y()) * c.z);
  }

  UnknownAs unknown_;
  const VoxelMap* map_ = nullptr;  // the map of the last Update, to tell a different one
  uint64_t read_ = 0;              // the map's change count at the last Update
  double res_ = 0.1;
  Vec3i lo_ = Vec3i::Zero();
  Vec3i n_ = Vec3i::Zero();
  double max_distance_ = 0.0;
  std::vector<uint8_t> occ_;    // 1: occupied
  std::vector<float> sq_;       // squared distance to the nearest voxel of the other kind
  std::vector<float> dist_;     // the signed metric value
  std::vector<uint32_t> seen_;  // search stamps
  uint32_t stamp_ = 0;
  std::vector<Cell> queue_;
  std::vector<Vec3i> changes_, flipped_;
  bool rebuilt_ = false;
  int64_t full_updates_ = 0, flip_count_ = 0;
  EdtScratch scratch_;
  std::vector<uint8_t> box_site_;
  std::vector<float> box_sq_;
};

}  // namespace asip
