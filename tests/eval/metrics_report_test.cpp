// What `asip evaluate` computes as one library call (EvaluatePlanOrRun): the recorded
// settings, then the overrides, against EvaluatePlan / EvaluateRun called by hand; and the
// configs read from JSON values with the errors a file gives.
#include "eval/metrics_report.h"

#include <gtest/gtest.h>

#include <limits>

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

TEST(MetricsReport, JsonHoldsTheGsdHistogram) {
  GsdHistogram h;
  h.bins = {{0.0, 0.25, 0, 0.0}, {0.25, 0.5, 3, 0.6}};
  h.unseen_cells = 2;
  h.unseen_share = 0.4;
  const auto j = GsdHistogramToJson(h);
  EXPECT_EQ(j.dump(),
            R"({"bin_mm":0.25,"bins":[{"from_mm":0.0,"to_mm":0.25,"cells":0,"share":0.0},)"
            R"({"from_mm":0.25,"to_mm":0.5,"cells":3,"share":0.6}],"unseen_cells":2,)"
            R"("unseen_share":0.4})");
  h.bins.back().to_mm = std::numeric_limits<double>::infinity();  // the open last bin
  EXPECT_TRUE(GsdHistogramToJson(h)["bins"][1]["to_mm"].is_null());
  // A plan's metrics: the histogram's shares and the unseen share add up to 1.
  const Scene room = test::RectRoom(4, 4, 2.0);
  const auto m = PlanMetricsToJson(EvaluatePlan(room, TwoViewpointPlan(), EvalOptions{}));
  const auto& hist = m["gsd"]["histogram"];
  double total = hist["unseen_share"].get<double>();
  for (const auto& b : hist["bins"]) total += b["share"].get<double>();
  EXPECT_NEAR(total, 1.0, 1e-9);
  EXPECT_GT(hist["bins"].size(), 0u);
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
