// Solid outlines of the reference map (see solids.h).
#include "world/solids.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace asip {

Polyline2 DedupPoints(const Polyline2& pts, bool closed) {
  Polyline2 out;
  for (const Vec2& p : pts) {
    if (out.empty() || (p - out.back()).norm() > 1e-9) out.push_back(p);
  }
  if (closed) {
    while (out.size() > 1 && (out.front() - out.back()).norm() <= 1e-9) out.pop_back();
  }
  return out;
}

Solids::Solids(const Scene& scene) {
  boundary_ = DedupPoints(scene.boundary, true);
  if (SignedArea(boundary_) < 0) std::reverse(boundary_.begin(), boundary_.end());
  for (size_t w = 0; w < scene.walls.size(); ++w) {
    const Wall& wall = scene.walls[w];
    SolidOutline o;
    o.wall = static_cast<int>(w);
    const Polyline2 pts = DedupPoints(wall.points, wall.closed);
    if (wall.closed) {
      if (pts.size() < 3) continue;
      o.polygon = pts;
      if (SignedArea(o.polygon) < 0) std::reverse(o.polygon.begin(), o.polygon.end());
      o.edge_is_cap.assign(o.polygon.size(), false);
    } else {
      if (pts.size() < 2) continue;
      WidenedOutline wo = WidenPolyline(pts, 0.5 * wall.thickness);
      o.polygon = std::move(wo.polygon);
      o.edge_is_cap = std::move(wo.edge_is_cap);
    }
    outlines_.push_back(std::move(o));
  }
  // Bucket grid over the boundary's bounds.
  auto [lo, hi] = Bounds(boundary_);
  origin_ = lo;
  const double extent = std::max(hi.x() - lo.x(), hi.y() - lo.y());
  bucket_m_ = std::max(1.0, extent / 256.0);
  nx_ = std::max(1, static_cast<int>(std::ceil((hi.x() - lo.x()) / bucket_m_)));
  ny_ = std::max(1, static_cast<int>(std::ceil((hi.y() - lo.y()) / bucket_m_)));
  buckets_.assign(static_cast<size_t>(nx_) * ny_, {});
  for (size_t i = 0; i < outlines_.size(); ++i) {
    bounds_.push_back(Bounds(outlines_[i].polygon));
    const auto& [blo, bhi] = bounds_.back();
    const int x0 = std::clamp(static_cast<int>((blo.x() - origin_.x()) / bucket_m_), 0, nx_ - 1);
    const int x1 = std::clamp(static_cast<int>((bhi.x() - origin_.x()) / bucket_m_), 0, nx_ - 1);
    const int y0 = std::clamp(static_cast<int>((blo.y() - origin_.y()) / bucket_m_), 0, ny_ - 1);
    const int y1 = std::clamp(static_cast<int>((bhi.y() - origin_.y()) / bucket_m_), 0, ny_ - 1);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) buckets_[y * nx_ + x].push_back(static_cast<int>(i));
  }
}

const std::vector<int>& Solids::Bucket(const Vec2& p) const {
  static const std::vector<int> kNone;
  const int x = static_cast<int>(std::floor((p.x() - origin_.x()) / bucket_m_));
  const int y = static_cast<int>(std::floor((p.y() - origin_.y()) / bucket_m_));
  if (x < 0 || y < 0 || x >= nx_ || y >= ny_) return kNone;
  return buckets_[y * nx_ + x];
}

int Solids::WallContaining(const Vec2& p) const {
  for (int i : Bucket(p)) {
    const auto& [lo, hi] = bounds_[i];
    if (p.x() < lo.x() || p.y() < lo.y() || p.x() > hi.x() || p.y() > hi.y()) continue;
    if (PointInPolygon(p, outlines_[i].polygon)) return outlines_[i].wall;
  }
  return -1;
}

bool Solids::InsideSolid(const Vec2& p) const {
  if (!PointInPolygon(p, boundary_)) return true;
  return WallContaining(p) >= 0;
}

double Solids::Clearance(const Vec2& p) const {
  double best = std::numeric_limits<double>::infinity();
  const size_t nb = boundary_.size();
  for (size_t i = 0; i < nb; ++i) {
    best = std::min(best, PointSegmentDistance(p, boundary_[i], boundary_[(i + 1) % nb]));
  }
  // Outlines bucket ring by bucket ring outward from p's (clamped) bucket: every bucket of
  // ring r lies at least (r - 1) bucket sides from p, so the search stops once that exceeds
  // the nearest edge found (a scan of every outline made each query O(walls)). An outline
  // spanning several buckets may be measured more than once, which does not change the min.
  auto clamped = [&](double v, int n) {  // bucket index, clamped before the cast (NaN: 0)
    const double f = std::floor(v / bucket_m_);
    return f >= n ? n - 1 : (f >= 0 ? static_cast<int>(f) : 0);
  };
  const int bx = clamped(p.x() - origin_.x(), nx_), by = clamped(p.y() - origin_.y(), ny_);
  auto visit = [&](int x, int y) {
    for (int k : buckets_[y * nx_ + x]) {
      const auto& [lo, hi] = bounds_[k];
      const Vec2 d = (lo - p).cwiseMax(p - hi).cwiseMax(Vec2::Zero());
      if (d.norm() >= best) continue;
      const Polyline2& poly = outlines_[k].polygon;
      for (size_t i = 0; i < poly.size(); ++i) {
        best = std::min(best, PointSegmentDistance(p, poly[i], poly[(i + 1) % poly.size()]));
      }
    }
  };
  const int rings = std::max(nx_, ny_);
  for (int r = 0; r <= rings && (r - 1) * bucket_m_ < best; ++r) {
    for (int y = std::max(0, by - r); y <= std::min(ny_ - 1, by + r); ++y) {
      if (y == by - r || y == by + r) {  // top and bottom rows of the ring: all of them
        for (int x = std::max(0, bx - r); x <= std::min(nx_ - 1, bx + r); ++x) visit(x, y);
      } else {  // rows between: the two ends
        if (bx - r >= 0) visit(bx - r, y);
        if (bx + r < nx_) visit(bx + r, y);
      }
    }
  }
  return best;
}

}  // namespace asip
