// The live map as the local planners see it: a CollisionField over the simulator's voxel map,
// a signed distance window re-centred on the UAV, and the reference walls beyond that window.
#pragma once

#include <vector>

#include "local/collision_field.h"
#include "sensing/distance_field.h"
#include "sensing/voxel_map.h"
#include "world/scene.h"
#include "world/solids.h"

namespace asip {

struct MapFieldOptions {
  Vec3 window_half_extent_m = Vec3(3.5, 3.5, 1.8);  ///< half size of the distance window [m]
  double bucket_m = 0.5;  ///< side of the buckets that OccupiedNear looks through [m]
};

/// Distance(p) is the smaller of the distance window's value (walls seeded from the reference
/// map and everything the LiDAR has marked occupied near the UAV) and the exact distance to the
/// reference map's walls, floor and ceiling (known everywhere). OccupiedNear lists the occupied
/// voxels of the map that touch free space (surface voxels), from buckets built at Update
/// inside the window and by direct voxel lookups outside it. Holds references to the map and
/// the scene: both must outlive the field.
class VoxelMapField : public CollisionField {
 public:
  VoxelMapField(const Scene& reference, const VoxelMap& map, const MapFieldOptions& options = {});

  /// Recomputes the distance window and the occupied-voxel buckets around `centre` from the
  /// map's current state.
  void Update(const Vec3& centre);

  double Distance(const Vec3& p, Vec3* gradient = nullptr) const override;
  std::vector<Vec3> OccupiedNear(const Vec3& p, double radius) const override;

  /// Signed distance to the reference map alone (walls as full-height prisms, floor z = 0,
  /// ceiling at wall height) [m], with its gradient when requested.
  double ReferenceDistance(const Vec3& p, Vec3* gradient = nullptr) const;

  const DistanceField& window() const { return edt_; }
  const VoxelMap& map() const { return map_; }

 private:
  bool IsSurfaceVoxel(const Vec3i& index) const;
  void ScanVoxels(const Vec3& p, double radius, std::vector<Vec3>* out) const;
  bool BucketsCover(const Vec3& p, double radius) const;

  const VoxelMap& map_;
  Solids solids_;
  double wall_height_;
  MapFieldOptions options_;
  DistanceField edt_;
  Vec3 bucket_lo_ = Vec3::Zero();  // corner of the bucket grid [m]
  Eigen::Vector3i nb_ = Eigen::Vector3i::Zero();
  std::vector<std::vector<Vec3>> buckets_;
  Vec3 covered_lo_ = Vec3::Zero(), covered_hi_ = Vec3::Zero();  // voxels gathered [m]
};

/// True when some occupied voxel of `map` has its centre within `radius` of p [m].
bool AnyOccupiedWithin(const VoxelMap& map, const Vec3& p, double radius);

}  // namespace asip
