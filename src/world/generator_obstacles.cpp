// Hidden obstacle boxes of the benchmark scenes (PlaceObstacles in generator.h): mostly in
// front of wall faces, where the inspection viewpoints are, clear of walls and of each other.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "geometry/polygon.h"
#include "world/generator.h"
#include "world/solids.h"

namespace asip {
namespace {

// A target face: a segment with the unit normal pointing into free space.
struct Face {
  Vec2 a, b, normal;
};

// Target faces of the reference map: the long sides of open walls, the sides of footprints
// (outward normals) and the boundary (inward normals).
std::vector<Face> TargetFaces(const Solids& solids) {
  std::vector<Face> faces;
  auto add = [&](const Polyline2& poly, const std::vector<bool>* caps, double sign) {
    for (size_t i = 0; i < poly.size(); ++i) {
      if (caps != nullptr && (*caps)[i]) continue;
      const Vec2 a = poly[i], b = poly[(i + 1) % poly.size()];
      if ((b - a).norm() < 1e-6) continue;
      faces.push_back({a, b, sign * Perp((b - a).normalized())});
    }
  };
  add(solids.boundary(), nullptr, 1.0);  // CCW: the interior is on the left
  for (const SolidOutline& o : solids.outlines()) add(o.polygon, &o.edge_is_cap, -1.0);
  return faces;
}

// Distance from p to the axis-aligned rectangle [lo, hi] (0 inside).
double PointRectDistance(const Vec2& p, const Vec2& lo, const Vec2& hi) {
  return (lo - p).cwiseMax(p - hi).cwiseMax(Vec2::Zero()).norm();
}

// Gap between two axis-aligned rectangles (0 when they overlap).
double RectRectDistance(const Vec2& alo, const Vec2& ahi, const Vec2& blo, const Vec2& bhi) {
  return (alo - bhi).cwiseMax(blo - ahi).cwiseMax(Vec2::Zero()).norm();
}

}  // namespace

void PlaceObstacles(Scene& scene, int count, const ObstacleOptions& opts, Rng& rng) {
  if (count <= 0) return;
  const Solids solids(scene);
  const Polyline2& boundary = solids.boundary();
  const std::vector<Face> faces = TargetFaces(solids);
  std::vector<double> cumulative;  // face lengths, summed, for length-weighted choice
  double total = 0.0;
  for (const Face& f : faces) cumulative.push_back(total += (f.b - f.a).norm());
  std::vector<std::pair<Vec2, Vec2>> outline_bounds;
  for (const SolidOutline& o : solids.outlines()) outline_bounds.push_back(Bounds(o.polygon));
  const auto [blo, bhi] = Bounds(boundary);
  const double hmax = std::min(opts.height_m.max, scene.wall_height);
  const double hmin = std::min(opts.height_m.min, hmax);
  const double gap = opts.clearance_m;
  const Vec2 start = Xy(StartOf(scene));

  // True when the footprint [lo, hi] keeps `gap` from every solid and every placed box.
  auto fits = [&](const Vec2& lo, const Vec2& hi) {
    const Polyline2 rect = {lo, {hi.x(), lo.y()}, hi, {lo.x(), hi.y()}};
    for (const Vec2& c : rect) {
      if (!PointInPolygon(c, boundary)) return false;
    }
    if (PolylineDistance(rect, true, boundary, true) < gap) return false;
    if (PointRectDistance(start, lo, hi) < opts.start_clearance_m) return false;
    for (const Box& b : scene.obstacles) {
      if (RectRectDistance(lo, hi, Xy(b.min), Xy(b.max)) < gap) return false;
    }
    for (size_t k = 0; k < outline_bounds.size(); ++k) {
      const auto& [olo, ohi] = outline_bounds[k];
      if (RectRectDistance(lo, hi, olo, ohi) >= gap) continue;
      const Polyline2& poly = solids.outlines()[k].polygon;
      if (PolylineDistance(rect, true, poly, true) < gap) return false;
      // Edges apart: only containment either way is left to exclude.
      if (PointInPolygon(rect.front(), poly) || PointInPolygon(poly.front(), rect)) return false;
    }
    return true;
  };

  for (int i = 0; i < count; ++i) {
    bool done = false;
    for (int t = 0; t < opts.max_tries_per_box && !done; ++t) {
      const Vec2 size(rng.Uniform(opts.side_m.min, opts.side_m.max),
                      rng.Uniform(opts.side_m.min, opts.side_m.max));
      const double height = rng.Uniform(hmin, hmax);
      Vec2 centre;
      if (!faces.empty() && rng.Uniform01() < opts.near_face_fraction) {
        const double at = rng.Uniform(0.0, total);
        const size_t f = std::min<size_t>(
            std::lower_bound(cumulative.begin(), cumulative.end(), at) - cumulative.begin(),
            faces.size() - 1);
        const Face& face = faces[f];
        const Vec2 q = face.a + rng.Uniform01() * (face.b - face.a);
        // Half the box's extent along the normal, so that the gap is measured to its side.
        const double support =
            0.5 * (size.x() * std::abs(face.normal.x()) + size.y() * std::abs(face.normal.y()));
        centre =
            q + (rng.Uniform(opts.face_gap_m.min, opts.face_gap_m.max) + support) * face.normal;
      } else {
        centre = Vec2(rng.Uniform(blo.x(), bhi.x()), rng.Uniform(blo.y(), bhi.y()));
      }
      Box box;
      box.min =
          Vec3(RoundMm(centre.x() - 0.5 * size.x()), RoundMm(centre.y() - 0.5 * size.y()), 0.0);
      box.max =
          Vec3(RoundMm(box.min.x() + size.x()), RoundMm(box.min.y() + size.y()), RoundMm(height));
      if (fits(Xy(box.min), Xy(box.max))) {
        scene.obstacles.push_back(box);
        done = true;
      }
    }
    if (!done) {
      throw std::runtime_error(fmt::format(
          "obstacles: placed only {} of {} boxes; no room for more at {} m from walls and "
          "other boxes after {} tries (use fewer boxes or a larger scale)",
          i, count, gap, opts.max_tries_per_box));
    }
  }
}

}  // namespace asip
