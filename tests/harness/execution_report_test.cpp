// The side-by-side comparison of execution modes: the mission list pairs every scene with each
// mode, and the table's ratios and coverage drop are those of hand-made samples; so are the
// mission table's abort-and-resume figures.
#include "harness/execution_report.h"

#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "harness/mission_report.h"

namespace asip {
namespace {

TEST(MissionList, EveryScenePairedWithEachMode) {
  MissionBenchOptions o;
  o.configs = {3};
  o.instances = 2;
  o.executions = {ExecutionMode::kStop, ExecutionMode::kClusters};
  const std::vector<MissionSample> list = PlanMissionList(o);
  ASSERT_EQ(list.size(), 4u);
  EXPECT_EQ(list[0].scene_seed, list[1].scene_seed);
  EXPECT_EQ(list[0].execution, ExecutionMode::kStop);
  EXPECT_EQ(list[1].execution, ExecutionMode::kClusters);
  EXPECT_EQ(list[2].scene_seed, o.seed + 1);
  EXPECT_EQ(list[3].index, 3);
}

MissionSample Sample(uint64_t seed, ExecutionMode mode, double duration, double coverage) {
  MissionSample s;
  s.config = 2;
  s.scene_seed = seed;
  s.execution = mode;
  s.duration_s = duration;
  s.length_m = 0.5 * duration;  // 0.5 m/s
  s.limit_s = 50.0;
  s.coverage = coverage;
  s.min_clearance_m = 0.4;
  s.wall_time_s = 10.0;
  s.sim_time_s = duration;
  return s;
}

TEST(ExecutionComparison, RatiosAndCoverageDropByHand) {
  MissionBenchReport r;
  r.samples = {
      Sample(1, ExecutionMode::kStop, 100, 0.99), Sample(1, ExecutionMode::kClusters, 70, 0.985),
      Sample(2, ExecutionMode::kStop, 200, 0.98), Sample(2, ExecutionMode::kClusters, 180, 0.981)};
  r.samples[1].replan_times_s = {0.010, 0.030};
  r.samples[3].replan_times_s = {0.020};
  std::ostringstream out;
  PrintExecutionComparison(r, out);
  const std::string text = out.str();
  // Ratios 0.7 and 0.9: mean 0.8, population std 0.1; coverage drop 0.5 points on seed 1.
  EXPECT_NE(text.find("config 2: duration clusters / stop = 0.800 +- 0.100 (max 0.900) over 2 "
                      "scenes, largest coverage drop 0.50 points"),
            std::string::npos)
      << text;
  // Nearest rank: the 95th percentile of three is the largest.
  EXPECT_NE(text.find("plans made in motion: 3, median computation time 20.0 ms, 95th "
                      "percentile 30.0 ms"),
            std::string::npos)
      << text;
  // The clusters row: mean duration 125 s, speed 0.5 m/s, 2.5 x the 50 s limit.
  EXPECT_NE(text.find("clusters        2     125.00     0.50    0.50     2.50"), std::string::npos)
      << text;
  EXPECT_NE(text.find(" 0.400 "), std::string::npos) << text;  // the least clearance, to the mm
}

TEST(MissionBenchTable, AbortAndResumeFiguresByHand) {
  MissionBenchReport r;
  r.samples = {Sample(1, ExecutionMode::kClusters, 100, 0.99),
               Sample(2, ExecutionMode::kClusters, 100, 0.98),
               Sample(3, ExecutionMode::kClusters, 100, 0.97)};
  r.samples[0].abort_at_s = 30, r.samples[0].aborted_coverage = 0.4;
  r.samples[0].resumed_coverage = 0.992;  // +0.2 points
  r.samples[1].abort_at_s = 60, r.samples[1].aborted_coverage = 0.6;
  r.samples[1].resumed_coverage = 0.976;  // -0.4 points
  // Sample 3 was not aborted: it does not count.
  std::ostringstream out;
  PrintMissionBenchTable(r, out);
  EXPECT_NE(out.str().find("abort and resume: 2 missions, aborted coverage 50.00 % (mean), "
                           "resumed minus whole -0.100 points (mean), at most 0.400 points "
                           "apart, 0 collisions\n"),
            std::string::npos)
      << out.str();
  const nlohmann::ordered_json j = MissionBenchToJson(r, MissionBenchOptions{});
  EXPECT_EQ(j["abort_resume"]["missions"], 2);
  EXPECT_NEAR(j["abort_resume"]["max_abs_diff_points"].get<double>(), 0.4, 1e-9);
  EXPECT_EQ(j["per_mission"][1]["abort_resume"]["abort_at_s"], 60.0);
  EXPECT_FALSE(j["per_mission"][2].contains("abort_resume"));
}

}  // namespace
}  // namespace asip
