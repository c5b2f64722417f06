// The live map as the local planners see it: a CollisionField over the simulator's voxel map,
// the map's signed distance field read in a window re-centred on the UAV, and the reference
// walls beyond that window.
#pragma once

#include <vector>

#include "local/collision_field.h"
#include "sensing/incremental_distance_field.h"
#include "sensing/voxel_map.h"
#include "sim/planar_clearance.h"
#include "world/scene.h"
#include "world/solids.h"

namespace asip {

struct MapFieldOptions {
  Vec3 window_half_extent_m = Vec3(3.5, 3.5, 1.8);  ///< half size of the distance window [m]
  double bucket_m = 0.5;  ///< side of OccupiedNear's buckets (whole voxels, >= 1) [m]
};

/// Distance(p) is, inside the window around the last Update's centre, the smaller of the map's
/// signed distance field (walls seeded from the reference map and everything the LiDAR has
/// marked occupied, kept up to date incrementally: IncrementalDistanceField) and the exact
/// distance to the reference map's walls, floor and ceiling (known everywhere); outside the
/// window the latter alone. The window is clipped to the map's grid. OccupiedNear lists the
/// occupied voxels of the map that touch free space (surface voxels), from buckets of the whole
/// map kept up to date from the voxels each Update flips, bucket by bucket in z, y, x order and
/// by voxel index within a bucket. Holds references to the map and the scene: both must
/// outlive the field.
class VoxelMapField : public CollisionField {
 public:
  VoxelMapField(const Scene& reference, const VoxelMap& map, const MapFieldOptions& options = {});

  /// Brings the distance field and the occupied-voxel buckets up to date with the map's
  /// current state and centres the window on `centre`.
  void Update(const Vec3& centre);

  double Distance(const Vec3& p, Vec3* gradient = nullptr) const override;
  std::vector<Vec3> OccupiedNear(const Vec3& p, double radius) const override;

  /// Signed distance to the reference map alone (walls as full-height prisms, floor z = 0,
  /// ceiling at wall height) [m], with its gradient when requested.
  double ReferenceDistance(const Vec3& p, Vec3* gradient = nullptr) const;

  /// True when p lies between the centres of the window's outermost voxels.
  bool InWindow(const Vec3& p) const;
  const IncrementalDistanceField& distances() const { return sdf_; }
  const VoxelMap& map() const { return map_; }

 private:
  bool IsSurfaceVoxel(const Vec3i& index) const;
  void RebuildBuckets();
  // Puts voxel `index` into its bucket or takes it out as it is a surface voxel or not.
  void RefreshSurface(const Vec3i& index);
  struct Surface {
    uint32_t index;  // map-local linear index: the order within a bucket
    Vec3 centre;
    bool operator<(const Surface& o) const { return index < o.index; }
  };
  std::vector<Surface>& BucketOf(const Vec3i& index);

  const VoxelMap& map_;
  Solids solids_;
  PlanarClearance planar_;  // solids_'s, over the map's extent
  double wall_height_;
  MapFieldOptions options_;
  IncrementalDistanceField sdf_;
  Vec3i window_lo_ = Vec3i::Zero();  // first voxel of the window (global index)
  Vec3i window_n_ = Vec3i::Zero();   // its size in voxels (zero before the first Update)
  int bucket_voxels_ = 5;            // bucket side [voxels]
  Eigen::Vector3i nb_ = Eigen::Vector3i::Zero();  // buckets along x, y, z from the map's corner
  std::vector<std::vector<Surface>> buckets_;     // ascending index
  std::vector<uint8_t> surface_;                  // per map voxel: in its bucket
};

/// True when some occupied voxel of `map` has its centre within `radius` of p [m].
bool AnyOccupiedWithin(const VoxelMap& map, const Vec3& p, double radius);

}  // namespace asip
