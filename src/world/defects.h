// Cracks on the target faces (Scene::defects): which face a crack lies on, its length, and
// the checks the scene validation applies to them.
#pragma once

#include <vector>

#include "world/scene.h"
#include "world/target_surface.h"

namespace asip {

/// Distance from q to the face rectangle (segment a -> b extruded from z = 0 to wall_height), m.
double FaceDistance(const Face& face, double wall_height, const Vec3& q);

/// The face a crack lies on: the one whose largest distance to the crack's points is smallest.
/// *max_distance (optional) receives that distance (m); -1 when there are no faces.
int CrackFace(const std::vector<Face>& faces, double wall_height, const Crack& crack,
              double* max_distance = nullptr);

/// Length of a crack's polyline, m.
double CrackLength(const Crack& crack);

/// Position along the face (m from face.a) and height of a point: the face's 2D frame.
Vec2 FaceCoordinates(const Face& face, const Vec3& q);
/// The world point of face coordinates (s along the face from a, z up), on the face plane.
Vec3 FacePoint(const Face& face, const Vec2& sz);

/// Throws SceneError naming the first bad crack: fewer than 2 points, a width outside
/// (0, 100] mm, too many cracks or points, or a point farther than kDefectFaceTolerance from
/// the face the others lie on ("defects[2].points[1]: 0.034 m from target face 5, ...").
void ValidateDefects(const Scene& scene, const SceneLimits& limits);

}  // namespace asip
