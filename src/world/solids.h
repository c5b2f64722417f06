// The reference map as solid 2D outlines extruded to wall height: the boundary polygon, the
// widened outline of every open wall and every closed footprint, with point queries.
#pragma once

#include <vector>

#include "geometry/polygon.h"
#include "world/scene.h"

namespace asip {

/// One solid outline: a counter-clockwise polygon, the wall it came from, and per edge
/// whether it is an end cap (blocks sight, not an inspection target).
struct SolidOutline {
  Polyline2 polygon;
  std::vector<bool> edge_is_cap;
  int wall = -1;  ///< index into Scene::walls
};

/// Solid geometry of the reference map with a bucket grid for point-in-solid queries.
class Solids {
 public:
  explicit Solids(const Scene& scene);

  /// The boundary as a counter-clockwise polygon.
  const Polyline2& boundary() const { return boundary_; }
  const std::vector<SolidOutline>& outlines() const { return outlines_; }

  /// True when p is outside the boundary or strictly inside a wall or footprint outline.
  bool InsideSolid(const Vec2& p) const;
  /// Index of a wall whose outline holds p, or -1.
  int WallContaining(const Vec2& p) const;
  /// Distance from p to the nearest solid edge (boundary or outline), m.
  double Clearance(const Vec2& p) const;

 private:
  const std::vector<int>& Bucket(const Vec2& p) const;
  Polyline2 boundary_;
  std::vector<SolidOutline> outlines_;
  std::vector<std::pair<Vec2, Vec2>> bounds_;  // per outline
  Vec2 origin_ = Vec2::Zero();
  double bucket_m_ = 2.0;
  int nx_ = 1, ny_ = 1;
  std::vector<std::vector<int>> buckets_;  // outline indices whose bounds touch a bucket
};

/// Removes consecutive duplicate points (and a closing point equal to the first for closed
/// polylines).
Polyline2 DedupPoints(const Polyline2& pts, bool closed);

}  // namespace asip
