// Mission simulator: hidden boxes on the path are avoided with zero collisions, viewpoints are
// reached, a viewpoint inside a hidden box is skipped with its reason, generated scenes fly.
#include "sim/mission.h"

#include <gtest/gtest.h>

#include <chrono>

#include "global/planner.h"
#include "sim/path_follow.h"
#include "testing/scenes.h"

namespace asip {
namespace {

// A w x h m room, 3 m high, taking off 1 m from the x = 0 wall, half-way along it.
Scene Room(double w, double h) {
  return test::WithStart(test::RectRoom(w, h), Vec3(1.0, h / 2, 1.0));
}

Plan StraightPlan(const Vec3& start, const std::vector<Viewpoint>& vps) {
  Plan plan;
  plan.method = "test";
  plan.path.push_back(start);
  for (const Viewpoint& v : vps) {
    plan.viewpoints.push_back(v);
    plan.path.push_back(v.p);
  }
  return plan;
}

using test::Vp;

TEST(PathFollower, ProjectsMonotonicallyAndComesToRest) {
  PathFollower f({Vec3(0, 0, 1), Vec3(4, 0, 1), Vec3(4, 3, 1)});
  EXPECT_DOUBLE_EQ(f.length(), 7.0);
  f.Advance(Vec3(2, 0.5, 1));
  EXPECT_NEAR(f.progress(), 2.0, 1e-9);
  EXPECT_NEAR(f.Remaining(Vec3(2, 0.5, 1)), 0.5 + 5.0, 1e-9);
  f.Advance(Vec3(1, 0, 1));  // behind: the projection does not go back
  EXPECT_NEAR(f.progress(), 2.0, 1e-9);
  const auto ref = f.Reference(20, 0.1);
  ASSERT_EQ(ref.size(), 21u);
  for (size_t k = 1; k < ref.size(); ++k) EXPECT_LE(ref[k].v.norm(), 0.9 + 1e-9);
  f.Advance(Vec3(4, 3, 1));  // 5 m ahead: only as far as the 2 m look-ahead
  EXPECT_NEAR(f.progress(), 4.0, 1e-9);
  f.Advance(Vec3(4, 3, 1));
  EXPECT_NEAR(f.progress(), 6.0, 1e-9);
  f.Advance(Vec3(4, 3, 1));
  EXPECT_NEAR(f.progress(), 7.0, 1e-9);
  EXPECT_NEAR(f.Reference(5, 0.1).back().v.norm(), 0.0, 1e-12);
}

TEST(PathFollower, SpeedCapSlowsTheReferenceUntilLifted) {
  PathFollower f({Vec3(0, 0, 1), Vec3(10, 0, 1)});
  f.set_speed_cap(0.3);
  auto ref = f.Reference(20, 0.1);
  for (const MpcState& s : ref) EXPECT_NEAR(s.v.norm(), 0.3, 1e-9);
  EXPECT_NEAR(ref.back().p.x(), 20 * 0.1 * 0.3, 1e-9);  // 2 s at the cap
  f.set_speed_cap(std::numeric_limits<double>::infinity());
  ref = f.Reference(20, 0.1);
  EXPECT_NEAR(ref.front().v.norm(), 0.9, 1e-9);  // v_ref again
}

TEST(Mission, HiddenBoxOnThePathIsAvoidedAndViewpointsReached) {
  Scene s = Room(12, 6);
  s.obstacles.push_back({Vec3(5.0, 2.4, 0.0), Vec3(6.0, 3.6, 2.0)});
  const Plan plan = StraightPlan(s.start, {Vp(0, Vec3(3, 3, 1), 0.0), Vp(1, Vec3(10, 3, 1), 1.0),
                                           Vp(2, Vec3(10, 1.5, 1), -1.5)});
  const SimResult r = RunMission(s, plan);
  EXPECT_TRUE(r.unreachable.empty()) << r.unreachable.front().reason;
  ASSERT_EQ(r.run.visits.size(), 3u);
  EXPECT_EQ(r.run.visits[1].viewpoint, 1);
  EXPECT_NEAR(r.run.visits[2].yaw, -1.5, 0.2);
  EXPECT_EQ(r.collisions, 0);
  EXPECT_GE(r.min_clearance_m, 0.3);
  EXPECT_FALSE(r.timed_out);
  // The trajectory went around the box, and obeys the speed limit.
  bool beside = false;
  for (const TrajectorySample& ts : r.run.trajectory) {
    EXPECT_LE(ts.v.norm(), 1.0 + 1e-6);
    if (ts.p.x() > 5.0 && ts.p.x() < 6.0) beside = true;
  }
  EXPECT_TRUE(beside);
  EXPECT_EQ(r.run.metrics["collisions"], 0);
  EXPECT_TRUE(r.run.metrics["unreachable_viewpoints"].empty());
}

TEST(Mission, ViewpointInsideHiddenBoxIsSkippedWithItsReason) {
  Scene s = Room(12, 6);
  s.obstacles.push_back({Vec3(5.0, 2.0, 0.0), Vec3(7.0, 4.0, 2.5)});
  const Plan plan = StraightPlan(s.start, {Vp(0, Vec3(6, 3, 1), 0.0), Vp(1, Vec3(10, 3, 1), 0.0)});
  SimOptions o;
  const SimResult r = RunMission(s, plan, o);
  ASSERT_EQ(r.unreachable.size(), 1u);
  EXPECT_EQ(r.unreachable[0].viewpoint, 0);
  EXPECT_NE(r.unreachable[0].reason.find("obstacle"), std::string::npos) << r.unreachable[0].reason;
  ASSERT_EQ(r.run.visits.size(), 1u);
  EXPECT_EQ(r.run.visits[0].viewpoint, 1);
  EXPECT_EQ(r.collisions, 0);
  EXPECT_GE(r.min_clearance_m, 0.3);
  const auto& list = r.run.metrics["unreachable_viewpoints"];
  ASSERT_EQ(list.size(), 1u);
  EXPECT_EQ(list[0]["id"], 0);
}

// The soak's one collision (config 1, seed 784954): over a hidden 1.3 m box at 2.2 m, facing
// away, then down to a viewpoint inside it. The LiDAR's lowest ring (-7 deg) and the level
// camera never see the box top under the UAV, which descended onto it.
TEST(Mission, DescentOntoAHiddenBoxTopIsStoppedByTheDownSensor) {
  Scene s = Room(12, 6);
  s.obstacles.push_back({Vec3(5.0, 2.0, 0.0), Vec3(7.0, 4.0, 1.3)});
  s.start.z() = 2.2;  // from 0.9 m above, the -7 deg ring meets the top only 7.3 m away
  const Plan plan =
      StraightPlan(s.start, {Vp(0, Vec3(6, 3, 2.2), -1.5708), Vp(1, Vec3(6, 3.5, 0.8), -1.5708),
                             Vp(2, Vec3(9, 3, 1.0), 0.0)});
  SimOptions blind;  // the stop-mode descent onto the box
  blind.control.execution = ExecutionMode::kStop;
  blind.sensors.down_hz = 0;
  const SimResult without = RunMission(s, plan, blind);
  EXPECT_GT(without.collisions, 0) << "the scene no longer tests the blind spot";
  SimOptions stop;
  stop.control.execution = ExecutionMode::kStop;
  const SimResult r = RunMission(s, plan, stop);
  EXPECT_EQ(r.collisions, 0);
  EXPECT_GE(r.min_clearance_m, 0.3);
  ASSERT_EQ(r.unreachable.size(), 1u);
  EXPECT_EQ(r.unreachable[0].viewpoint, 1);
  EXPECT_NE(r.unreachable[0].reason.find("inside an obstacle"), std::string::npos)
      << r.unreachable[0].reason;
  // The other two visited, with the replacements repair planned (each visited or skipped).
  EXPECT_EQ(r.run.visits.size() + r.unreachable.size(), 3u + r.replacements.size());
  SimOptions fly;
  fly.control.execution = ExecutionMode::kClusters;
  const SimResult clusters = RunMission(s, plan, fly);  // cluster flight keeps off the box too
  EXPECT_EQ(clusters.collisions, 0);
  EXPECT_GE(clusters.min_clearance_m, 0.3);
  EXPECT_EQ(clusters.run.visits.size() + clusters.unreachable.size(),
            3u + clusters.replacements.size());
}

// A hidden box across the whole room: the viewpoints behind it are closed off on the live
// map once the sensors have seen its face, and say so.
TEST(Mission, ViewpointsBehindAHiddenWallAreReportedClosedOff) {
  Scene s = Room(12, 6);
  s.obstacles.push_back({Vec3(5.0, 0.0, 0.0), Vec3(6.0, 6.0, 3.0)});
  const Plan plan = StraightPlan(s.start, {Vp(0, Vec3(3, 3, 1), 0.0), Vp(1, Vec3(9, 3, 1), 0.0)});
  const SimResult r = RunMission(s, plan);
  EXPECT_EQ(r.collisions, 0);
  ASSERT_EQ(r.unreachable.size(), 1u);
  EXPECT_EQ(r.unreachable[0].viewpoint, 1);
  EXPECT_NE(r.unreachable[0].reason.find("no path on the live map"), std::string::npos)
      << r.unreachable[0].reason;
}

TEST(Mission, GeneratedSceneWithObstaclesFliesWithoutCollisions) {
  const Scene s = test::GeneratedScene(1, 3, 3);
  const Plan plan = PlanScene(s, "asip", GlobalPlanOptions{});
  const SimResult r = RunMission(s, plan);
  EXPECT_EQ(r.collisions, 0);
  EXPECT_GE(r.min_clearance_m, 0.3);
  EXPECT_FALSE(r.timed_out);
  const size_t n = plan.viewpoints.size();
  EXPECT_EQ(r.run.visits.size() + r.unreachable.size(), n + r.replacements.size());
  EXPECT_GE(r.run.visits.size(), n * 9 / 10);
  for (const Unreachable& u : r.unreachable) {
    EXPECT_NE(u.reason.find("obstacle"), std::string::npos) << u.viewpoint << ": " << u.reason;
  }
}

// Cluster flight: the viewpoints of a zigzag are visited in passing (within the visit
// tolerances), near the cruise speed between the first and the last.
TEST(Mission, ClustersFlyThroughViewpointsWithoutStopping) {
  const Scene s = Room(12, 6);
  const Plan plan =
      StraightPlan(s.start, {Vp(0, Vec3(3, 3, 1), 0.0), Vp(1, Vec3(5, 2.2, 1), 0.0),
                             Vp(2, Vec3(7, 3.5, 1), 0.3), Vp(3, Vec3(9, 2.5, 1), 0.0)});
  SimOptions stop;
  stop.control.execution = ExecutionMode::kStop;
  const SimResult rs = RunMission(s, plan, stop);
  SimOptions clusters;
  clusters.control.execution = ExecutionMode::kClusters;
  const SimResult rc = RunMission(s, plan, clusters);
  ASSERT_EQ(rs.run.visits.size(), 4u);
  ASSERT_EQ(rc.run.visits.size(), 4u);
  EXPECT_EQ(rc.handovers, 0);
  EXPECT_EQ(rc.collisions, 0);
  const ClusterFlightOptions& k = SimOptions{}.control.clusters;
  for (const Visit& v : rc.run.visits) {
    EXPECT_LE(std::abs(WrapAngle(v.yaw - plan.viewpoints[v.viewpoint].yaw)),
              k.visit_yaw_tolerance_deg * M_PI / 180 + 1e-9);
  }
  // No stop between the first and the last visit (the trajectory ends at rest at the last
  // viewpoint, passed at about 0.6 m/s), and never above v_max.
  for (const TrajectorySample& ts : rc.run.trajectory) {
    if (ts.t > rc.run.visits.front().t && ts.t < rc.run.visits.back().t) {
      EXPECT_GT(ts.v.norm(), 0.5) << ts.t;
    }
    EXPECT_LE(ts.v.norm(), 1.0) << ts.t;
  }
  EXPECT_EQ(rc.run.settings["sim"]["execution"], "clusters");
  EXPECT_EQ(rs.run.settings["sim"]["execution"], "stop");
}

TEST(Mission, BadOptionsThrow) {
  SimOptions o;
  o.control.physics_hz = 0;
  EXPECT_THROW(RunMission(Room(5, 5), Plan{}, o), std::invalid_argument);
  SimOptions down;
  down.sensors.down_fov_deg = 180;
  EXPECT_THROW(RunMission(Room(5, 5), Plan{}, down), std::invalid_argument);
}

}  // namespace
}  // namespace asip
