// What the local planner needs to know about obstacles: the distance to the nearest one with
// its gradient, and the occupied voxels near a point; plus simple implementations for tests.
#pragma once

#include <cstdint>
#include <unordered_map>
#include <vector>

#include "geometry/types.h"

namespace asip {

/// Collision information of a (live) map. The mission simulator adapts its voxel map to this;
/// the planners never see the map itself.
class CollisionField {
 public:
  virtual ~CollisionField() = default;

  /// Distance from p to the nearest obstacle [m]: positive outside, zero or negative inside.
  /// When `gradient` is not null it receives d(distance)/dp (a unit vector where defined, zero
  /// where the field is flat, e.g. far from every obstacle).
  virtual double Distance(const Vec3& p, Vec3* gradient = nullptr) const = 0;

  /// Centres of the occupied voxels within `radius` of p [m] (any order).
  virtual std::vector<Vec3> OccupiedNear(const Vec3& p, double radius) const = 0;

  /// True when every point of the segment [a, b], sampled every `step` [m], is at least
  /// `clearance` [m] from every obstacle.
  bool SegmentFree(const Vec3& a, const Vec3& b, double clearance, double step = 0.05) const;
};

/// Axis-aligned box [min, max] in metres.
struct Box3 {
  Vec3 min = Vec3::Zero();
  Vec3 max = Vec3::Zero();
};

struct Sphere3 {
  Vec3 centre = Vec3::Zero();  ///< m
  double radius = 0.0;         ///< m
};

/// Exact signed distance to a union of boxes and spheres (or "infinity" = max_distance with a
/// zero gradient when there are none). OccupiedNear reports the centres of the cells of a grid
/// of `voxel_size` whose centres lie inside a shape and that touch its surface, as a LiDAR-built
/// voxel map would hold them.
class ShapeField : public CollisionField {
 public:
  /// @throws std::invalid_argument for a non-positive voxel size, a box whose min exceeds its
  /// max or a sphere with a negative radius.
  ShapeField(std::vector<Box3> boxes, std::vector<Sphere3> spheres, double voxel_size = 0.1,
             double max_distance = 100.0);

  double Distance(const Vec3& p, Vec3* gradient = nullptr) const override;
  std::vector<Vec3> OccupiedNear(const Vec3& p, double radius) const override;

  const std::vector<Vec3>& surface_voxels() const { return voxels_; }

 private:
  static constexpr double kBucket = 1.0;  // side of the buckets OccupiedNear looks through [m]
  static int64_t BucketKey(int ix, int iy, int iz);

  std::vector<Box3> boxes_;
  std::vector<Sphere3> spheres_;
  double max_distance_;
  std::vector<Vec3> voxels_;
  std::unordered_map<int64_t, std::vector<Vec3>> buckets_;
};

/// Brute-force field over a set of occupied voxel centres: Distance is the distance to the
/// nearest centre minus `voxel_size` / 2 (the centre's cell seen as a ball). Meant for tests
/// and small maps: every query scans all points.
class PointField : public CollisionField {
 public:
  /// @throws std::invalid_argument for a negative voxel size.
  explicit PointField(std::vector<Vec3> points, double voxel_size = 0.1,
                      double max_distance = 100.0);

  double Distance(const Vec3& p, Vec3* gradient = nullptr) const override;
  std::vector<Vec3> OccupiedNear(const Vec3& p, double radius) const override;

 private:
  std::vector<Vec3> points_;
  double half_voxel_;
  double max_distance_;
};

}  // namespace asip
