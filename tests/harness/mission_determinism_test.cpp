// Determinism: plans and runs made by the mission harness serialise to the same bytes
// whether its missions are flown by one thread or by several.
#include <gtest/gtest.h>

#include "formats/plan_json.h"
#include "harness/bench_missions.h"

namespace asip {
namespace {

TEST(Determinism, HarnessRunsAreByteIdenticalAcrossThreadCounts) {
  MissionBenchOptions o;
  o.missions = 3;
  o.configs = {2, 4};
  o.seed = 11;
  o.window_viewpoints = 3;
  o.max_obstacles = 4;
  o.keep_runs = true;
  const MissionBenchReport one = RunMissionBench(o);
  o.threads = 3;
  const MissionBenchReport three = RunMissionBench(o);
  ASSERT_EQ(one.samples.size(), 3u);
  ASSERT_EQ(three.samples.size(), 3u);
  for (size_t i = 0; i < 3; ++i) {
    ASSERT_TRUE(one.samples[i].run.has_value());
    ASSERT_TRUE(three.samples[i].run.has_value());
    const std::string a = RunToJson(*one.samples[i].run).dump(1);
    const std::string b = RunToJson(*three.samples[i].run).dump(1);
    EXPECT_GT(a.size(), 1000u);
    EXPECT_EQ(a, b) << "mission " << i;
    EXPECT_EQ(one.samples[i].run->settings.value("timing", ""), "omitted");
  }
}

}  // namespace
}  // namespace asip
