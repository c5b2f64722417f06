// The reference map and the truth of one inspection task (file format asip-scene/1): the
// outer boundary, interior walls and footprints extruded to wall_height, hidden obstacles.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "geometry/types.h"

namespace asip {

/// An interior structure of the reference map.
struct Wall {
  Polyline2 points;        ///< centreline (open) or outline (closed), m
  bool closed = false;     ///< true: solid footprint (column, block); false: wall of thickness
  double thickness = 0.2;  ///< m, open walls only
  std::string kind;        ///< optional label (generator: line, L, T, cross, arc, circle)
};

/// An axis-aligned box present in the real world but not in the reference map.
struct Box {
  Vec3 min = Vec3::Zero();  ///< m
  Vec3 max = Vec3::Zero();  ///< m
};

/// Documented limits beyond which a scene is refused rather than risking memory or time.
struct SceneLimits {
  double max_extent_m = 1000.0;        ///< largest side of the boundary's bounding box, m
  double max_wall_length_m = 20000.0;  ///< total length of boundary and wall polylines, m
  int max_points = 1000000;            ///< total polyline points
  int max_obstacles = 100000;          ///< obstacle boxes
  int max_defects = 100000;            ///< cracks in `defects`
  int max_landing_points = 64;         ///< `landing_points` (the sortie split is quadratic in them)
  double max_wall_height_m = 100.0;    ///< m, wall_height (target cells grow with it)
  double max_abs_coord_m = 1e6;        ///< largest |coordinate| of any point, box or start, m
                                       ///< (beyond it doubles keep no millimetres)
};

/// A crack on a target face: a polyline in world metres whose points all lie within
/// kDefectFaceTolerance of one target face (the face is derived from the points, not stored).
/// A branch is a crack of its own that starts on another.
struct Crack {
  std::vector<Vec3> points;  ///< m, world frame, at least 2
  double width_mm = 1.0;     ///< opening width, mm, in (0, 100]
};

/// Largest distance of a crack's point from its face, m.
inline constexpr double kDefectFaceTolerance = 0.01;

struct Scene {
  double wall_height = 3.0;  ///< m, every wall and the boundary
  Polyline2 boundary;        ///< closed outer wall; only its inner face is a target
  std::vector<Wall> walls;
  std::vector<Box> obstacles;  ///< the truth: never read by the global planner
  Vec3 start = Vec3::Zero();   ///< take-off position, m
  bool has_start = false;      ///< false: DefaultStart() is used
  std::vector<Crack> defects;  ///< the truth of the inspection product: never read by planners
  /// Where a sortie may land for a battery swap besides the take-off point, m.
  std::vector<Vec3> landing_points;
};

/// A semantic error in a scene, with the JSON path of the offending element
/// (e.g. "walls[3].points[1]") and what is wrong with it.
class SceneError : public std::runtime_error {
 public:
  SceneError(std::string path, const std::string& what)
      : std::runtime_error(what), path_(std::move(path)) {}
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

/// Checks everything the SPEC requires of a scene beyond syntax: polygons with at least three
/// distinct points and non-zero area, no zero-length wall segment, a simple boundary, walls
/// inside the boundary, positive height, non-negative thickness, boxes with min <= max, start
/// in free space, cracks lying on a target face (world/defects.h), and the size limits. Throws
/// SceneError naming the first problem.
void ValidateScene(const Scene& scene, const SceneLimits& limits = {});

/// The default take-off: 1 m in from the boundary's first corner along its inner bisector, at
/// half the wall height (or the first free point found near it).
Vec3 DefaultStart(const Scene& scene);

/// The start actually used: scene.start when given, else DefaultStart().
Vec3 StartOf(const Scene& scene);

/// Axis-aligned bounds of the boundary.
std::pair<Vec2, Vec2> SceneBounds(const Scene& scene);

}  // namespace asip
