// View quality: the GSD of a pinhole view by hand (head-on and at 60 degrees), the summary's
// coverage at a limit, percentiles and mean incidence on hand-made cells, and the evaluator's
// GSD-limited coverage in a room.
#include "eval/view_quality.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "eval/evaluate.h"
#include "testing/scenes.h"

namespace asip {
namespace {

TEST(ViewQuality, GsdOfAPinholeViewByHand) {
  const CameraModel cam;  // 87 deg over 1280 px
  const double pixel_mm_per_m = 1000.0 * 2 * std::tan(DegToRad(87.0) / 2) / 1280;
  double inc = -1;
  // Head-on from 2 m: 2 m worth of pixels, incidence 0.
  EXPECT_NEAR(GroundSamplingMm(cam, Vec3(0, 0, 1), Vec3(2, 0, 1), Vec2(-1, 0), &inc),
              2 * pixel_mm_per_m, 1e-9);
  EXPECT_NEAR(inc, 0.0, 1e-9);
  // The same face point 60 degrees off its normal, 2 m away: twice the GSD.
  const Vec3 p(2 - 2 * std::cos(DegToRad(60)), 2 * std::sin(DegToRad(60)), 1);
  EXPECT_NEAR(GroundSamplingMm(cam, p, Vec3(2, 0, 1), Vec2(-1, 0), &inc), 4 * pixel_mm_per_m, 1e-9);
  EXPECT_NEAR(inc, 60.0, 1e-9);
  // Half the pixels: twice the GSD.
  CameraModel coarse = cam;
  coarse.image_width_px = 640;
  EXPECT_NEAR(GroundSamplingMm(coarse, Vec3(0, 0, 1), Vec3(2, 0, 1), Vec2(-1, 0), nullptr),
              4 * pixel_mm_per_m, 1e-9);
}

TEST(ViewQuality, SummaryCountsCellsWithinTheLimit) {
  TargetSurface s;  // one column of four 0.1 m cells
  s.cell_size = 0.1;
  s.faces.push_back({Vec2(0, 0), Vec2(0.1, 0), Vec2(0, 1)});
  s.columns.push_back({Vec2(0.05, 0), 0.1, 0});
  s.row_z = {0.05, 0.15, 0.25, 0.35};
  s.row_h = {0.1, 0.1, 0.1, 0.1};
  const float inf = std::numeric_limits<float>::infinity();
  const GsdSummary g = SummariseGsd(s, {1.0f, 2.0f, 3.0f, inf}, {0, 10, 20, 0}, 2.5);
  EXPECT_NEAR(g.coverage_at_limit, 0.5, 1e-12);
  EXPECT_DOUBLE_EQ(g.median_mm, 2.0);  // nearest rank of {1, 2, 3}
  EXPECT_DOUBLE_EQ(g.p95_mm, 3.0);
  EXPECT_NEAR(g.mean_incidence_deg, 5.0, 1e-12);  // of the two covered cells
  const GsdSummary any = SummariseGsd(s, {1.0f, 2.0f, 3.0f, inf}, {0, 10, 20, 0}, 0.0);
  EXPECT_NEAR(any.coverage_at_limit, 0.75, 1e-12);
  EXPECT_NEAR(any.mean_incidence_deg, 10.0, 1e-12);
}

TEST(ViewQuality, EvaluatorCountsOnlyCellsSeenFineEnough) {
  // One viewpoint 1.5 m from the x = 0 wall of a 6 x 4 room, facing it.
  const Scene room = test::WithStart(test::RectRoom(6, 4), Vec3(1.5, 2, 1.5));
  Plan plan;
  Viewpoint v;
  v.p = Vec3(1.5, 2, 1.5);
  v.yaw = kPi;
  plan.viewpoints = {v};
  EvalOptions o;
  const PlanMetrics any = EvaluatePlan(room, plan, o);
  EXPECT_GT(any.coverage, 0.0);
  EXPECT_DOUBLE_EQ(any.coverage, any.coverage_any_gsd);
  // Head-on at 1.5 m is 2.14 mm/px; a 3 mm limit keeps the cells near the axis only.
  o.gsd_max_mm = 3.0;
  const PlanMetrics fine = EvaluatePlan(room, plan, o);
  EXPECT_DOUBLE_EQ(fine.coverage_any_gsd, any.coverage);
  EXPECT_GT(fine.coverage, 0.0);
  EXPECT_LT(fine.coverage, any.coverage);
  EXPECT_NEAR(fine.gsd.median_mm, any.gsd.median_mm, 1e-12);
  EXPECT_LT(fine.gsd.mean_incidence_deg, any.gsd.mean_incidence_deg);
  // Below the head-on GSD nothing counts.
  o.gsd_max_mm = 2.0;
  EXPECT_DOUBLE_EQ(EvaluatePlan(room, plan, o).coverage, 0.0);
}

}  // namespace
}  // namespace asip
