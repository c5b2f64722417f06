// Region-growing segmentation of the target surface (see segmentation.h).
#include "global/segmentation.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <unordered_map>

namespace asip {
namespace {

// Neighbour lists of columns by a spatial hash with cells of the neighbour radius.
std::vector<std::vector<int>> Neighbours(const TargetSurface& s, double radius) {
  const int n = static_cast<int>(s.columns.size());
  auto key = [&](int x, int y) {
    return (static_cast<int64_t>(x) << 32) ^ static_cast<uint32_t>(y);
  };
  std::unordered_map<int64_t, std::vector<int>> hash;
  auto cell = [&](const Vec2& p, int* x, int* y) {
    *x = static_cast<int>(std::floor(p.x() / radius));
    *y = static_cast<int>(std::floor(p.y() / radius));
  };
  for (int i = 0; i < n; ++i) {
    int x, y;
    cell(s.columns[i].xy, &x, &y);
    hash[key(x, y)].push_back(i);
  }
  std::vector<std::vector<int>> nb(n);
  for (int i = 0; i < n; ++i) {
    int x, y;
    cell(s.columns[i].xy, &x, &y);
    for (int dx = -1; dx <= 1; ++dx) {
      for (int dy = -1; dy <= 1; ++dy) {
        auto it = hash.find(key(x + dx, y + dy));
        if (it == hash.end()) continue;
        for (int j : it->second) {
          if (j != i && (s.columns[j].xy - s.columns[i].xy).norm() < radius) nb[i].push_back(j);
        }
      }
    }
    std::sort(nb[i].begin(), nb[i].end());
  }
  return nb;
}

double Angle(const Vec2& a, const Vec2& b) { return std::acos(std::clamp(a.dot(b), -1.0, 1.0)); }

}  // namespace

std::vector<SurfaceSegment> SegmentSurface(const TargetSurface& surface,
                                           const SegmentationOptions& options) {
  const int n = static_cast<int>(surface.columns.size());
  const double radius = options.neighbour_factor * surface.cell_size;
  const std::vector<std::vector<int>> nb = Neighbours(surface, radius);
  auto normal = [&](int i) -> const Vec2& { return surface.faces[surface.columns[i].face].normal; };

  // Curvature: the largest normal turn to a neighbouring column, per metre.
  std::vector<double> curvature(n, 0.0);
  for (int i = 0; i < n; ++i) {
    for (int j : nb[i]) {
      const double d = (surface.columns[j].xy - surface.columns[i].xy).norm();
      if (d > 1e-9) curvature[i] = std::max(curvature[i], Angle(normal(i), normal(j)) / d);
    }
  }
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return curvature[a] < curvature[b]; });

  const double max_angle = DegToRad(options.smoothness_deg);
  std::vector<int> label(n, -1);
  std::vector<SurfaceSegment> segments;
  for (int seed : order) {
    if (label[seed] >= 0) continue;
    const int id = static_cast<int>(segments.size());
    const Vec2 seed_normal = normal(seed);
    const int wall = surface.faces[surface.columns[seed].face].wall;
    std::vector<int> members = {seed}, queue = {seed};
    label[seed] = id;
    while (!queue.empty()) {
      const int c = queue.back();
      queue.pop_back();
      // A border column (high curvature) joins but does not grow, except as the seed.
      if (c != seed && curvature[c] > options.curvature_max_per_m) continue;
      for (int j : nb[c]) {
        if (label[j] >= 0) continue;
        if (surface.faces[surface.columns[j].face].wall != wall) continue;
        if (Angle(normal(j), seed_normal) > 0.5 * max_angle) continue;
        label[j] = id;
        members.push_back(j);
        queue.push_back(j);
      }
    }
    SurfaceSegment seg;
    seg.id = id;
    seg.wall = wall;
    Vec2 sum = Vec2::Zero();
    for (int m : members) sum += surface.columns[m].width * normal(m);
    seg.normal = sum.norm() > 1e-12 ? sum.normalized() : seed_normal;
    // Principal direction: along the surface with the free side (normal) on the left.
    seg.dir = -Perp(seg.normal);
    std::stable_sort(members.begin(), members.end(), [&](int a, int b) {
      return surface.columns[a].xy.dot(seg.dir) < surface.columns[b].xy.dot(seg.dir);
    });
    seg.columns = members;
    for (int m : members) {
      seg.length_m += surface.columns[m].width;
      seg.max_deviation_rad = std::max(seg.max_deviation_rad, Angle(normal(m), seg.normal));
    }
    const CellColumn& first = surface.columns[members.front()];
    const CellColumn& last = surface.columns[members.back()];
    seg.a = first.xy - 0.5 * first.width * seg.dir;
    seg.b = last.xy + 0.5 * last.width * seg.dir;
    segments.push_back(std::move(seg));
  }
  return segments;
}

}  // namespace asip
