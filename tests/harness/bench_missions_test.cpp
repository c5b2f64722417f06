// The mission harness: the mission list is fixed by the options alone, and the figures of a
// mission do not depend on the number of threads that flew it.
#include "harness/bench_missions.h"

#include <gtest/gtest.h>

#include <map>
#include <set>
#include <string>

#include "harness/soak_faults.h"

namespace asip {
namespace {

TEST(MissionList, GridIsConfigsTimesInstances) {
  MissionBenchOptions o;
  o.configs = {2, 4};
  o.instances = 3;
  o.seed = 10;
  o.obstacles = 4;
  const std::vector<MissionSample> list = PlanMissionList(o);
  ASSERT_EQ(list.size(), 6u);
  EXPECT_EQ(list[0].config, 2);
  EXPECT_EQ(list[0].scene_seed, 10u);
  EXPECT_EQ(list[2].scene_seed, 12u);
  EXPECT_EQ(list[3].config, 4);
  EXPECT_EQ(list[5].obstacles, 4);
  for (size_t i = 0; i < list.size(); ++i) EXPECT_EQ(list[i].index, static_cast<int>(i));
}

TEST(MissionList, SoakDrawsAreReproducibleAndInRange) {
  MissionBenchOptions o;
  o.missions = 200;
  o.configs = {1, 3, 5};
  o.max_obstacles = 6;
  o.seed = 42;
  const std::vector<MissionSample> a = PlanMissionList(o), b = PlanMissionList(o);
  ASSERT_EQ(a.size(), 200u);
  int noisy = 0;
  std::set<int> configs;
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].config, b[i].config);
    EXPECT_EQ(a[i].scene_seed, b[i].scene_seed);
    EXPECT_EQ(a[i].obstacles, b[i].obstacles);
    EXPECT_GE(a[i].obstacles, 0);
    EXPECT_LE(a[i].obstacles, 6);
    configs.insert(a[i].config);
    noisy += a[i].noise_std_m > 0;
  }
  EXPECT_EQ(configs, (std::set<int>{1, 3, 5}));
  EXPECT_GT(noisy, 60);  // about half of 200
  EXPECT_LT(noisy, 140);
  o.seed = 43;
  EXPECT_NE(PlanMissionList(o)[0].scene_seed, a[0].scene_seed);
}

// With faults, the missions are those without (their own stream), each with a reproducible
// draw near its probabilities.
TEST(MissionList, SoakFaultDrawsLeaveTheMissionsAlone) {
  MissionBenchOptions o;
  o.missions = 400;
  o.seed = 7;
  const std::vector<MissionSample> plain = PlanMissionList(o);
  o.faults = true;
  const std::vector<MissionSample> a = PlanMissionList(o), b = PlanMissionList(o);
  std::map<std::string, int> drawn;
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].scene_seed, plain[i].scene_seed);
    EXPECT_EQ(a[i].obstacles, plain[i].obstacles);
    EXPECT_EQ(a[i].noise_std_m, plain[i].noise_std_m);
    EXPECT_EQ(a[i].first_viewpoint, plain[i].first_viewpoint);
    EXPECT_EQ(a[i].fault_names, b[i].fault_names);
    EXPECT_EQ(FaultOptionsToJson(a[i].faults), FaultOptionsToJson(b[i].faults));
    EXPECT_TRUE(plain[i].fault_names.empty());
    EXPECT_EQ(a[i].faults.estimate.position_noise_m, 0.01);  // always on
    for (const std::string& n : a[i].fault_names) ++drawn[n];
    if (a[i].faults.lidar_dropout_s > 0) {
      EXPECT_GE(a[i].faults.lidar_dropout_at_s, 5.0);
      EXPECT_LE(a[i].faults.lidar_dropout_s, 3.0);
    }
  }
  // Probabilities 0.5, 0.3, 0.3, 0.3 of 400: within about 4 standard deviations.
  EXPECT_NEAR(drawn["drift"], 200, 40);
  EXPECT_NEAR(drawn["lidar_dropout"], 120, 37);
  EXPECT_NEAR(drawn["wind"], 120, 37);
  EXPECT_NEAR(drawn["person"], 120, 37);
  EXPECT_GT(drawn["odom_loss_landing"], 0);
  EXPECT_LT(drawn["odom_loss_landing"], 30);
}

TEST(SoakFaults, PersonWalksBetweenTwoViewpointsOfTheWindow) {
  Plan plan;
  for (int k = 0; k < 10; ++k) {
    Viewpoint v;
    v.id = k;
    v.p = Vec3(k, 2 * k, 1.5);
    plan.viewpoints.push_back(v);
  }
  SoakFaultDraw d;
  d.person_from = 0.05;  // the window's first of 4 viewpoints (3..6)
  d.person_to = 0.99;    // its last
  d.faults.person_speed_m_s = 1.0;
  PlacePerson(plan, 3, 4, &d);
  ASSERT_EQ(d.faults.person_path.size(), 2u);
  EXPECT_EQ(d.faults.person_path[0], Vec2(3, 6));
  EXPECT_EQ(d.faults.person_path[1], Vec2(6, 12));
  SoakFaultDraw none;
  none.faults.person_speed_m_s = 1.0;
  PlacePerson(plan, 3, 4, &none);  // no fractions drawn: no person
  EXPECT_EQ(none.faults.person_speed_m_s, 0.0);
  EXPECT_EQ(SoakOutcome(false, false, ""), "completed");
  EXPECT_EQ(SoakOutcome(false, true, ""), "timed out");
  EXPECT_EQ(SoakOutcome(false, false, "odometry lost"), "landed");
  EXPECT_EQ(SoakOutcome(true, false, ""), "crashed");
}

TEST(MissionList, RejectsBadCounts) {
  MissionBenchOptions o;
  o.configs = {};
  EXPECT_THROW(PlanMissionList(o), std::invalid_argument);
  o = {};
  o.threads = 0;
  EXPECT_THROW(RunMissionBench(o), std::invalid_argument);
}

// Two short soak missions flown by one thread and by two give the same figures.
TEST(MissionBench, ThreadCountDoesNotChangeResults) {
  MissionBenchOptions o;
  o.missions = 2;
  o.configs = {1};
  o.seed = 5;
  o.window_viewpoints = 3;
  o.max_obstacles = 3;
  const MissionBenchReport one = RunMissionBench(o);
  o.threads = 2;
  int calls = 0;
  const MissionBenchReport two = RunMissionBench(o, [&](int done, int total, const MissionSample&) {
    ++calls;
    EXPECT_LE(done, total);
  });
  EXPECT_EQ(calls, 2);
  ASSERT_EQ(one.samples.size(), 2u);
  for (size_t i = 0; i < 2; ++i) {
    const MissionSample &a = one.samples[i], &b = two.samples[i];
    EXPECT_FALSE(a.crashed) << a.error;
    EXPECT_EQ(a.viewpoints_flown, 3);
    EXPECT_EQ(a.visited + a.unreachable, 3);
    EXPECT_EQ(a.first_viewpoint, b.first_viewpoint);
    EXPECT_EQ(a.visited, b.visited);
    EXPECT_DOUBLE_EQ(a.coverage, b.coverage);
    EXPECT_DOUBLE_EQ(a.length_m, b.length_m);
    EXPECT_DOUBLE_EQ(a.min_clearance_m, b.min_clearance_m);
    EXPECT_EQ(a.collisions, 0);
  }
  EXPECT_EQ(one.unaccounted, 0);
  EXPECT_EQ(one.crashes, 0);
}

}  // namespace
}  // namespace asip
