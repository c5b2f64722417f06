// The mission with the adaptive view angle: behind an unmapped box in front of the inspected
// wall the adaptive flight sees more of the occluded region than the nominal one, with no
// collisions, and the position-adapting setting shifts within its bound.
#include <gtest/gtest.h>

#include "eval/run_metrics.h"
#include "global/planner.h"
#include "sim/mission.h"
#include "sim/view_adaptation.h"
#include "testing/errors.h"
#include "testing/scenes.h"

namespace asip {
namespace {

// A 10 x 6 m room; the wall y = 6 is inspected from (5, 3.3) (2.7 m standoff) and a 0.6 m wide,
// full-height box stands 1.3 m in front of that viewpoint: its shadow on the wall spans
// x = 5 -+ 0.62 m. The UAV comes from a viewpoint at (8, 3) facing the other wall (yaw -pi/2):
// held nominally, the yaw swings through 0 (away from the shadow) on the way, and at (5, 3.3)
// the box hides the shadow at every yaw. Turned toward it on the way, the camera sees past the
// box's side (from (7, 3.8) the ray to (5, 6) passes y = 4.6 at x = 6.3).
struct Case {
  Scene truth = test::WithStart(test::RectRoom(10, 6), Vec3(8.5, 2.0, 1.5));
  Plan plan;
  Case() {
    truth.obstacles.push_back({Vec3(4.7, 4.6, 0.0), Vec3(5.3, 5.0, 3.0)});
    plan.method = "test";
    plan.path.push_back(truth.start);
    int id = 0;
    for (const auto& [p, yaw] :
         {std::pair{Vec3(7, 3, 1.5), -kPi / 2}, std::pair{Vec3(5, 3.3, 1.5), kPi / 2}}) {
      Viewpoint v;
      v.id = id++;
      v.p = p;
      v.yaw = yaw;
      plan.viewpoints.push_back(v);
      plan.path.push_back(v.p);
    }
  }
};

struct Flown {
  RunMetrics m;
  SimResult r;
};

// Stop mode: the case relies on its yaw turning at full rate at the start of each leg (cluster
// flight turns the nominal yaw over the whole leg, which sweeps part of the shadow by itself).
Flown Fly(const Case& c, ViewAdaptation mode) {
  SimOptions o;
  o.view.adaptation = mode;
  o.control.execution = ExecutionMode::kStop;
  o.repair.enabled = false;  // the view angle alone: repair would replace the blocked views
  Flown f;
  f.r = RunMission(c.truth, c.plan, o);
  f.m = FillRunMetrics(c.truth, &f.r);
  return f;
}

TEST(ViewAdaptation, AdaptiveSeesMoreOfTheOccludedRegion) {
  const Case c;
  const Flown nominal = Fly(c, ViewAdaptation::kNominal);
  const Flown yaw = Fly(c, ViewAdaptation::kYaw);
  const Flown shift = Fly(c, ViewAdaptation::kYawAndPosition);
  for (const Flown* f : {&nominal, &yaw, &shift}) {
    EXPECT_EQ(f->m.collisions, 0);
    EXPECT_GE(f->m.min_clearance_m, 0.3);
    EXPECT_EQ(f->r.run.visits.size(), 2u);
    EXPECT_TRUE(f->r.unreachable.empty());
    EXPECT_GE(f->m.occluded_region_coverage, 0.0);
  }
  EXPECT_EQ(nominal.r.view_decisions, 0);
  EXPECT_GT(yaw.r.view_decisions, 0);
  EXPECT_GT(yaw.r.view_adapted, 0);
  EXPECT_LT(nominal.m.occluded_region_coverage, 0.1);
  EXPECT_GT(yaw.m.occluded_region_coverage, nominal.m.occluded_region_coverage + 0.5);
  EXPECT_GE(shift.m.occluded_region_coverage, yaw.m.occluded_region_coverage - 0.02);
  // Every visit's yaw is the nominal one (the viewpoint is done only back at it).
  EXPECT_NEAR(WrapAngle(yaw.r.run.visits.back().yaw - kPi / 2), 0.0, 0.21);
  std::printf("occluded region seen: nominal %.3f, yaw %.3f, yaw+position %.3f (%d shifts)\n",
              nominal.m.occluded_region_coverage, yaw.m.occluded_region_coverage,
              shift.m.occluded_region_coverage, shift.r.position_shifts);
}

// With nothing hidden, the view is never adapted. In this generated scene the viewpoints near
// a T wall's stem see cells whose rays pass the stem's end within a voxel: a blocking check in
// a live map with the reference walls voxelized takes 150 cells for occluded and leaves the
// nominal yaw at 59 decisions. Blocking is checked against the returns the reference map does
// not explain, so nothing is adapted here.
TEST(ViewAdaptation, NothingHiddenNothingAdapted) {
  Scene scene = test::GeneratedScene(3, 939618);
  const Plan plan = PlanScene(scene, "asip", GlobalPlanOptions{});
  ASSERT_GE(plan.viewpoints.size(), 20u);
  size_t k = plan.viewpoints.size() / 2;  // the viewpoint of that case if the plan still has it
  for (size_t i = 0; i < plan.viewpoints.size(); ++i) {
    if (plan.viewpoints[i].id == 170) k = i;
  }
  Plan window;
  window.method = plan.method;
  for (size_t i = std::max<size_t>(k, 3) - 3; i <= std::min(k + 3, plan.viewpoints.size() - 1); ++i)
    window.viewpoints.push_back(plan.viewpoints[i]);
  scene.start = window.viewpoints.front().p;
  scene.has_start = true;
  SimOptions o;
  o.view.adaptation = ViewAdaptation::kYaw;
  const SimResult r = RunMission(scene, window, o);
  EXPECT_EQ(r.run.visits.size(), window.viewpoints.size());
  EXPECT_GT(r.view_decisions, 50);
  EXPECT_EQ(r.view_adapted, 0);
}

TEST(ViewAdaptation, ParsesItsModes) {
  EXPECT_EQ(ParseViewAdaptation("nominal"), ViewAdaptation::kNominal);
  EXPECT_EQ(ParseViewAdaptation("yaw"), ViewAdaptation::kYaw);
  EXPECT_EQ(ParseViewAdaptation("yaw+position"), ViewAdaptation::kYawAndPosition);
  EXPECT_EQ(ToString(ViewAdaptation::kYawAndPosition), "yaw+position");
  EXPECT_EQ(test::ErrorText<std::invalid_argument>([] { ParseViewAdaptation("sideways"); }),
            "view adaptation 'sideways' is not one of nominal, yaw, yaw+position");
}

}  // namespace
}  // namespace asip
