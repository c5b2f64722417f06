// The reference map's signed planar clearance (Solids::InsideSolid and Solids::Clearance) with
// per-cell candidate edges, for the many point queries of the live map's distance field.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "world/solids.h"

namespace asip {

/// Signed(q) is -Clearance(q) where InsideSolid(q), else Clearance(q), bit for bit as `solids`
/// computes them. A grid of square cells over [lo, hi] lists per cell the solid edges that can
/// be nearest to a point of it: with D the distance from the cell's centre to the nearest edge
/// and h the cell's half diagonal, an edge farther than D + 2h from the centre is farther than
/// D + h from every point of the cell, and the nearest edge of such a point is within D + h.
/// The minimum over the listed edges is therefore the minimum over all of them, from the same
/// PointSegmentDistance calls. A cell that no edge comes within h of lies in one region, so its
/// centre's InsideSolid holds for all of it. Points off the grid ask `solids`. Holds a
/// reference to `solids`, which must outlive it.
class PlanarClearance {
 public:
  PlanarClearance(const Solids& solids, const Vec2& lo, const Vec2& hi, double cell_m = 0.2);

  double Signed(const Vec2& q) const;

 private:
  const Solids& solids_;
  std::vector<std::pair<Vec2, Vec2>> edges_;  // boundary edges, then every outline's
  Vec2 lo_ = Vec2::Zero();
  double cell_m_ = 0.2;
  int nx_ = 0, ny_ = 0;
  std::vector<uint32_t> first_;  // per cell, its first entry in candidates_ (one more at the end)
  std::vector<uint32_t> candidates_;
  std::vector<int8_t> inside_;  // per cell: 1 inside a solid, 0 outside, -1 ask solids
};

}  // namespace asip
