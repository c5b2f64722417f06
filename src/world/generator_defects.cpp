// Random cracks on the target faces of a scene (PlaceDefects in generator.h): random walks in
// the face's own frame (position along the face, height), some branching off another crack.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>

#include "world/defects.h"
#include "world/generator.h"
#include "world/solids.h"
#include "world/target_surface.h"

namespace asip {
namespace {

// Where a crack may run on one face: [lo, hi] in face coordinates (s along the face, z).
struct FaceBox {
  Vec2 lo, hi;
  bool Contains(const Vec2& q) const {
    return q.x() >= lo.x() && q.x() <= hi.x() && q.y() >= lo.y() && q.y() <= hi.y();
  }
};

// A random walk from `start` in direction `angle` (rad, in the face frame) of about `length`
// m; stops early at the edge of `box` or where the face is inside another solid. Nothing when
// fewer than two points remain.
std::optional<std::vector<Vec2>> Walk(const Vec2& start, double angle, double length,
                                      const FaceBox& box, const Face& face, const Solids& solids,
                                      const DefectOptions& opts, Rng& rng) {
  const double turn = opts.turn_deg * kPi / 180.0;
  if (solids.InsideSolid(Xy(FacePoint(face, start)) + 1e-3 * face.normal)) return std::nullopt;
  std::vector<Vec2> pts{start};
  const int steps = std::max(1, static_cast<int>(std::ceil(length / opts.step_m)));
  const double step = length / steps;
  for (int i = 0; i < steps; ++i) {
    angle += rng.Uniform(-turn, turn);
    const Vec2 next = pts.back() + step * Vec2(std::cos(angle), std::sin(angle));
    const Vec3 w = FacePoint(face, next);
    if (!box.Contains(next) || solids.InsideSolid(Xy(w) + 1e-3 * face.normal)) break;
    pts.push_back(next);
  }
  if (pts.size() < 2) return std::nullopt;
  return pts;
}

Crack ToCrack(const std::vector<Vec2>& pts, const Face& face, double width_mm) {
  Crack c;
  for (const Vec2& q : pts) {
    const Vec3 w = FacePoint(face, q);
    c.points.emplace_back(RoundMm(w.x()), RoundMm(w.y()), RoundMm(w.z()));
  }
  c.width_mm = std::round(width_mm * 100.0) / 100.0;
  return c;
}

// Index of a face drawn with probability proportional to its usable length.
int DrawFace(const std::vector<double>& cumulative, Rng& rng) {
  const double r = rng.Uniform(0.0, cumulative.back());
  return static_cast<int>(std::upper_bound(cumulative.begin(), cumulative.end(), r) -
                          cumulative.begin());
}

}  // namespace

void PlaceDefects(Scene& scene, int count, const DefectOptions& opts, Rng& rng) {
  const Solids solids(scene);
  const std::vector<Face> faces = TargetFaces(solids);
  const double m = opts.margin_m;
  std::vector<double> cumulative;
  double total = 0.0;
  for (const Face& f : faces) {
    total += std::max(0.0, (f.b - f.a).norm() - 2 * m);
    cumulative.push_back(total);
  }
  if (count > 0 && (total <= 0 || scene.wall_height <= 2 * m)) {
    throw std::runtime_error("generate: no target face is large enough for a crack");
  }
  int parent_face = -1;
  std::vector<Vec2> parent;  // the previous crack in its face's frame
  double parent_width = 0.0;
  for (int k = 0; k < count; ++k) {
    std::optional<std::vector<Vec2>> pts;
    int f = -1;
    double width = rng.Uniform(opts.width_mm.min, opts.width_mm.max);
    const bool branch = !parent.empty() && rng.Uniform01() < opts.branch_probability;
    for (int t = 0; t < opts.max_tries_per_crack && !pts; ++t) {
      Vec2 start;
      double angle = 0.0, length = 0.0;
      if (branch) {
        f = parent_face;
        const size_t i = 1 + rng.UniformInt(static_cast<int>(parent.size()) - 1);
        start = parent[i - 1];
        const Vec2 d = parent[i] - parent[i - 1];
        const double side = rng.Uniform01() < 0.5 ? -1.0 : 1.0;
        angle = std::atan2(d.y(), d.x()) + side * rng.Uniform(30.0, 70.0) * kPi / 180.0;
        double parent_len = 0.0;
        for (size_t j = 1; j < parent.size(); ++j) parent_len += (parent[j] - parent[j - 1]).norm();
        length = std::max(2 * opts.step_m, rng.Uniform(0.3, 0.6) * parent_len);
        width = std::max(opts.width_mm.min, 0.6 * parent_width);
      } else {
        f = DrawFace(cumulative, rng);
        const double len = (faces[f].b - faces[f].a).norm();
        start = Vec2(rng.Uniform(m, len - m), rng.Uniform(m, scene.wall_height - m));
        angle = rng.Uniform(0.0, 2.0 * kPi);
        length = rng.Uniform(opts.length_m.min, opts.length_m.max);
      }
      const double len = (faces[f].b - faces[f].a).norm();
      const FaceBox box{{m, m}, {len - m, scene.wall_height - m}};
      pts = Walk(start, angle, length, box, faces[f], solids, opts, rng);
    }
    if (!pts) {
      throw std::runtime_error(fmt::format("generate: crack {} found no place after {} tries", k,
                                           opts.max_tries_per_crack));
    }
    scene.defects.push_back(ToCrack(*pts, faces[f], width));
    parent_face = f;
    parent = *pts;
    parent_width = width;
  }
}

}  // namespace asip
