// Planar polygon and polyline predicates (see polygon.h).
#include "geometry/polygon.h"

#include <algorithm>
#include <limits>

namespace asip {

double SignedArea(const Polyline2& poly) {
  double a = 0.0;
  const size_t n = poly.size();
  for (size_t i = 0; i < n; ++i) a += Cross2(poly[i], poly[(i + 1) % n]);
  return 0.5 * a;
}

bool PointInPolygon(const Vec2& p, const Polyline2& poly) {
  bool inside = false;
  const size_t n = poly.size();
  for (size_t i = 0, j = n - 1; i < n; j = i++) {
    const Vec2& a = poly[i];
    const Vec2& b = poly[j];
    if ((a.y() > p.y()) != (b.y() > p.y())) {
      const double x = a.x() + (p.y() - a.y()) / (b.y() - a.y()) * (b.x() - a.x());
      if (p.x() < x) inside = !inside;
    }
  }
  return inside;
}

double PointSegmentDistance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  double t = len2 > 0 ? (p - a).dot(ab) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return (a + t * ab - p).norm();
}

namespace {
// Orientation of c relative to the directed line a->b, with a small tolerance so that
// collinear touching is detected robustly for coordinates of building size.
int Orient(const Vec2& a, const Vec2& b, const Vec2& c) {
  const double v = Cross2(b - a, c - a);
  const double scale = (b - a).norm() * (c - a).norm();
  const double eps = 1e-12 * std::max(scale, 1e-12);
  return v > eps ? 1 : (v < -eps ? -1 : 0);
}
bool OnSegment(const Vec2& a, const Vec2& b, const Vec2& c) {
  return std::min(a.x(), b.x()) - 1e-12 <= c.x() && c.x() <= std::max(a.x(), b.x()) + 1e-12 &&
         std::min(a.y(), b.y()) - 1e-12 <= c.y() && c.y() <= std::max(a.y(), b.y()) + 1e-12;
}
}  // namespace

bool SegmentsIntersect(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const int o1 = Orient(a, b, c), o2 = Orient(a, b, d), o3 = Orient(c, d, a), o4 = Orient(c, d, b);
  if (o1 != o2 && o3 != o4) return true;
  if (o1 == 0 && OnSegment(a, b, c)) return true;
  if (o2 == 0 && OnSegment(a, b, d)) return true;
  if (o3 == 0 && OnSegment(c, d, a)) return true;
  if (o4 == 0 && OnSegment(c, d, b)) return true;
  return false;
}

double SegmentSegmentDistance(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  if (SegmentsIntersect(a, b, c, d)) return 0.0;
  return std::min({PointSegmentDistance(a, c, d), PointSegmentDistance(b, c, d),
                   PointSegmentDistance(c, a, b), PointSegmentDistance(d, a, b)});
}

int EdgeCount(const Polyline2& pts, bool closed) {
  const int n = static_cast<int>(pts.size());
  if (n < 2) return 0;
  return closed ? n : n - 1;
}

double PolylineLength(const Polyline2& pts, bool closed) {
  double len = 0.0;
  const int ne = EdgeCount(pts, closed);
  for (int i = 0; i < ne; ++i) len += (pts[(i + 1) % pts.size()] - pts[i]).norm();
  return len;
}

double PolylineDistance(const Polyline2& a, bool a_closed, const Polyline2& b, bool b_closed) {
  double best = std::numeric_limits<double>::infinity();
  const int na = EdgeCount(a, a_closed), nb = EdgeCount(b, b_closed);
  for (int i = 0; i < na; ++i) {
    const Vec2& p0 = a[i];
    const Vec2& p1 = a[(i + 1) % a.size()];
    for (int j = 0; j < nb; ++j) {
      best = std::min(best, SegmentSegmentDistance(p0, p1, b[j], b[(j + 1) % b.size()]));
      if (best == 0.0) return 0.0;
    }
  }
  return best;
}

std::optional<std::pair<int, int>> FindSelfIntersection(const Polyline2& pts, bool closed) {
  const int n = static_cast<int>(pts.size());
  const int ne = EdgeCount(pts, closed);
  auto pt = [&](int i) -> const Vec2& { return pts[i % n]; };
  // A sweep over x-extents keeps this O(n log n + k) for the usual sparse case.
  std::vector<int> order(ne);
  for (int i = 0; i < ne; ++i) order[i] = i;
  auto xmin = [&](int e) { return std::min(pt(e).x(), pt(e + 1).x()); };
  auto xmax = [&](int e) { return std::max(pt(e).x(), pt(e + 1).x()); };
  std::sort(order.begin(), order.end(), [&](int l, int r) { return xmin(l) < xmin(r); });
  std::optional<std::pair<int, int>> found;
  for (int oi = 0; oi < ne; ++oi) {
    const int i = order[oi];
    for (int oj = oi + 1; oj < ne && xmin(order[oj]) <= xmax(i) + 1e-12; ++oj) {
      int e0 = std::min(i, order[oj]), e1 = std::max(i, order[oj]);
      const bool adjacent = (e1 == e0 + 1) || (closed && e0 == 0 && e1 == ne - 1);
      const Vec2 &a = pt(e0), &b = pt(e0 + 1), &c = pt(e1), &d = pt(e1 + 1);
      if (adjacent) {
        // Adjacent edges share one vertex; they intersect only if they fold back on each
        // other (collinear overlap).
        const Vec2 shared = (e1 == e0 + 1) ? b : a;
        const Vec2 u = ((e1 == e0 + 1) ? a : b) - shared;
        const Vec2 v = ((e1 == e0 + 1) ? d : c) - shared;
        if (std::abs(Cross2(u, v)) <= 1e-12 * u.norm() * v.norm() && u.dot(v) > 0) {
          found = std::make_pair(e0, e1);
        }
      } else if (SegmentsIntersect(a, b, c, d)) {
        found = std::make_pair(e0, e1);
      }
      if (found) return found;
    }
  }
  return std::nullopt;
}

WidenedOutline WidenPolyline(const Polyline2& pts, double half_width) {
  const int n = static_cast<int>(pts.size());
  std::vector<Vec2> normal(n - 1);  // left unit normal of each segment
  for (int i = 0; i + 1 < n; ++i) normal[i] = Perp((pts[i + 1] - pts[i]).normalized());

  // One side of the outline, walking the polyline forward with offset sign s (+1 left).
  auto side = [&](double s) {
    Polyline2 out;
    out.push_back(pts[0] + s * half_width * normal[0]);
    for (int i = 1; i + 1 < n; ++i) {
      const Vec2 n0 = s * normal[i - 1], n1 = s * normal[i];
      const Vec2 m = (n0 + n1).normalized();
      const double c = m.dot(n1);
      // The outer side of the corner is where the offset lines diverge.
      const bool outer = s * Cross2(pts[i] - pts[i - 1], pts[i + 1] - pts[i]) < 0;
      if (outer && c < 1.0 / kMitreLimit) {
        out.push_back(pts[i] + half_width * n0);
        out.push_back(pts[i] + half_width * n1);
      } else {
        out.push_back(pts[i] + half_width / std::max(c, 1.0 / kMitreLimit) * m);
      }
    }
    out.push_back(pts[n - 1] + s * half_width * normal[n - 2]);
    return out;
  };
  WidenedOutline w;
  Polyline2 left = side(1.0), right = side(-1.0);
  w.polygon = left;
  w.edge_is_cap.assign(left.size() - 1, false);
  w.edge_is_cap.push_back(true);  // end cap: last left point -> last right point
  for (auto it = right.rbegin(); it != right.rend(); ++it) w.polygon.push_back(*it);
  w.edge_is_cap.resize(w.polygon.size() - 1, false);
  w.edge_is_cap.push_back(true);  // start cap: first right point -> first left point
  // Walking left forward then right backward is clockwise; make it counter-clockwise.
  // Edge i of the reversed polygon is edge (m-2-i) mod m of the original.
  std::reverse(w.polygon.begin(), w.polygon.end());
  const int m = static_cast<int>(w.polygon.size());
  std::vector<bool> caps(m);
  for (int i = 0; i < m; ++i) caps[i] = w.edge_is_cap[((m - 2 - i) % m + m) % m];
  w.edge_is_cap = caps;
  return w;
}

Polyline2 ArcPoints(const Vec2& centre, double radius, double a0, double a1, double max_chord) {
  const double span = a1 - a0;
  // chord = 2 r sin(dtheta / 2) <= max_chord
  const double dmax = 2.0 * std::asin(std::min(1.0, max_chord / (2.0 * radius)));
  const int k = std::max(1, static_cast<int>(std::ceil(span / dmax - 1e-9)));
  Polyline2 out;
  out.reserve(k + 1);
  for (int i = 0; i <= k; ++i) {
    const double a = a0 + span * i / k;
    out.emplace_back(centre.x() + radius * std::cos(a), centre.y() + radius * std::sin(a));
  }
  return out;
}

std::pair<Vec2, Vec2> Bounds(const Polyline2& pts) {
  Vec2 lo = Vec2::Constant(std::numeric_limits<double>::infinity());
  Vec2 hi = -lo;
  for (const Vec2& p : pts) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return {lo, hi};
}

}  // namespace asip
