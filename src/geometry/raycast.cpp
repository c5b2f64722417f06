// First-hit ray queries on a uniform 2D grid (see raycast.h).
#include "geometry/raycast.h"

#include <algorithm>
#include <cmath>

namespace asip {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Distance t >= 0 at which the 2D ray o + t d meets the segment [a, b], or +infinity.
// Parallel segments are ignored: a wall edge seen exactly edge-on is met by its neighbours.
double RaySegment(const Vec2& o, const Vec2& d, const Vec2& a, const Vec2& b) {
  const Vec2 e = b - a;
  const double denom = Cross2(d, e);
  if (std::abs(denom) < 1e-15) return kInf;
  const Vec2 ao = a - o;
  const double t = Cross2(ao, e) / denom;
  const double s = Cross2(ao, d) / denom;
  if (t < 0.0 || s < -1e-12 || s > 1.0 + 1e-12) return kInf;
  return t;
}

}  // namespace

double RayBoxEntry(const Vec3& o, const Vec3& d, const Aabb3& box) {
  double t0 = 0.0, t1 = kInf;
  for (int k = 0; k < 3; ++k) {
    if (std::abs(d[k]) < 1e-15) {
      if (o[k] < box.min[k] || o[k] > box.max[k]) return kInf;
      continue;
    }
    double u0 = (box.min[k] - o[k]) / d[k], u1 = (box.max[k] - o[k]) / d[k];
    if (u0 > u1) std::swap(u0, u1);
    t0 = std::max(t0, u0);
    t1 = std::min(t1, u1);
    if (t0 > t1) return kInf;
  }
  return t0;
}

RayCaster::RayCaster(const OcclusionIndex& occluders, const RayCasterOptions& options)
    : options_(options), walls_(occluders.walls()), boxes_(occluders.boxes()) {
  const auto [lo, hi] = OccluderBounds(walls_, boxes_);
  double g = std::max(options_.grid_m, 1e-3);
  g = std::max(g, std::max(hi.x() - lo.x(), hi.y() - lo.y()) / 2048.0);  // <= ~4M cells
  options_.grid_m = g;
  origin_ = lo - Vec2::Constant(g);
  nx_ = static_cast<int>(std::ceil((hi.x() - origin_.x()) / g)) + 2;
  ny_ = static_cast<int>(std::ceil((hi.y() - origin_.y()) / g)) + 2;
  hi_ = origin_ + Vec2(nx_ * g, ny_ * g);

  auto cx = [&](double x) {
    return std::clamp(static_cast<int>((x - origin_.x()) / g), 0, nx_ - 1);
  };
  auto cy = [&](double y) {
    return std::clamp(static_cast<int>((y - origin_.y()) / g), 0, ny_ - 1);
  };
  std::vector<std::vector<int>> cells(static_cast<size_t>(nx_) * ny_);
  constexpr double kPad = 1e-9;
  for (size_t i = 0; i < walls_.size(); ++i) {
    const Vec2 a = walls_[i].a, b = walls_[i].b;
    const int y0 = cy(std::min(a.y(), b.y()) - kPad), y1 = cy(std::max(a.y(), b.y()) + kPad);
    for (int y = y0; y <= y1; ++y) {
      // The part of the segment inside this row of cells, padded, gives its column range.
      const double band0 = origin_.y() + y * g - kPad, band1 = band0 + g + 2 * kPad;
      double xa, xb;
      if (std::abs(b.y() - a.y()) < 1e-15) {
        xa = std::min(a.x(), b.x());
        xb = std::max(a.x(), b.x());
      } else {
        const double s0 = std::clamp((band0 - a.y()) / (b.y() - a.y()), 0.0, 1.0);
        const double s1 = std::clamp((band1 - a.y()) / (b.y() - a.y()), 0.0, 1.0);
        xa = a.x() + std::min(s0, s1) * (b.x() - a.x());
        xb = a.x() + std::max(s0, s1) * (b.x() - a.x());
        if (xa > xb) std::swap(xa, xb);
      }
      for (int x = cx(xa - kPad); x <= cx(xb + kPad); ++x) {
        cells[static_cast<size_t>(y) * nx_ + x].push_back(static_cast<int>(i));
      }
    }
  }
  const int nw = static_cast<int>(walls_.size());
  for (size_t i = 0; i < boxes_.size(); ++i) {
    for (int y = cy(boxes_[i].min.y() - kPad); y <= cy(boxes_[i].max.y() + kPad); ++y) {
      for (int x = cx(boxes_[i].min.x() - kPad); x <= cx(boxes_[i].max.x() + kPad); ++x) {
        cells[static_cast<size_t>(y) * nx_ + x].push_back(nw + static_cast<int>(i));
      }
    }
  }
  cell_start_.assign(cells.size() + 1, 0);
  for (size_t c = 0; c < cells.size(); ++c) {
    cell_start_[c + 1] = cell_start_[c] + static_cast<int>(cells[c].size());
  }
  cell_items_.reserve(cell_start_.back());
  for (const auto& c : cells) cell_items_.insert(cell_items_.end(), c.begin(), c.end());
}

RayHit RayCaster::Cast(const Vec3& origin, const Vec3& dir, double max_range) const {
  RayHit best{max_range, HitKind::kNone};
  if (dir.z() < 0.0 && std::isfinite(options_.floor_z)) {
    const double t = (options_.floor_z - origin.z()) / dir.z();
    if (t >= 0.0 && t <= best.range) best = {t, HitKind::kFloor};
  } else if (dir.z() > 0.0 && std::isfinite(options_.ceiling_z)) {
    const double t = (options_.ceiling_z - origin.z()) / dir.z();
    if (t >= 0.0 && t <= best.range) best = {t, HitKind::kCeiling};
  }
  if (cell_items_.empty()) return best;

  const Vec2 o2 = Xy(origin), d2 = Xy(dir);
  double ta = 0.0, tb = best.range;
  if (!ClipSegmentToRect(o2, o2 + tb * d2, origin_, hi_, &ta, &tb)) return best;
  ta *= best.range;
  tb *= best.range;
  const double g = options_.grid_m;
  const Vec2 start = o2 + ta * d2;
  int x = std::clamp(static_cast<int>(std::floor((start.x() - origin_.x()) / g)), 0, nx_ - 1);
  int y = std::clamp(static_cast<int>(std::floor((start.y() - origin_.y()) / g)), 0, ny_ - 1);
  const int sx = d2.x() > 0 ? 1 : -1, sy = d2.y() > 0 ? 1 : -1;
  const bool mx = std::abs(d2.x()) > 1e-15, my = std::abs(d2.y()) > 1e-15;
  double tx = mx ? (origin_.x() + (x + (sx > 0)) * g - o2.x()) / d2.x() : kInf;
  double ty = my ? (origin_.y() + (y + (sy > 0)) * g - o2.y()) / d2.y() : kInf;
  const double dtx = mx ? g / std::abs(d2.x()) : kInf, dty = my ? g / std::abs(d2.y()) : kInf;
  const int nw = static_cast<int>(walls_.size());
  while (true) {
    const size_t c = static_cast<size_t>(y) * nx_ + x;
    for (int k = cell_start_[c]; k < cell_start_[c + 1]; ++k) {
      const int item = cell_items_[k];
      if (item < nw) {
        const double t = RaySegment(o2, d2, walls_[item].a, walls_[item].b);
        if (t <= best.range) best = {t, HitKind::kWall};
      } else {
        const double t = RayBoxEntry(origin, dir, boxes_[item - nw]);
        if (t <= best.range) best = {t, HitKind::kBox};
      }
    }
    const double t_exit = std::min(tx, ty);
    if (t_exit >= best.range || t_exit > tb) break;
    if (tx < ty) {
      x += sx;
      tx += dtx;
    } else {
      y += sy;
      ty += dty;
    }
    if (x < 0 || y < 0 || x >= nx_ || y >= ny_) break;
  }
  return best;
}

}  // namespace asip
