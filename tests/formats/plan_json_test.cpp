// Plan and run files: a round trip through the writer and the reader, and the error of a
// file of the other kind.
#include "formats/plan_json.h"

#include <gtest/gtest.h>

#include "common/error.h"
#include "formats/json_util.h"
#include "testing/errors.h"
#include "testing/files.h"

namespace asip {
namespace {

Plan TwoViewpoints() {
  Plan plan;
  plan.method = "asip";
  plan.viewpoints = {{0, 0, 0, Vec3(1, 2, 1), 0.5, 0.0}, {1, 0, 0, Vec3(3, 2, 1), -0.25, 0.0}};
  plan.clusters = {{0, 0, {0, 1}}};
  plan.path = {Vec3(1, 2, 1), Vec3(3, 2, 1)};
  return plan;
}

TEST(PlanJson, PlanAndRunRoundTrip) {
  const test::TempDir dir("plan_json_round_trip");
  const Plan plan = TwoViewpoints();
  SavePlan(plan, dir.File("p.json"));
  const Plan back = LoadPlan(dir.File("p.json"));
  ASSERT_EQ(back.viewpoints.size(), 2u);
  EXPECT_EQ(back.viewpoints[1].p, Vec3(3, 2, 1));
  EXPECT_EQ(back.viewpoints[1].yaw, -0.25);
  EXPECT_EQ(PlanToJson(back), PlanToJson(plan));

  asip::Run run;
  run.plan = plan;
  run.trajectory = {{0.0, Vec3(1, 2, 1), Vec3::Zero(), 0.5},
                    {1.0, Vec3(3, 2, 1), Vec3::Zero(), 0.0}};
  run.visits = {{0, 0.0, 0.5}, {1, 1.0, 0.0}};
  SaveRun(run, dir.File("r.json"));
  const asip::Run run_back = LoadRun(dir.File("r.json"));
  ASSERT_EQ(run_back.trajectory.size(), 2u);
  EXPECT_EQ(run_back.trajectory[1].p, Vec3(3, 2, 1));
  EXPECT_EQ(RunToJson(run_back), RunToJson(run));
}

TEST(PlanJson, TheOtherKindOfFileIsRefused) {
  const test::TempDir dir("plan_json_other_kind");
  SavePlan(TwoViewpoints(), dir.File("p.json"));
  asip::Run run;
  run.trajectory = {{0.0, Vec3(1, 2, 1), Vec3::Zero(), 0.0}};
  SaveRun(run, dir.File("r.json"));
  EXPECT_EQ(test::OneLineErrorText<InputError>([&] { LoadRun(dir.File("p.json")); }),
            dir.File("p.json") + ": format: a plan file, expected a run (asip-run/1)");
  EXPECT_EQ(test::OneLineErrorText<InputError>([&] { LoadPlan(dir.File("r.json")); }),
            dir.File("r.json") + ": format: a run file, expected a plan (asip-plan/1)");
}

TEST(PlanJson, SortiesRoundTripAndNameKnownViewpoints) {
  Plan plan = TwoViewpoints();
  const std::string without = DumpPretty(PlanToJson(plan));
  EXPECT_EQ(without.find("sorties"), std::string::npos);  // a plan without sorties as before
  plan.sorties = {{0, Vec3(0, 2, 1), Vec3(4, 2, 1), {1}, {Vec3(0, 2, 1), Vec3(3, 2, 1)}, 4.5},
                  {1, Vec3(4, 2, 1), Vec3(0, 2, 1), {0}, {Vec3(4, 2, 1), Vec3(1, 2, 1)}, 5.5}};
  const nlohmann::ordered_json j = PlanToJson(plan);
  const Plan back = PlanFromJson(j);
  ASSERT_EQ(back.sorties.size(), 2u);
  EXPECT_EQ(back.sorties[1].home, Vec3(4, 2, 1));
  EXPECT_EQ(back.sorties[1].land, Vec3(0, 2, 1));
  EXPECT_EQ(back.sorties[0].viewpoints, std::vector<int>{1});
  EXPECT_EQ(back.sorties[1].path.back(), Vec3(1, 2, 1));
  EXPECT_EQ(back.sorties[1].flight_time_s, 5.5);
  EXPECT_EQ(PlanToJson(back), j);
  nlohmann::ordered_json bad = j;
  bad["sorties"][1]["viewpoints"][0] = 7;
  EXPECT_EQ(
      test::OneLineErrorText<InputError>([&] { PlanOrRunFromJsonText(bad.dump(), "p.json"); }),
      "p.json: sorties[1].viewpoints[0]: no viewpoint has id 7");
  bad = j;
  bad["sorties"][0].erase("land");
  EXPECT_EQ(
      test::OneLineErrorText<InputError>([&] { PlanOrRunFromJsonText(bad.dump(), "p.json"); }),
      "p.json: sorties[0].land: missing required key");
}

}  // namespace
}  // namespace asip
