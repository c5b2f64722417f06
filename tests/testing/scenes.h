// Scenes for tests: small hand-made rooms (rectangles, walls, blocks, a take-off), the
// generator's benchmark scenes, and viewpoints for hand-made plans.
#pragma once

#include <cmath>
#include <cstdint>
#include <string>
#include <utility>

#include "world/generator.h"
#include "world/plan.h"
#include "world/scene.h"

namespace asip::test {

/// A viewpoint of a hand-made plan: id, position (m) and yaw (rad); no segment or cluster.
inline Viewpoint Vp(int id, const Vec3& p, double yaw = 0.0) {
  Viewpoint v;
  v.id = id;
  v.p = p;
  v.yaw = yaw;
  return v;
}

/// The `width_m` x `depth_m` rectangle with a corner at the origin, counter-clockwise from it:
/// (0, 0), (width_m, 0), (width_m, depth_m), (0, depth_m).
inline Polyline2 Rectangle(double width_m, double depth_m) {
  return {Vec2(0, 0), Vec2(width_m, 0), Vec2(width_m, depth_m), Vec2(0, depth_m)};
}

/// A room bounded by Rectangle(width_m, depth_m), its walls `height_m` high, with no interior
/// walls, no obstacles and the default take-off.
inline Scene RectRoom(double width_m, double depth_m, double height_m = 3.0) {
  Scene s;
  s.wall_height = height_m;
  s.boundary = Rectangle(width_m, depth_m);
  return s;
}

/// `scene` taking off at `start` (m).
inline Scene WithStart(Scene scene, const Vec3& start) {
  scene.start = start;
  scene.has_start = true;
  return scene;
}

/// An open wall along `points`, 0.2 m thick.
inline Wall OpenWall(Polyline2 points, std::string kind = "") {
  return Wall{std::move(points), false, 0.2, std::move(kind)};
}

/// A closed axis-aligned block from corner `lo` to corner `hi`, its outline counter-clockwise
/// from `lo`.
inline Wall BlockWall(const Vec2& lo, const Vec2& hi, std::string kind = "") {
  return Wall{{lo, Vec2(hi.x(), lo.y()), hi, Vec2(lo.x(), hi.y())}, true, 0.2, std::move(kind)};
}

/// The benchmark scene of `config` (1..5) and `seed` with `obstacles` hidden boxes, every other
/// generator option at its default.
inline Scene GeneratedScene(int config, uint64_t seed, int obstacles = 0) {
  GeneratorOptions g;
  g.config = config;
  g.seed = seed;
  g.obstacles = obstacles;
  return GenerateScene(g);
}

/// A 6 m x 4 m room 2 m high with a 1 m square block from (3, 1.5) to (4, 2.5): the figures'
/// room.
inline Scene BlockRoom() {
  Scene s = RectRoom(6, 4, 2.0);
  s.walls.push_back(BlockWall(Vec2(3, 1.5), Vec2(4, 2.5)));
  return s;
}

/// A 12 m x 6 m room, 3 m high, taking off at (1, 3, 1): the missions' room.
inline Scene RoundRoom() { return WithStart(RectRoom(12, 6), Vec3(1.0, 3.0, 1.0)); }

/// Eight viewpoints round RoundRoom, 1 m high, facing its walls, flown from `start` along
/// straight legs: ids 0..7.
inline Plan RoundPlan(const Vec3& start) {
  Plan plan;
  plan.method = "test";
  const double down = -M_PI / 2, up = M_PI / 2;
  plan.viewpoints = {Vp(0, Vec3(3, 1.5, 1), down), Vp(1, Vec3(5, 1.5, 1), down),
                     Vp(2, Vec3(7, 1.5, 1), down), Vp(3, Vec3(9, 1.5, 1), down),
                     Vp(4, Vec3(10.5, 3, 1), 0.0), Vp(5, Vec3(9, 4.5, 1), up),
                     Vp(6, Vec3(6, 4.5, 1), up),   Vp(7, Vec3(3, 4.5, 1), up)};
  plan.path.push_back(start);
  for (const Viewpoint& v : plan.viewpoints) plan.path.push_back(v.p);
  return plan;
}

}  // namespace asip::test
