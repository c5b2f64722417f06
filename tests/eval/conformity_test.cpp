// The evaluator's checks of foreign files, one hole each: a one-point path, a path that skips
// a viewpoint or passes them out of order, a segment through a wall between free vertices, a
// trajectory that teleports, accelerates beyond the limit or crosses a box between samples.
#include "eval/conformity.h"

#include <gtest/gtest.h>

#include "eval/evaluate.h"
#include "testing/scenes.h"

namespace asip {
namespace {

// A 10 x 6 m room with the start at (1, 3, 1) and a wall from (5, 0) to (5, 4).
Scene Room() {
  Scene s = test::WithStart(test::RectRoom(10, 6), Vec3(1, 3, 1));
  s.walls.push_back(test::OpenWall({Vec2(5, 0), Vec2(5, 4)}));
  return s;
}

using test::Vp;

std::vector<std::string> Kinds(const std::vector<Violation>& v) {
  std::vector<std::string> k;
  for (const Violation& x : v) k.push_back(x.kind);
  return k;
}

using Kindlist = std::vector<std::string>;

TEST(Conformity, HonestPlanPasses) {
  Plan plan;
  plan.viewpoints = {Vp(0, Vec3(3, 3, 1)), Vp(1, Vec3(3, 5, 1))};
  plan.path = {Vec3(1, 3, 1), Vec3(3, 3, 1), Vec3(3, 5, 1)};
  EXPECT_TRUE(CheckPlan(Room(), plan, UavLimits{}).empty());
}

TEST(Conformity, OnePointPathIsCaught) {
  Plan plan;
  plan.viewpoints = {Vp(0, Vec3(3, 3, 1)), Vp(1, Vec3(3, 5, 1))};
  plan.path = {Vec3(3, 3, 1)};  // length 0, away from the start, never reaches viewpoint 1
  const auto v = CheckPlan(Room(), plan, UavLimits{});
  EXPECT_EQ(Kinds(v), (Kindlist{"path_start", "viewpoint_not_passed"}));
  EXPECT_EQ(v[0].detail,
            "the path starts at (3.00, 3.00, 1.00), 2.00 m from the scene's start (1.00, 3.00, "
            "1.00) (at most 0.1 m)");
  EXPECT_EQ(v[1].detail,
            "viewpoints[1] (id 1) at (3.00, 5.00, 1.00): the path does not pass within 0.05 m of "
            "it after viewpoints[0]");
}

TEST(Conformity, ViewpointsOutOfOrderAreCaught) {
  Plan plan;
  plan.viewpoints = {Vp(0, Vec3(3, 5, 1)), Vp(1, Vec3(3, 3, 1))};
  plan.path = {Vec3(1, 3, 1), Vec3(3, 3, 1), Vec3(3, 5, 1)};  // passes 1 before 0
  EXPECT_EQ(Kinds(CheckPlan(Room(), plan, UavLimits{})), (Kindlist{"viewpoint_not_passed"}));
  // A viewpoint on a segment (not a vertex) is passed.
  plan.viewpoints = {Vp(0, Vec3(2, 3.03, 1)), Vp(1, Vec3(3, 4, 1))};
  EXPECT_TRUE(CheckPlan(Room(), plan, UavLimits{}).empty());
}

TEST(Conformity, SegmentThroughAWallBetweenFreeVerticesIsCaught) {
  Plan plan;
  plan.viewpoints = {Vp(0, Vec3(7, 2, 1))};
  plan.path = {Vec3(1, 3, 1), Vec3(3, 2, 1), Vec3(7, 2, 1)};  // (3,2) -> (7,2) crosses x = 5
  const auto v = CheckPlan(Room(), plan, UavLimits{});
  ASSERT_EQ(Kinds(v), (Kindlist{"path_collision"}));
  EXPECT_NE(v[0].detail.find("path segment 1"), std::string::npos) << v[0].detail;
}

Run Straight(const std::vector<Vec3>& ps, double dt) {
  Run run;
  for (size_t k = 0; k < ps.size(); ++k) run.trajectory.push_back({k * dt, ps[k], Vec3::Zero(), 0});
  return run;
}

TEST(Conformity, TeleportAndAccelerationAreCaught) {
  const Scene s = Room();
  // 0.1 m per 0.1 s (1 m/s): feasible, no violation.
  EXPECT_TRUE(
      CheckRun(s, Straight({Vec3(1, 3, 1), Vec3(1.1, 3, 1), Vec3(1.2, 3, 1)}, 0.1), {}).empty());
  // 1 m in 0.1 s: a teleport (over 1.5 x 1 m/s x 0.1 s), and the jump's acceleration.
  const auto v = CheckRun(s, Straight({Vec3(1, 3, 1), Vec3(1.1, 3, 1), Vec3(2.1, 3, 1)}, 0.1), {});
  EXPECT_EQ(Kinds(v), (Kindlist{"teleport", "acceleration"}));
  EXPECT_EQ(v[0].detail,
            "trajectory[1] -> [2]: 1.000 m in 0.1 s, more than 1.5 x v_max x dt = 0.150 m");
  // 0.1 m/s, then 1.4 m/s (within the step bound): (1.4 - 0.1) / 0.1 = 13 m/s^2.
  const auto a =
      CheckRun(s, Straight({Vec3(1, 3, 1), Vec3(1.01, 3, 1), Vec3(1.15, 3, 1)}, 0.1), {});
  EXPECT_EQ(Kinds(a), (Kindlist{"acceleration"}));
}

TEST(Conformity, TrajectoryThroughABoxBetweenSamplesIsCaught) {
  Scene s = Room();
  s.obstacles.push_back({Vec3(2.0, 2.9, 0.0), Vec3(2.05, 3.1, 2.0)});  // a 5 cm board
  // With a radius of 0.01 m the samples at x = 1.86, 1.96 and 2.07 all keep it; the segment
  // from 1.96 to 2.07 passes through the board.
  UavLimits tiny;
  tiny.radius_m = 0.01;
  asip::Run run = Straight({Vec3(1.86, 3, 1), Vec3(1.96, 3, 1), Vec3(2.06, 3, 1)}, 0.1);
  run.trajectory[2].p = Vec3(2.07, 3, 1);
  const auto v = CheckRun(s, run, tiny);
  ASSERT_EQ(Kinds(v), (Kindlist{"trajectory_collision"}));
  EXPECT_NE(v[0].detail.find("trajectory[1] -> [2]"), std::string::npos) << v[0].detail;
  // The evaluator lists it.
  EvalOptions o;
  o.uav = tiny;
  EXPECT_EQ(EvaluateRun(s, run, o).violations.size(), 1u);
}

}  // namespace
}  // namespace asip
