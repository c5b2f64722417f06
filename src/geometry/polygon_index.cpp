// Strip index of a polygon's edges (see polygon_index.h).
#include "geometry/polygon_index.h"

#include <algorithm>
#include <cmath>

#include "geometry/polygon.h"

namespace asip {

PolygonIndex::PolygonIndex(const Polyline2& polygon) : poly_(polygon) {
  const size_t n = poly_.size();
  if (n == 0) return;
  double y_lo = poly_[0].y(), y_hi = poly_[0].y(), sum_dy = 0.0;
  for (size_t i = 0; i < n; ++i) {
    const Vec2& a = poly_[i];
    const Vec2& b = poly_[(i + 1) % n];
    y_lo = std::min(y_lo, a.y());
    y_hi = std::max(y_hi, a.y());
    sum_dy += std::abs(b.y() - a.y());
  }
  const double height = y_hi - y_lo;
  // An edge spanning dy lands in about dy / h + 1 of S strips of height h: n + sum_dy * S /
  // height entries in all. Up to n / 2 strips, fewer when the edges are long (a comb of tall
  // teeth) so that there are at most about 8 entries per edge.
  double s = std::max(1.0, 0.5 * static_cast<double>(n));
  if (height > 0 && sum_dy > 0) s = std::min(s, 7.0 * static_cast<double>(n) * height / sum_dy);
  const int count = height > 0 ? static_cast<int>(std::clamp(s, 1.0, 65536.0)) : 1;
  y0_ = y_lo;
  strip_h_ = height > 0 ? height / count : 1.0;
  strips_.assign(count, {});
  for (size_t i = 0; i < n; ++i) {
    const double ya = poly_[i].y(), yb = poly_[(i + 1) % n].y();
    const int s0 = StripOf(std::min(ya, yb)), s1 = StripOf(std::max(ya, yb));
    for (int k = s0; k <= s1; ++k) strips_[k].push_back(static_cast<int>(i));
  }
}

int PolygonIndex::StripOf(double y) const {
  const double k = std::floor((y - y0_) / strip_h_);
  if (!(k > 0)) return 0;  // NaN too
  return static_cast<int>(std::min(k, static_cast<double>(strips_.size() - 1)));
}

bool PolygonIndex::Contains(const Vec2& p) const {
  const size_t n = poly_.size();
  if (n == 0) return false;
  // The crossing test of PointInPolygon, for the edges that can straddle p.y: those of its
  // strip (an edge straddling p.y has p.y within its y-extent, hence in one of its strips).
  bool inside = false;
  for (int i : strips_[StripOf(p.y())]) {
    const Vec2& a = poly_[(i + 1) % n];
    const Vec2& b = poly_[i];
    if ((a.y() > p.y()) != (b.y() > p.y())) {
      const double x = a.x() + (p.y() - a.y()) / (b.y() - a.y()) * (b.x() - a.x());
      if (p.x() < x) inside = !inside;
    }
  }
  return inside;
}

bool PolygonIndex::NearEdge(const Vec2& p, double tol) const {
  const size_t n = poly_.size();
  if (n == 0) return false;
  for (int s = StripOf(p.y() - tol), e = StripOf(p.y() + tol); s <= e; ++s) {
    for (int i : strips_[s]) {
      if (PointSegmentDistance(p, poly_[i], poly_[(i + 1) % n]) <= tol) return true;
    }
  }
  return false;
}

std::vector<int> PolygonIndex::EdgesBetween(double y_lo, double y_hi) const {
  std::vector<int> out;
  if (poly_.empty()) return out;
  for (int s = StripOf(y_lo), e = StripOf(y_hi); s <= e; ++s) {
    out.insert(out.end(), strips_[s].begin(), strips_[s].end());
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace asip
