// First-hit ray queries against full-height wall prisms, axis-aligned boxes and optional floor
// and ceiling planes: the true world that the simulated LiDAR and depth camera see.
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include "geometry/occlusion_index.h"

namespace asip {

struct RayCasterOptions {
  double grid_m = 0.5;  ///< side of the 2D acceleration grid's cells, m
  /// Horizontal plane that ends downward rays (m); -infinity: none.
  double floor_z = -std::numeric_limits<double>::infinity();
  /// Horizontal plane that ends upward rays (m); +infinity: none.
  double ceiling_z = std::numeric_limits<double>::infinity();
};

/// What a ray met first.
enum class HitKind : uint8_t { kNone, kWall, kBox, kFloor, kCeiling };

struct RayHit {
  double range = 0.0;             ///< distance from the origin to the hit, m (max range on a miss)
  HitKind kind = HitKind::kNone;  ///< kNone: nothing within max range
  bool hit() const { return kind != HitKind::kNone; }
};

/// A uniform 2D grid over the wall edges and box footprints of an OcclusionIndex, traversed
/// with a DDA until the nearest intersection is certain. Walls span every height; boxes only
/// their z range. Immutable after construction, so concurrent queries are safe.
class RayCaster {
 public:
  explicit RayCaster(const OcclusionIndex& occluders, const RayCasterOptions& options = {});

  /// The first surface along origin + t * dir, t in [0, max_range]; dir must be a unit
  /// vector (m). A ray starting on or inside a surface hits it at range 0 or where it exits
  /// the wall edge it starts behind.
  RayHit Cast(const Vec3& origin, const Vec3& dir, double max_range) const;

  const RayCasterOptions& options() const { return options_; }

 private:
  RayCasterOptions options_;
  std::vector<Segment2> walls_;
  std::vector<Aabb3> boxes_;
  Vec2 origin_ = Vec2::Zero();
  Vec2 hi_ = Vec2::Zero();
  int nx_ = 1, ny_ = 1;
  // Per cell, indices into walls_ then boxes_ (boxes offset by walls_.size()), CSR layout.
  std::vector<int> cell_start_;
  std::vector<int> cell_items_;
};

/// Distance t >= 0 along the unit 3D ray o + t d at which it enters the box, or +infinity.
double RayBoxEntry(const Vec3& o, const Vec3& d, const Aabb3& box);

}  // namespace asip
