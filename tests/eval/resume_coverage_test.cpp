// A resumed mission inspects what the uninterrupted one does: a room with a hidden box, planned
// by asip and flown as clusters (the default), aborted at two points and resumed; the whole
// mission's coverage (true world, SPEC section 4) stays within 0.5 points of the uninterrupted
// flight's, and the interrupted part's coverage carries over (the resumed run never covers less
// than its part).
#include <gtest/gtest.h>

#include "eval/run_metrics.h"
#include "global/planner.h"
#include "sim/mission.h"
#include "sim/resume.h"
#include "testing/scenes.h"

namespace asip {
namespace {

TEST(ResumeCoverage, AResumedMissionCoversWhatTheWholeOneDoes) {
  Scene truth = test::RoundRoom();
  truth.obstacles.push_back({Vec3(6.0, 2.6, 0.0), Vec3(6.8, 3.4, 3.0)});  // hidden from the plan
  Scene reference = truth;
  reference.obstacles.clear();
  const Plan plan = PlanScene(reference, "asip", GlobalPlanOptions{});
  ASSERT_GT(plan.viewpoints.size(), 6u);
  const SimOptions o;  // cluster flight
  SimResult whole = RunMission(truth, plan, o);
  const double full = FillRunMetrics(truth, &whole).coverage;
  for (const double share : {0.25, 0.6}) {
    SimOptions cut_at = o;
    cut_at.limits.abort_at_s = share * whole.sim_time_s;
    SimResult cut = RunMission(truth, plan, cut_at);
    const double part = FillRunMetrics(truth, &cut).coverage;
    SimResult resumed = ResumeMission(truth, cut.run, "cut.json", o);
    const double total = FillRunMetrics(truth, &resumed).coverage;
    EXPECT_NEAR(total, full, 0.005) << "abort at " << share;
    EXPECT_GE(total, part) << "abort at " << share;
    EXPECT_LT(part, full) << "abort at " << share;  // the abort did cut coverage
    EXPECT_EQ(resumed.collisions, 0) << "abort at " << share;
  }
}

}  // namespace
}  // namespace asip
