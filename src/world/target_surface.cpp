// Target faces and cells (see target_surface.h).
#include "world/target_surface.h"

#include <cmath>

#include "world/solids.h"

namespace asip {
namespace {

// Splits [0, length] into pieces of at most step; returns {centre, size} of each piece.
std::vector<std::pair<double, double>> Split(double length, double step) {
  std::vector<std::pair<double, double>> out;
  const int n = std::max(1, static_cast<int>(std::ceil(length / step - 1e-9)));
  for (int k = 0; k < n; ++k) {
    const double s0 = k * step, s1 = std::min(length, (k + 1) * step);
    if (s1 - s0 > 1e-12) out.emplace_back(0.5 * (s0 + s1), s1 - s0);
  }
  return out;
}

}  // namespace

double TargetSurface::TotalArea() const {
  double w = 0.0, h = 0.0;
  for (const auto& c : columns) w += c.width;
  for (double r : row_h) h += r;
  return w * h;
}

double TargetSurface::FlaggedArea(const std::vector<uint8_t>& flags) const {
  double a = 0.0;
  for (size_t i = 0; i < flags.size(); ++i) {
    if (flags[i]) a += CellArea(i);
  }
  return a;
}

std::vector<Face> TargetFaces(const Solids& solids) {
  std::vector<Face> faces;
  // Boundary: counter-clockwise, so the interior (free side) is on the left of each edge.
  const Polyline2& b = solids.boundary();
  for (size_t i = 0; i < b.size(); ++i) {
    const Vec2 &p = b[i], &q = b[(i + 1) % b.size()];
    faces.push_back({p, q, Perp((q - p).normalized()), -1, static_cast<int>(i)});
  }
  // Outlines: counter-clockwise around the solid, so free space is on the right.
  for (const SolidOutline& o : solids.outlines()) {
    for (size_t i = 0; i < o.polygon.size(); ++i) {
      if (o.edge_is_cap[i]) continue;
      const Vec2 &p = o.polygon[i], &q = o.polygon[(i + 1) % o.polygon.size()];
      if ((q - p).norm() < 1e-9) continue;
      faces.push_back({p, q, -Perp((q - p).normalized()), o.wall, static_cast<int>(i)});
    }
  }
  return faces;
}

TargetSurface BuildTargetSurface(const Scene& scene, double cell_size) {
  const Solids solids(scene);
  TargetSurface s;
  s.cell_size = cell_size;
  s.wall_height = scene.wall_height;
  s.faces = TargetFaces(solids);
  for (size_t f = 0; f < s.faces.size(); ++f) {
    const Face& face = s.faces[f];
    const Vec2 dir = face.b - face.a;
    const double len = dir.norm();
    for (const auto& [c, w] : Split(len, cell_size)) {
      const Vec2 xy = face.a + dir * (c / len);
      // A cell centred inside another solid (where walls meet) is not a target.
      if (solids.InsideSolid(xy + 1e-3 * face.normal)) continue;
      s.columns.push_back({xy, w, static_cast<int>(f)});
    }
  }
  for (const auto& [c, h] : Split(scene.wall_height, cell_size)) {
    s.row_z.push_back(c);
    s.row_h.push_back(h);
  }
  return s;
}

}  // namespace asip
