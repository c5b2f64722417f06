// What `asip evaluate` computes as one library call (EvaluatePlanOrRun): the recorded
// settings, then the overrides, against EvaluatePlan / EvaluateRun called by hand; and the
// configs read from JSON values with the errors a file gives.
#include "eval/metrics_report.h"

#include <gtest/gtest.h>

#include "common/error.h"
#include "testing/errors.h"
#include "testing/scenes.h"

namespace asip {
namespace {

Plan TwoViewpointPlan() {
  Plan plan;
  plan.viewpoints = {test::Vp(0, Vec3(2, 2, 1), 0.0), test::Vp(1, Vec3(2, 3, 1), kPi / 2)};
  plan.settings = {{"camera", {{"hfov_deg", 60.0}}}, {"cell_size_m", 0.2}};
  return plan;
}

TEST(MetricsReport, PlanTakesItsSettingsThenTheOverrides) {
  const Scene room = test::RectRoom(4, 4, 2.0);
  const Plan plan = TwoViewpointPlan();
  EvalOptions recorded;
  recorded.camera.hfov_deg = 60.0;
  recorded.cell_size_m = 0.2;
  const PlanMetrics by_hand = EvaluatePlan(room, plan, recorded);
  const PlanOrRunMetrics m = EvaluatePlanOrRun(room, plan, EvalOptions{}, "p.json");
  ASSERT_TRUE(std::holds_alternative<PlanMetrics>(m));
  EXPECT_EQ(std::get<PlanMetrics>(m).coverage, by_hand.coverage);
  EXPECT_EQ(MetricsToJson(m), PlanMetricsToJson(by_hand));
  EXPECT_EQ(FormatMetrics(m), FormatPlanMetrics(by_hand));
  EXPECT_EQ(ViolationCount(m), by_hand.violations.size());

  EvalOverrides narrow;
  narrow.camera = CameraModel{};
  narrow.camera->hfov_deg = 20.0;
  narrow.gsd_max_mm = 2.0;
  EvalOptions o = recorded;
  o.camera = *narrow.camera;
  o.gsd_max_mm = 2.0;
  const PlanMetrics narrow_by_hand = EvaluatePlan(room, plan, o);
  const PlanOrRunMetrics n = EvaluatePlanOrRun(room, plan, EvalOptions{}, "p.json", narrow);
  EXPECT_EQ(std::get<PlanMetrics>(n).coverage, narrow_by_hand.coverage);
  EXPECT_LT(narrow_by_hand.coverage, by_hand.coverage);  // the override changes the figure
}

TEST(MetricsReport, RunIsEvaluatedAsARun) {
  const Scene room = test::RectRoom(4, 4, 2.0);
  asip::Run run;
  run.trajectory = {{0.0, Vec3(2, 2, 1), Vec3::Zero(), 0.0},
                    {1.0, Vec3(2, 3, 1), Vec3::Zero(), 0.0}};
  const PlanOrRunMetrics m = EvaluatePlanOrRun(room, run, EvalOptions{}, "r.json");
  ASSERT_TRUE(std::holds_alternative<RunMetrics>(m));
  EXPECT_EQ(MetricsToJson(m), RunMetricsToJson(EvaluateRun(room, run, EvalOptions{})));
}

TEST(MetricsReport, ErrorsNameTheSource) {
  const Scene room = test::RectRoom(4, 4, 2.0);
  Plan plan = TwoViewpointPlan();
  plan.settings["cell_size_m"] = "fine";
  EXPECT_EQ(test::OneLineErrorText<InputError>(
                [&] { EvaluatePlanOrRun(room, plan, EvalOptions{}, "p.json"); }),
            "p.json: settings.cell_size_m: not a positive number");
  EXPECT_EQ(test::OneLineErrorText<InputError>([] {
              CameraFromConfig({{"hfov_deg", 179.0}}, "camera");
            }),
            "camera: hfov_deg: 179 is outside [0.001, 170]");
  EXPECT_EQ(test::OneLineErrorText<InputError>([] {
              CameraFromConfig({1, 2}, "camera");
            }),
            "camera: expected a JSON object");
  EXPECT_EQ(test::OneLineErrorText<InputError>(
                [] { EvalConfigFromJson(nlohmann::ordered_json::array(), "config"); }),
            "config: expected a JSON object");
  EXPECT_DOUBLE_EQ(EvalConfigFromJson({{"cell_size_m", 0.05}}, "config").cell_size_m, 0.05);
}

}  // namespace
}  // namespace asip
