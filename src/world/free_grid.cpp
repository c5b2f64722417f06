// Occupancy raster of the reference map with regions, line of sight and A* (see free_grid.h).
#include "world/free_grid.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <stdexcept>

#include "geometry/polygon.h"
#include "world/solids.h"

namespace asip {

FreeGrid::FreeGrid(const Scene& scene, const FreeGridOptions& opts) : opts_(opts) {
  const double res = opts.resolution_m;
  if (!(res > 0 && std::isfinite(res))) {
    throw std::invalid_argument(fmt::format("resolution_m: {} must be positive", res));
  }
  if (!(opts.inflation_m >= 0 && std::isfinite(opts.inflation_m))) {
    throw std::invalid_argument(
        fmt::format("inflation_m: {} must not be negative", opts.inflation_m));
  }
  const Solids solids(scene);
  const auto [lo, hi] = Bounds(solids.boundary());
  const double cx = std::ceil((hi.x() - lo.x()) / res - 1e-9);
  const double cy = std::ceil((hi.y() - lo.y()) / res - 1e-9);
  if (!(std::isfinite(cx) && std::isfinite(cy)) ||
      std::max(cx, 1.0) * std::max(cy, 1.0) > static_cast<double>(opts.max_cells)) {
    throw std::invalid_argument(
        fmt::format("resolution_m: {} m over a {:.1f} m x {:.1f} m boundary exceeds {} cells", res,
                    hi.x() - lo.x(), hi.y() - lo.y(), opts.max_cells));
  }
  origin_ = lo;
  nx_ = std::max(1, static_cast<int>(cx));
  ny_ = std::max(1, static_cast<int>(cy));
  cells_.assign(static_cast<size_t>(nx_) * ny_, CellState::kSolid);

  // Half the cell diagonal: a centre farther than this plus the inflation from every solid
  // edge makes the whole cell keep the inflation.
  const double radius = opts.inflation_m + res * std::sqrt(0.5);
  FillPolygon(solids.boundary(), CellState::kFree);
  StampEdges(solids.boundary(), radius);
  for (const SolidOutline& o : solids.outlines()) {
    FillPolygon(o.polygon, CellState::kSolid);
    StampEdges(o.polygon, radius);
  }
  if (opts.include_obstacles) {
    for (const Box& b : scene.obstacles) {
      const Polyline2 rect = {Xy(b.min), {b.max.x(), b.min.y()}, Xy(b.max), {b.min.x(), b.max.y()}};
      FillPolygon(rect, CellState::kSolid);
      StampEdges(rect, radius);
    }
  }
  LabelComponents();
}

Cell FreeGrid::CellOf(const Vec2& p) const {
  const Vec2 u = (p - origin_) / opts_.resolution_m;
  // Clamp before converting so that far-away points cannot overflow int.
  const double big = 1e9;
  return {static_cast<int>(std::floor(std::clamp(u.x(), -big, big))),
          static_cast<int>(std::floor(std::clamp(u.y(), -big, big)))};
}

Vec2 FreeGrid::CentreOf(const Cell& c) const {
  return origin_ + opts_.resolution_m * Vec2(c.ix + 0.5, c.iy + 0.5);
}

CellState FreeGrid::State(const Cell& c) const {
  return InGrid(c) ? cells_[Index(c)] : CellState::kSolid;
}

int FreeGrid::ComponentOf(const Cell& c) const { return InGrid(c) ? component_[Index(c)] : -1; }

// Even-odd scanline fill of the cells whose centres lie inside the polygon.
void FreeGrid::FillPolygon(const Polyline2& poly, CellState inside) {
  const double res = opts_.resolution_m;
  const auto [plo, phi] = Bounds(poly);
  const int y0 = std::max(0, static_cast<int>(std::floor((plo.y() - origin_.y()) / res)));
  const int y1 = std::min(ny_ - 1, static_cast<int>(std::ceil((phi.y() - origin_.y()) / res)));
  std::vector<double> xs;
  for (int iy = y0; iy <= y1; ++iy) {
    const double yc = origin_.y() + (iy + 0.5) * res;
    xs.clear();
    for (size_t i = 0; i < poly.size(); ++i) {
      const Vec2& a = poly[i];
      const Vec2& b = poly[(i + 1) % poly.size()];
      if ((a.y() > yc) != (b.y() > yc)) {
        xs.push_back(a.x() + (yc - a.y()) / (b.y() - a.y()) * (b.x() - a.x()));
      }
    }
    std::sort(xs.begin(), xs.end());
    for (size_t k = 0; k + 1 < xs.size(); k += 2) {
      // Centres x_c = origin + (ix + 0.5) res with xs[k] <= x_c < xs[k + 1].
      const double u0 = std::clamp((xs[k] - origin_.x()) / res - 0.5, -1.0, nx_ + 1.0);
      const double u1 = std::clamp((xs[k + 1] - origin_.x()) / res - 0.5, -1.0, nx_ + 1.0);
      const int x0 = std::max(0, static_cast<int>(std::ceil(u0)));
      const int x1 = std::min(nx_ - 1, static_cast<int>(std::ceil(u1)) - 1);
      for (int ix = x0; ix <= x1; ++ix) cells_[Index({ix, iy})] = inside;
    }
  }
}

// Marks solid every cell whose centre is within `radius` of an edge of the closed polygon.
void FreeGrid::StampEdges(const Polyline2& poly, double radius) {
  const double res = opts_.resolution_m;
  auto col = [&](double x) { return (x - origin_.x()) / res - 0.5; };
  auto row = [&](double y) { return (y - origin_.y()) / res - 0.5; };
  for (size_t i = 0; i < poly.size(); ++i) {
    const Vec2& a = poly[i];
    const Vec2& b = poly[(i + 1) % poly.size()];
    const Vec2 d = b - a;
    const int y0 = std::max(0, static_cast<int>(std::floor(row(std::min(a.y(), b.y()) - radius))));
    const int y1 =
        std::min(ny_ - 1, static_cast<int>(std::ceil(row(std::max(a.y(), b.y()) + radius))));
    for (int iy = y0; iy <= y1; ++iy) {
      const double yc = origin_.y() + (iy + 0.5) * res;
      // The part of the edge within `radius` of this row, in x.
      double s0 = 0.0, s1 = 1.0;
      if (std::abs(d.y()) > 1e-12) {
        s0 = (yc - radius - a.y()) / d.y();
        s1 = (yc + radius - a.y()) / d.y();
        if (s0 > s1) std::swap(s0, s1);
        s0 = std::max(s0, 0.0);
        s1 = std::min(s1, 1.0);
        if (s0 > s1) continue;
      } else if (std::abs(yc - a.y()) > radius) {
        continue;
      }
      const double xa = a.x() + s0 * d.x(), xb = a.x() + s1 * d.x();
      const int x0 = std::max(0, static_cast<int>(std::floor(col(std::min(xa, xb) - radius))));
      const int x1 = std::min(nx_ - 1, static_cast<int>(std::ceil(col(std::max(xa, xb) + radius))));
      for (int ix = x0; ix <= x1; ++ix) {
        if (PointSegmentDistance(CentreOf({ix, iy}), a, b) <= radius) {
          cells_[Index({ix, iy})] = CellState::kSolid;
        }
      }
    }
  }
}

// 4-connected labelling of the free cells by breadth-first search.
void FreeGrid::LabelComponents() {
  component_.assign(cells_.size(), -1);
  component_size_.clear();
  num_free_ = 0;
  std::vector<int64_t> queue;
  for (int64_t seed = 0; seed < static_cast<int64_t>(cells_.size()); ++seed) {
    if (cells_[seed] != CellState::kFree || component_[seed] >= 0) continue;
    const int32_t label = static_cast<int32_t>(component_size_.size());
    queue.assign(1, seed);
    component_[seed] = label;
    for (size_t q = 0; q < queue.size(); ++q) {
      const int ix = static_cast<int>(queue[q] % nx_), iy = static_cast<int>(queue[q] / nx_);
      const Cell next[4] = {{ix + 1, iy}, {ix - 1, iy}, {ix, iy + 1}, {ix, iy - 1}};
      for (const Cell& c : next) {
        if (!IsFree(c) || component_[Index(c)] >= 0) continue;
        component_[Index(c)] = label;
        queue.push_back(Index(c));
      }
    }
    component_size_.push_back(static_cast<int64_t>(queue.size()));
    num_free_ += static_cast<int64_t>(queue.size());
  }
  num_components_ = static_cast<int>(component_size_.size());
}

bool FreeGrid::LineOfSight(const Vec2& a, const Vec2& b) const {
  const Cell ca = CellOf(a), cb = CellOf(b);
  if (!IsFree(ca) || !IsFree(cb)) return false;
  // Grid traversal (Amanatides-Woo) in cell units.
  const Vec2 u = (a - origin_) / opts_.resolution_m;
  const Vec2 d = (b - a) / opts_.resolution_m;
  const double inf = std::numeric_limits<double>::infinity();
  const int sx = d.x() > 0 ? 1 : (d.x() < 0 ? -1 : 0);
  const int sy = d.y() > 0 ? 1 : (d.y() < 0 ? -1 : 0);
  const double dtx = sx != 0 ? 1.0 / std::abs(d.x()) : inf;
  const double dty = sy != 0 ? 1.0 / std::abs(d.y()) : inf;
  double tx = sx > 0 ? (ca.ix + 1 - u.x()) * dtx : (sx < 0 ? (u.x() - ca.ix) * dtx : inf);
  double ty = sy > 0 ? (ca.iy + 1 - u.y()) * dty : (sy < 0 ? (u.y() - ca.iy) * dty : inf);
  Cell c = ca;
  const int max_steps = std::abs(cb.ix - ca.ix) + std::abs(cb.iy - ca.iy);
  for (int step = 0; step < max_steps && !(c == cb); ++step) {
    // (Only when the segment moves along both axes: for an axis-aligned one tx or ty is
    // infinite, and inf - x <= 1e-12 * inf would wrongly hold.)
    if (sx != 0 && sy != 0 && std::abs(tx - ty) <= 1e-12 * std::max(1.0, tx)) {
      // Through a corner: both side cells must be free.
      if (!IsFree(Cell{c.ix + sx, c.iy}) || !IsFree(Cell{c.ix, c.iy + sy})) return false;
      c.ix += sx;
      c.iy += sy;
      tx += dtx;
      ty += dty;
      ++step;
    } else if (tx < ty) {
      c.ix += sx;
      tx += dtx;
    } else {
      c.iy += sy;
      ty += dty;
    }
    if (!IsFree(c)) return false;
  }
  return true;
}

Polyline2 FreeGrid::ShortestPath(const Vec2& from, const Vec2& to) const {
  const Cell ca = CellOf(from), cb = CellOf(to);
  const int comp = ComponentOf(ca);
  if (comp < 0 || comp != ComponentOf(cb)) return {};
  if (ca == cb) return {from, to};
  // A* over cells with octile costs in cell units; parent stored as a direction 0..7.
  static constexpr int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
  static constexpr int kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  constexpr uint8_t kNone = 255;
  const double diag = std::sqrt(2.0);
  auto heuristic = [&](const Cell& c) {
    const int dx = std::abs(c.ix - cb.ix), dy = std::abs(c.iy - cb.iy);
    return std::max(dx, dy) + (diag - 1.0) * std::min(dx, dy);
  };
  std::vector<double> g(cells_.size(), std::numeric_limits<double>::infinity());
  std::vector<uint8_t> parent(cells_.size(), kNone);
  using Entry = std::pair<double, int64_t>;  // (f, cell index)
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  g[Index(ca)] = 0.0;
  open.push({heuristic(ca), Index(ca)});
  const int64_t goal = Index(cb);
  while (!open.empty()) {
    const auto [f, idx] = open.top();
    open.pop();
    if (idx == goal) break;
    const Cell c{static_cast<int>(idx % nx_), static_cast<int>(idx / nx_)};
    if (f > g[idx] + heuristic(c) + 1e-9) continue;  // stale entry
    for (int k = 0; k < 8; ++k) {
      const Cell n{c.ix + kDx[k], c.iy + kDy[k]};
      if (!IsFree(n)) continue;
      if (k >= 4 && (!IsFree(Cell{n.ix, c.iy}) || !IsFree(Cell{c.ix, n.iy}))) continue;
      const double cost = g[idx] + (k >= 4 ? diag : 1.0);
      const int64_t ni = Index(n);
      if (cost < g[ni]) {
        g[ni] = cost;
        parent[ni] = static_cast<uint8_t>(k);
        open.push({cost + heuristic(n), ni});
      }
    }
  }
  if (parent[goal] == kNone) return {};
  // Cells from the goal back to the start, then the raw polyline through their centres.
  std::vector<Cell> cells{cb};
  while (!(cells.back() == ca)) {
    const int k = parent[Index(cells.back())];
    cells.push_back({cells.back().ix - kDx[k], cells.back().iy - kDy[k]});
  }
  std::reverse(cells.begin(), cells.end());
  Polyline2 raw{from};
  for (size_t i = 1; i + 1 < cells.size(); ++i) raw.push_back(CentreOf(cells[i]));
  raw.push_back(to);
  // String pulling: from each anchor, go as far along the raw path as sight allows.
  Polyline2 out{raw.front()};
  size_t anchor = 0;
  while (anchor + 1 < raw.size()) {
    size_t k = anchor + 1;
    while (k + 1 < raw.size() && LineOfSight(raw[anchor], raw[k + 1])) ++k;
    out.push_back(raw[k]);
    anchor = k;
  }
  return out;
}

}  // namespace asip
