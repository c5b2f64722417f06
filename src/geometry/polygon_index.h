// A closed polygon indexed by horizontal strips, for point queries against polygons of many
// edges (an imported boundary) in time proportional to the edges near the query's height.
#pragma once

#include <vector>

#include "geometry/types.h"

namespace asip {

class PolygonIndex {
 public:
  /// Indexes the edges of the closed polygon (edge i joins point i and point i+1 mod n). The
  /// strip count adapts so that the index holds at most about 8 entries per edge.
  explicit PolygonIndex(const Polyline2& polygon);

  /// The answer of PointInPolygon(p, polygon) (even-odd rule), from the edges of p's strip.
  bool Contains(const Vec2& p) const;

  /// True when some edge lies within tol (m) of p.
  bool NearEdge(const Vec2& p, double tol) const;

  /// Indices of the edges whose y-extent meets [y_lo, y_hi], ascending, each once.
  std::vector<int> EdgesBetween(double y_lo, double y_hi) const;

  const Polyline2& polygon() const { return poly_; }
  int strips() const { return static_cast<int>(strips_.size()); }

 private:
  int StripOf(double y) const;  // clamped to [0, strips - 1]

  Polyline2 poly_;
  double y0_ = 0.0, strip_h_ = 1.0;
  std::vector<std::vector<int>> strips_;  // edges whose y-extent meets each strip
};

}  // namespace asip
