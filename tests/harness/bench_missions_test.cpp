// The mission harness: the mission list is fixed by the options alone, and the figures of a
// mission do not depend on the number of threads that flew it.
#include "harness/bench_missions.h"

#include <gtest/gtest.h>

#include <set>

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
