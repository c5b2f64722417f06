// Line-of-sight queries against full-height wall prisms (2D segments) and axis-aligned boxes,
// accelerated by a uniform 2D grid traversed with a DDA.
#pragma once

#include <utility>
#include <vector>

#include "geometry/types.h"

namespace asip {

struct Segment2 {
  Vec2 a = Vec2::Zero();
  Vec2 b = Vec2::Zero();
};

struct Aabb3 {
  Vec3 min = Vec3::Zero();
  Vec3 max = Vec3::Zero();
};

/// Where a 2D segment p(t) = a + t (b - a), t in [0, 1], crosses a box's footprint.
struct BoxCrossing {
  double t0 = 0.0, t1 = 0.0;  ///< parameter interval inside the footprint
  double zmin = 0.0, zmax = 0.0;
  int box = -1;  ///< index into OcclusionIndex::boxes()
};

/// Occluders of one world: wall edges, which block sight at every height (the prisms span
/// the whole flight envelope), and boxes, which block only between their z limits.
class OcclusionIndex {
 public:
  /// grid_m: side of the acceleration grid's cells (m).
  OcclusionIndex(std::vector<Segment2> walls, std::vector<Aabb3> boxes, double grid_m = 1.0);

  /// True when the 2D segment [a, b] touches any wall edge.
  bool WallsBlock(const Vec2& a, const Vec2& b) const;
  /// Appends every box footprint crossed by [a, b] (each box once).
  void BoxCrossings(const Vec2& a, const Vec2& b, std::vector<BoxCrossing>* out) const;
  /// True when the 3D segment [a, b] is blocked by a wall edge or a box.
  bool Blocked(const Vec3& a, const Vec3& b) const;

  /// Whether a ray whose 2D crossings are `crossings` is blocked at heights za -> zb.
  static bool CrossingsBlock(const std::vector<BoxCrossing>& crossings, double za, double zb);

  const std::vector<Segment2>& walls() const { return walls_; }
  const std::vector<Aabb3>& boxes() const { return boxes_; }

 private:
  template <typename Visit>
  void Traverse(const Vec2& a, const Vec2& b, Visit&& visit) const;
  std::vector<Segment2> walls_;
  std::vector<Aabb3> boxes_;
  Vec2 origin_ = Vec2::Zero();
  double grid_m_ = 1.0;
  int nx_ = 1, ny_ = 1;
  std::vector<std::vector<int>> wall_cells_;  // wall indices per grid cell
  std::vector<std::vector<int>> box_cells_;   // box indices per grid cell
};

/// Horizontal bounds {lo, hi} of wall segments and box footprints (zeros when both are empty).
std::pair<Vec2, Vec2> OccluderBounds(const std::vector<Segment2>& walls,
                                     const std::vector<Aabb3>& boxes);

/// Parameter interval of the 2D segment [a, b] inside the rectangle [lo, hi]; false if none.
bool ClipSegmentToRect(const Vec2& a, const Vec2& b, const Vec2& lo, const Vec2& hi, double* t0,
                       double* t1);

}  // namespace asip
