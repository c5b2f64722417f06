// Line-of-sight queries on a uniform grid (see occlusion_index.h).
#include "geometry/occlusion_index.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "geometry/polygon.h"

namespace asip {

bool ClipSegmentToRect(const Vec2& a, const Vec2& b, const Vec2& lo, const Vec2& hi, double* t0,
                       double* t1) {
  double lo_t = 0.0, hi_t = 1.0;
  const Vec2 d = b - a;
  for (int k = 0; k < 2; ++k) {
    if (std::abs(d[k]) < 1e-15) {
      if (a[k] < lo[k] || a[k] > hi[k]) return false;
      continue;
    }
    double u0 = (lo[k] - a[k]) / d[k], u1 = (hi[k] - a[k]) / d[k];
    if (u0 > u1) std::swap(u0, u1);
    lo_t = std::max(lo_t, u0);
    hi_t = std::min(hi_t, u1);
    if (lo_t > hi_t) return false;
  }
  *t0 = lo_t;
  *t1 = hi_t;
  return true;
}

std::pair<Vec2, Vec2> OccluderBounds(const std::vector<Segment2>& walls,
                                     const std::vector<Aabb3>& boxes) {
  Vec2 lo = Vec2::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (const auto& s : walls) {
    lo = lo.cwiseMin(s.a).cwiseMin(s.b);
    hi = hi.cwiseMax(s.a).cwiseMax(s.b);
  }
  for (const auto& bx : boxes) {
    lo = lo.cwiseMin(Xy(bx.min));
    hi = hi.cwiseMax(Xy(bx.max));
  }
  if (!(lo.x() <= hi.x())) lo = hi = Vec2::Zero();
  return {lo, hi};
}

OcclusionIndex::OcclusionIndex(std::vector<Segment2> walls, std::vector<Aabb3> boxes, double grid_m)
    : walls_(std::move(walls)), boxes_(std::move(boxes)), grid_m_(grid_m) {
  const auto [lo, hi] = OccluderBounds(walls_, boxes_);
  // Keep the grid to at most ~4M cells whatever the extent.
  grid_m_ = std::max(grid_m_, std::max(hi.x() - lo.x(), hi.y() - lo.y()) / 2048.0);
  origin_ = lo - Vec2::Constant(grid_m_);
  nx_ = static_cast<int>(std::ceil((hi.x() - origin_.x()) / grid_m_)) + 2;
  ny_ = static_cast<int>(std::ceil((hi.y() - origin_.y()) / grid_m_)) + 2;
  wall_cells_.assign(static_cast<size_t>(nx_) * ny_, {});
  box_cells_.assign(static_cast<size_t>(nx_) * ny_, {});
  for (size_t i = 0; i < walls_.size(); ++i) {
    Traverse(walls_[i].a, walls_[i].b, [&](int cell) {
      wall_cells_[cell].push_back(static_cast<int>(i));
      return false;
    });
  }
  for (size_t i = 0; i < boxes_.size(); ++i) {
    const int x0 = static_cast<int>((boxes_[i].min.x() - origin_.x()) / grid_m_);
    const int x1 = static_cast<int>((boxes_[i].max.x() - origin_.x()) / grid_m_);
    const int y0 = static_cast<int>((boxes_[i].min.y() - origin_.y()) / grid_m_);
    const int y1 = static_cast<int>((boxes_[i].max.y() - origin_.y()) / grid_m_);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) box_cells_[y * nx_ + x].push_back(static_cast<int>(i));
  }
}

// Visits the grid cells the segment [a, b] passes through, in order (Amanatides-Woo), with a
// one-cell-wide guard so that segments passing exactly through grid corners are not missed.
// Stops early when visit returns true.
template <typename Visit>
void OcclusionIndex::Traverse(const Vec2& a, const Vec2& b, Visit&& visit) const {
  auto cell_of = [&](const Vec2& p, int* x, int* y) {
    *x = std::clamp(static_cast<int>(std::floor((p.x() - origin_.x()) / grid_m_)), 0, nx_ - 1);
    *y = std::clamp(static_cast<int>(std::floor((p.y() - origin_.y()) / grid_m_)), 0, ny_ - 1);
  };
  int x, y, xe, ye;
  cell_of(a, &x, &y);
  cell_of(b, &xe, &ye);
  const Vec2 d = b - a;
  const int sx = d.x() > 0 ? 1 : -1, sy = d.y() > 0 ? 1 : -1;
  const double inf = std::numeric_limits<double>::infinity();
  const double dtx = std::abs(d.x()) > 1e-15 ? grid_m_ / std::abs(d.x()) : inf;
  const double dty = std::abs(d.y()) > 1e-15 ? grid_m_ / std::abs(d.y()) : inf;
  const double bx = origin_.x() + (x + (sx > 0 ? 1 : 0)) * grid_m_;
  const double by = origin_.y() + (y + (sy > 0 ? 1 : 0)) * grid_m_;
  double tx = std::abs(d.x()) > 1e-15 ? (bx - a.x()) / d.x() : inf;
  double ty = std::abs(d.y()) > 1e-15 ? (by - a.y()) / d.y() : inf;
  const int max_steps = std::abs(xe - x) + std::abs(ye - y) + 2;
  for (int step = 0; step <= max_steps; ++step) {
    if (visit(y * nx_ + x)) return;
    if (x == xe && y == ye) return;
    // Near a corner crossing also visit the diagonal neighbour the segment grazes.
    if (std::abs(tx - ty) < 1e-9) {
      const int cx = std::clamp(x + sx, 0, nx_ - 1), cy = std::clamp(y + sy, 0, ny_ - 1);
      if (visit(y * nx_ + cx)) return;
      if (visit(cy * nx_ + x)) return;
    }
    if (tx < ty) {
      x += sx;
      tx += dtx;
    } else {
      y += sy;
      ty += dty;
    }
    if (x < 0 || y < 0 || x >= nx_ || y >= ny_) return;
  }
}

bool OcclusionIndex::WallsBlock(const Vec2& a, const Vec2& b) const {
  bool hit = false;
  Traverse(a, b, [&](int cell) {
    for (int i : wall_cells_[cell]) {
      if (SegmentsIntersect(a, b, walls_[i].a, walls_[i].b)) {
        hit = true;
        return true;
      }
    }
    return false;
  });
  return hit;
}

void OcclusionIndex::BoxCrossings(const Vec2& a, const Vec2& b,
                                  std::vector<BoxCrossing>* out) const {
  if (boxes_.empty()) return;
  const size_t first = out->size();
  Traverse(a, b, [&](int cell) {
    for (int i : box_cells_[cell]) {
      bool seen = false;
      for (size_t k = first; k < out->size() && !seen; ++k) seen = (*out)[k].box == i;
      if (seen) continue;
      double t0, t1;
      if (ClipSegmentToRect(a, b, Xy(boxes_[i].min), Xy(boxes_[i].max), &t0, &t1)) {
        out->push_back({t0, t1, boxes_[i].min.z(), boxes_[i].max.z(), i});
      }
    }
    return false;
  });
}

bool OcclusionIndex::CrossingsBlock(const std::vector<BoxCrossing>& crossings, double za,
                                    double zb) {
  for (const BoxCrossing& c : crossings) {
    // z is linear in t, so its range over [t0, t1] is spanned by the two ends.
    const double z0 = za + c.t0 * (zb - za), z1 = za + c.t1 * (zb - za);
    if (std::max(z0, z1) >= c.zmin && std::min(z0, z1) <= c.zmax) return true;
  }
  return false;
}

bool OcclusionIndex::Blocked(const Vec3& a, const Vec3& b) const {
  if (WallsBlock(Xy(a), Xy(b))) return true;
  std::vector<BoxCrossing> crossings;
  BoxCrossings(Xy(a), Xy(b), &crossings);
  return CrossingsBlock(crossings, a.z(), b.z());
}

}  // namespace asip
