// Semantic validation of a scene and its default start (see scene.h).
#include "world/scene.h"

#include <fmt/format.h>

#include <cmath>

#include "geometry/polygon.h"
#include "geometry/polygon_index.h"
#include "world/defects.h"
#include "world/solids.h"

namespace asip {
namespace {

std::string Idx(const std::string& base, size_t i) { return fmt::format("{}[{}]", base, i); }

// Checks a closed polygon: enough distinct points, an area, no self-intersection.
void CheckPolygon(const Polyline2& raw, const std::string& path) {
  const Polyline2 pts = DedupPoints(raw, true);
  if (pts.size() < 3) {
    throw SceneError(path,
                     fmt::format("polygon has {} distinct points, needs at least 3", pts.size()));
  }
  if (auto x = FindSelfIntersection(pts, true)) {
    throw SceneError(
        path, fmt::format("self-intersecting: edge {} crosses edge {}", x->first, x->second));
  }
  if (std::abs(SignedArea(pts)) < 1e-9) throw SceneError(path, "polygon has no area");
}

// Neither inside nor within 1 um of an edge (indexed: boundaries may have many points).
bool OutsideBoundary(const Vec2& p, const PolygonIndex& boundary) {
  return !boundary.Contains(p) && !boundary.NearEdge(p, 1e-6);
}

// Throws when a coordinate lies beyond the limit (before any geometry squares it).
template <typename V>
void CheckCoordinates(const V& p, const std::string& path, double limit) {
  for (int k = 0; k < p.size(); ++k) {
    if (!(std::abs(p[k]) <= limit)) {
      throw SceneError(path, fmt::format("coordinate {:g} m is beyond the limit of {:g} m from "
                                         "the origin",
                                         p[k], limit));
    }
  }
}

void CheckAllCoordinates(const Scene& scene, double limit) {
  for (size_t i = 0; i < scene.boundary.size(); ++i) {
    CheckCoordinates(scene.boundary[i], Idx("boundary", i), limit);
  }
  for (size_t w = 0; w < scene.walls.size(); ++w) {
    for (size_t i = 0; i < scene.walls[w].points.size(); ++i) {
      CheckCoordinates(scene.walls[w].points[i], Idx(Idx("walls", w) + ".points", i), limit);
    }
  }
  for (size_t d = 0; d < scene.defects.size(); ++d) {
    for (size_t i = 0; i < scene.defects[d].points.size(); ++i) {
      CheckCoordinates(scene.defects[d].points[i], Idx(Idx("defects", d) + ".points", i), limit);
    }
  }
  for (size_t i = 0; i < scene.obstacles.size(); ++i) {
    CheckCoordinates(scene.obstacles[i].min, Idx("obstacles", i) + ".min", limit);
    CheckCoordinates(scene.obstacles[i].max, Idx("obstacles", i) + ".max", limit);
  }
  if (scene.has_start) CheckCoordinates(scene.start, "start", limit);
  for (size_t i = 0; i < scene.landing_points.size(); ++i) {
    CheckCoordinates(scene.landing_points[i], Idx("landing_points", i), limit);
  }
}

// Throws unless 0 < wall_height <= the limit.
void CheckWallHeight(const Scene& scene, const SceneLimits& limits) {
  if (!(scene.wall_height > 0)) {
    throw SceneError("wall_height", fmt::format("must be positive, got {}", scene.wall_height));
  }
  if (scene.wall_height > limits.max_wall_height_m) {
    throw SceneError("wall_height", fmt::format("{:g} m exceeds the limit of {:g} m",
                                                scene.wall_height, limits.max_wall_height_m));
  }
}

// Throws when the points, the wall length or the obstacles exceed their limits.
void CheckSizes(const Scene& scene, const SceneLimits& limits) {
  double total_length = PolylineLength(scene.boundary, true);
  size_t total_points = scene.boundary.size();
  for (const Wall& wall : scene.walls) {
    total_points += wall.points.size();
    total_length += PolylineLength(wall.points, wall.closed);
  }
  for (const Crack& crack : scene.defects) total_points += crack.points.size();
  if (total_points > static_cast<size_t>(limits.max_points)) {
    throw SceneError(
        "walls", fmt::format("{} points exceed the limit of {}", total_points, limits.max_points));
  }
  if (total_length > limits.max_wall_length_m) {
    throw SceneError("walls", fmt::format("{:.0f} m of walls exceeds the limit of {:.0f} m",
                                          total_length, limits.max_wall_length_m));
  }
  if (scene.obstacles.size() > static_cast<size_t>(limits.max_obstacles)) {
    throw SceneError("obstacles", fmt::format("{} obstacles exceed the limit of {}",
                                              scene.obstacles.size(), limits.max_obstacles));
  }
  if (scene.landing_points.size() > static_cast<size_t>(limits.max_landing_points)) {
    throw SceneError("landing_points",
                     fmt::format("{} landing points exceed the limit of {}",
                                 scene.landing_points.size(), limits.max_landing_points));
  }
}

// Throws unless the boundary is a valid polygon within the extent limit.
void CheckBoundary(const Scene& scene, const SceneLimits& limits) {
  CheckPolygon(scene.boundary, "boundary");
  const auto [lo, hi] = Bounds(scene.boundary);
  const double extent = std::max(hi.x() - lo.x(), hi.y() - lo.y());
  if (extent > limits.max_extent_m) {
    throw SceneError("boundary", fmt::format("extent {:.1f} m exceeds the limit of {:.0f} m",
                                             extent, limits.max_extent_m));
  }
}

// Throws unless the wall at `path` is a valid closed polygon or open polyline whose points and
// segment midpoints lie inside the boundary.
void CheckWall(const Wall& wall, const std::string& path, const PolygonIndex& boundary) {
  if (wall.closed) {
    CheckPolygon(wall.points, path + ".points");
  } else {
    if (wall.thickness < 0) {
      throw SceneError(path + ".thickness", fmt::format("negative thickness {}", wall.thickness));
    }
    if (wall.points.size() < 2) {
      throw SceneError(path + ".points", fmt::format("an open wall needs at least 2 points, "
                                                     "got {}",
                                                     wall.points.size()));
    }
    const Polyline2 pts = DedupPoints(wall.points, false);
    if (pts.size() < 2) throw SceneError(path + ".points", "zero-length wall");
  }
  for (size_t i = 0; i < wall.points.size(); ++i) {
    if (OutsideBoundary(wall.points[i], boundary)) {
      throw SceneError(Idx(path + ".points", i), "outside the boundary");
    }
  }
  const int ne = EdgeCount(wall.points, wall.closed);
  for (int i = 0; i < ne; ++i) {
    const Vec2 mid = 0.5 * (wall.points[i] + wall.points[(i + 1) % wall.points.size()]);
    if (OutsideBoundary(mid, boundary)) {
      throw SceneError(Idx(path + ".points", i), "segment leaves the boundary");
    }
  }
}

// Throws for an obstacle whose min exceeds its max on an axis.
void CheckObstacles(const Scene& scene) {
  for (size_t i = 0; i < scene.obstacles.size(); ++i) {
    const Box& b = scene.obstacles[i];
    for (int k = 0; k < 3; ++k) {
      if (b.min[k] > b.max[k]) {
        throw SceneError(Idx("obstacles", i), fmt::format("min exceeds max in {} ({} > {})",
                                                          "xyz"[k], b.min[k], b.max[k]));
      }
    }
  }
}

// Throws unless the point p (the start, a landing point; JSON path `path`) is in free space
// and between floor and wall top.
void CheckFreePoint(const Scene& scene, const Solids& solids, const Vec3& p,
                    const std::string& path) {
  const Vec2 s = Xy(p);
  if (solids.InsideSolid(s)) {
    const int w = solids.WallContaining(s);
    throw SceneError(path, w >= 0 ? fmt::format("not in free space (inside walls[{}])", w)
                                  : std::string("not in free space (outside the boundary)"));
  }
  if (p.z() < 0 || p.z() > scene.wall_height) {
    throw SceneError(
        path, fmt::format("z = {} is outside [0, wall_height = {}]", p.z(), scene.wall_height));
  }
}

// Throws unless the start and every landing point are free points (CheckFreePoint).
void CheckStartAndLandings(const Scene& scene) {
  if (!scene.has_start && scene.landing_points.empty()) return;
  const Solids solids(scene);
  if (scene.has_start) CheckFreePoint(scene, solids, scene.start, "start");
  for (size_t i = 0; i < scene.landing_points.size(); ++i) {
    CheckFreePoint(scene, solids, scene.landing_points[i], Idx("landing_points", i));
  }
}

}  // namespace

void ValidateScene(const Scene& scene, const SceneLimits& limits) {
  CheckWallHeight(scene, limits);
  CheckAllCoordinates(scene, limits.max_abs_coord_m);
  // The size limits first: the checks below are not all linear in the number of points.
  CheckSizes(scene, limits);
  CheckBoundary(scene, limits);
  const PolygonIndex boundary(DedupPoints(scene.boundary, true));
  for (size_t w = 0; w < scene.walls.size(); ++w) {
    CheckWall(scene.walls[w], Idx("walls", w), boundary);
  }
  CheckObstacles(scene);
  CheckStartAndLandings(scene);
  ValidateDefects(scene, limits);
}

Vec3 DefaultStart(const Scene& scene) {
  const Solids solids(scene);
  const Polyline2& b = solids.boundary();  // counter-clockwise
  const double z = std::min(1.0, 0.5 * scene.wall_height);
  const Vec2 p0 = scene.boundary.front();
  // Inner bisector at the first corner: for a counter-clockwise polygon the interior is on
  // the left of each edge.
  size_t k = 0;
  for (size_t i = 0; i < b.size(); ++i) {
    if ((b[i] - p0).norm() < 1e-9) k = i;
  }
  const Vec2 e_next = (b[(k + 1) % b.size()] - b[k]).normalized();
  const Vec2 e_prev = (b[k] - b[(k + b.size() - 1) % b.size()]).normalized();
  Vec2 dir = Perp(e_next) + Perp(e_prev);
  dir = dir.norm() > 1e-9 ? dir.normalized() : Perp(e_next);
  Vec2 guess = p0 + std::sqrt(2.0) * dir;
  // Spiral outward on a 0.25 m lattice for the nearest point with 0.5 m of clearance.
  for (int r = 0; r < 400; ++r) {
    for (int dx = -r; dx <= r; ++dx) {
      for (int dy = -r; dy <= r; ++dy) {
        if (std::max(std::abs(dx), std::abs(dy)) != r) continue;
        const Vec2 q = guess + 0.25 * Vec2(dx, dy);
        if (!solids.InsideSolid(q) && solids.Clearance(q) >= 0.5) return {q.x(), q.y(), z};
      }
    }
  }
  return {guess.x(), guess.y(), z};
}

Vec3 StartOf(const Scene& scene) { return scene.has_start ? scene.start : DefaultStart(scene); }

std::pair<Vec2, Vec2> SceneBounds(const Scene& scene) { return Bounds(scene.boundary); }

}  // namespace asip
