// Cracks on target faces (see defects.h).
#include "world/defects.h"

#include <fmt/format.h>

#include <cmath>
#include <limits>

#include "geometry/polygon.h"
#include "world/solids.h"

namespace asip {

double FaceDistance(const Face& face, double wall_height, const Vec3& q) {
  const double dh = PointSegmentDistance(Xy(q), face.a, face.b);
  const double dz = std::max({0.0, -q.z(), q.z() - wall_height});
  return std::hypot(dh, dz);
}

int CrackFace(const std::vector<Face>& faces, double wall_height, const Crack& crack,
              double* max_distance) {
  int best = -1;
  double best_d = std::numeric_limits<double>::infinity();
  for (size_t f = 0; f < faces.size(); ++f) {
    double worst = 0.0;
    for (const Vec3& q : crack.points) {
      worst = std::max(worst, FaceDistance(faces[f], wall_height, q));
      if (worst >= best_d) break;
    }
    if (worst < best_d) {
      best_d = worst;
      best = static_cast<int>(f);
    }
  }
  if (max_distance) *max_distance = best < 0 ? -1.0 : best_d;
  return best;
}

double CrackLength(const Crack& crack) {
  double len = 0.0;
  for (size_t i = 1; i < crack.points.size(); ++i) {
    len += (crack.points[i] - crack.points[i - 1]).norm();
  }
  return len;
}

Vec2 FaceCoordinates(const Face& face, const Vec3& q) {
  const Vec2 dir = (face.b - face.a).normalized();
  return {dir.dot(Xy(q) - face.a), q.z()};
}

Vec3 FacePoint(const Face& face, const Vec2& sz) {
  const Vec2 xy = face.a + (face.b - face.a).normalized() * sz.x();
  return {xy.x(), xy.y(), sz.y()};
}

void ValidateDefects(const Scene& scene, const SceneLimits& limits) {
  if (scene.defects.empty()) return;
  if (scene.defects.size() > static_cast<size_t>(limits.max_defects)) {
    throw SceneError("defects", fmt::format("{} cracks exceed the limit of {}",
                                            scene.defects.size(), limits.max_defects));
  }
  const std::vector<Face> faces = TargetFaces(Solids(scene));
  for (size_t i = 0; i < scene.defects.size(); ++i) {
    const Crack& c = scene.defects[i];
    const std::string path = fmt::format("defects[{}]", i);
    if (c.points.size() < 2) {
      throw SceneError(path + ".points",
                       fmt::format("a crack needs at least 2 points, got {}", c.points.size()));
    }
    if (!(c.width_mm > 0 && c.width_mm <= 100)) {
      throw SceneError(path + ".width_mm", fmt::format("{} mm is not in (0, 100]", c.width_mm));
    }
    const int f = CrackFace(faces, scene.wall_height, c);
    for (size_t k = 0; k < c.points.size(); ++k) {
      const double d = FaceDistance(faces[f], scene.wall_height, c.points[k]);
      if (d > kDefectFaceTolerance) {
        throw SceneError(fmt::format("{}.points[{}]", path, k),
                         fmt::format("{:.3f} m from target face {}, the nearest to the whole "
                                     "crack (every point lies within {} m of one face)",
                                     d, f, kDefectFaceTolerance));
      }
    }
  }
}

}  // namespace asip
