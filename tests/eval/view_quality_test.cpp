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

TEST(ViewQuality, HistogramBinsTheBestGsdByArea) {
  TargetSurface s;  // one column of four cells, 0.1 m wide, 0.1 / 0.1 / 0.2 / 0.1 m high
  s.cell_size = 0.1;
  s.faces.push_back({Vec2(0, 0), Vec2(0.1, 0), Vec2(0, 1)});
  s.columns.push_back({Vec2(0.05, 0), 0.1, 0});
  s.row_z = {0.05, 0.15, 0.3, 0.45};
  s.row_h = {0.1, 0.1, 0.2, 0.1};
  const float inf = std::numeric_limits<float>::infinity();
  const GsdHistogram h = HistogramGsd(s, {1.1f, 1.2f, 2.0f, inf});
  // 1.1 and 1.2 in [1, 1.25), 2.0 in [2, 2.25); nothing above, so 9 bins.
  ASSERT_EQ(h.bins.size(), 9u);
  EXPECT_DOUBLE_EQ(h.bins[4].from_mm, 1.0);
  EXPECT_DOUBLE_EQ(h.bins[4].to_mm, 1.25);
  EXPECT_EQ(h.bins[4].cells, 2);
  EXPECT_NEAR(h.bins[4].share, 0.4, 1e-12);  // 0.02 of 0.05 m^2
  EXPECT_EQ(h.bins[8].cells, 1);
  EXPECT_NEAR(h.bins[8].share, 0.4, 1e-12);
  EXPECT_EQ(h.bins[0].cells + h.bins[5].cells, 0);
  EXPECT_EQ(h.unseen_cells, 1);
  EXPECT_NEAR(h.unseen_share, 0.2, 1e-12);
  // A coarse view lands in the open last bin.
  const GsdHistogram coarse = HistogramGsd(s, {50.0f, 0.1f, inf, inf});
  ASSERT_EQ(coarse.bins.size(), static_cast<size_t>(kGsdMaxBins));
  EXPECT_EQ(coarse.bins.back().cells, 1);
  EXPECT_TRUE(std::isinf(coarse.bins.back().to_mm));
  EXPECT_DOUBLE_EQ(coarse.bins.back().from_mm, 9.75);
  EXPECT_EQ(coarse.bins[0].cells, 1);
  // The summary carries it; the mean of two halves the shares and sums the cells.
  EXPECT_EQ(SummariseGsd(s, {1.1f, 1.2f, 2.0f, inf}, {0, 0, 0, 0}, 0).histogram.bins.size(), 9u);
  const GsdHistogram mean = MeanGsdHistogram({h, coarse});
  ASSERT_EQ(mean.bins.size(), static_cast<size_t>(kGsdMaxBins));
  EXPECT_EQ(mean.bins[4].cells, 2);
  EXPECT_NEAR(mean.bins[4].share, 0.2, 1e-12);
  EXPECT_NEAR(mean.bins[0].share, 0.1, 1e-12);
  EXPECT_EQ(mean.unseen_cells, 3);
  EXPECT_NEAR(mean.unseen_share, 0.5 * (0.2 + 0.6), 1e-12);
}

TEST(ViewQuality, BandsAreMultiplesOfTheReference) {
  EXPECT_EQ(BandOfGsd(0.5, 1.5), GsdBand::kFine);
  EXPECT_EQ(BandOfGsd(0.75, 1.5), GsdBand::kFine);  // edges belong to the finer band
  EXPECT_EQ(BandOfGsd(1.5, 1.5), GsdBand::kWithin);
  EXPECT_EQ(BandOfGsd(2.0, 1.5), GsdBand::kNear);
  EXPECT_EQ(BandOfGsd(3.0, 1.5), GsdBand::kCoarse);
  EXPECT_EQ(BandOfGsd(3.01, 1.5), GsdBand::kTooCoarse);
  EXPECT_EQ(BandOfGsd(std::numeric_limits<double>::infinity(), 1.5), GsdBand::kUnseen);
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
