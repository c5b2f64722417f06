// Aborted and resumed missions: an abort stops the mission at its time with its reason and
// leaves every viewpoint still to fly to that reason; a resumed run flies exactly those, from
// where the interrupted one stopped, on its clock, and joins the two into one run; what is done
// and what is left are read from the run; a run with nothing to resume is refused.
#include "sim/resume.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "common/error.h"
#include "testing/errors.h"
#include "testing/scenes.h"

namespace asip {
namespace {

using test::RoundPlan;
using test::RoundRoom;

constexpr double kAbortAt = 12.0;  // s, a few viewpoints into RoundPlan

SimOptions Aborting(ExecutionMode mode, double at) {
  SimOptions o;
  o.control.execution = mode;
  o.limits.abort_at_s = at;
  return o;
}

TEST(Resume, AnAbortStopsTheMissionAtItsTimeWithItsReason) {
  const Scene s = RoundRoom();
  const SimResult r = RunMission(s, RoundPlan(s.start), Aborting(ExecutionMode::kStop, kAbortAt));
  const TrajectorySample& last = r.run.trajectory.back();
  EXPECT_NEAR(last.t, kAbortAt, 0.02 + 1e-9);  // the first physics step at or past it
  EXPECT_EQ(r.stop_reason, fmt::format("mission aborted by the operator at {:.1f} s at ({:.2f}, "
                                       "{:.2f}, {:.2f})",
                                       last.t, last.p.x(), last.p.y(), last.p.z()));
  EXPECT_EQ(r.run.metrics["stop_reason"], r.stop_reason);
  ASSERT_GT(r.run.visits.size(), 0u);
  ASSERT_LT(r.run.visits.size(), 8u);
  // Every viewpoint not visited is left to the abort, in plan order.
  ASSERT_EQ(r.run.visits.size() + r.unreachable.size(), 8u);
  for (size_t k = 0; k < r.unreachable.size(); ++k) {
    EXPECT_EQ(r.unreachable[k].viewpoint, static_cast<int>(r.run.visits.size() + k));
    EXPECT_EQ(r.unreachable[k].reason, r.stop_reason);
  }
  EXPECT_EQ(r.run.settings["sim"]["abort_at_s"], kAbortAt);
  EXPECT_FALSE(RunMission(s, RoundPlan(s.start)).run.settings["sim"].contains("abort_at_s"));
}

TEST(Resume, TheResumedRunFliesWhatIsLeftFromWhereItStopped) {
  const Scene s = RoundRoom();
  const Plan plan = RoundPlan(s.start);
  for (ExecutionMode mode : {ExecutionMode::kClusters, ExecutionMode::kStop}) {
    const std::string m = ToString(mode);
    const SimResult cut = RunMission(s, plan, Aborting(mode, kAbortAt));
    const ResumePoint rp = ResumePointOf(cut.run, "cut.json");
    EXPECT_EQ(rp.left, static_cast<int>(cut.unreachable.size())) << m;
    EXPECT_EQ(rp.start.t, cut.run.trajectory.back().t) << m;
    EXPECT_EQ(rp.start.p, cut.run.trajectory.back().p) << m;

    SimOptions o;
    o.control.execution = mode;
    const SimResult r = ResumeMission(s, cut.run, "cut.json", o);
    EXPECT_EQ(r.stop_reason, "") << m;
    EXPECT_TRUE(r.unreachable.empty()) << m << ": " << r.unreachable.front().reason;
    // Each plan viewpoint visited once: the interrupted run's first, then the rest in order.
    std::vector<int> ids;
    for (const Visit& v : r.run.visits) ids.push_back(v.viewpoint);
    EXPECT_EQ(ids, (std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7})) << m;
    for (size_t k = 0; k < cut.run.visits.size(); ++k) {
      EXPECT_EQ(r.run.visits[k].t, cut.run.visits[k].t) << m;
    }
    // One trajectory on one clock: the interrupted run's samples, then the resumed flight's
    // from the same point on.
    const std::vector<TrajectorySample>& tr = r.run.trajectory;
    ASSERT_GT(tr.size(), cut.run.trajectory.size()) << m;
    for (size_t k = 0; k < cut.run.trajectory.size(); ++k) {
      EXPECT_EQ(tr[k].p, cut.run.trajectory[k].p) << m << " " << k;
    }
    for (size_t k = 1; k < tr.size(); ++k) {
      ASSERT_GT(tr[k].t, tr[k - 1].t) << m << " " << k;
      ASSERT_LT((tr[k].p - tr[k - 1].p).norm(), 0.2) << m << " " << k;  // no jump at the join
    }
    EXPECT_EQ(r.run.metrics["duration_s"], tr.back().t) << m;
    ASSERT_EQ(r.resumes.size(), 1u) << m;
    EXPECT_EQ(r.resumes[0].t, rp.start.t) << m;
    EXPECT_EQ(r.resumes[0].viewpoints_left, rp.left) << m;
    EXPECT_EQ(r.run.metrics["resumes"][0]["viewpoints_left"], rp.left) << m;
    EXPECT_EQ(r.run.plan->viewpoints.size(), 8u) << m;  // the whole plan, not what was left
    EXPECT_EQ(r.collisions, 0) << m;
    EXPECT_FALSE(r.run.settings["sim"].contains("abort_at_s")) << m;
  }
}

TEST(Resume, AResumedRunCanBeAbortedAndResumedAgain) {
  const Scene s = RoundRoom();
  const SimResult cut = RunMission(s, RoundPlan(s.start), Aborting(ExecutionMode::kStop, 8.0));
  const SimResult again =
      ResumeMission(s, cut.run, "cut.json", Aborting(ExecutionMode::kStop, 20.0));
  ASSERT_EQ(again.stop_reason.rfind("mission aborted by the operator at 20.0 s", 0), 0u)
      << again.stop_reason;
  const SimResult r = ResumeMission(s, again.run, "again.json", Aborting(ExecutionMode::kStop, 0));
  EXPECT_TRUE(r.unreachable.empty());
  EXPECT_EQ(r.run.visits.size(), 8u);
  ASSERT_EQ(r.resumes.size(), 2u);
  EXPECT_EQ(r.resumes[0].t, cut.run.trajectory.back().t);
  EXPECT_EQ(r.resumes[1].t, again.run.trajectory.back().t);
  EXPECT_GT(r.resumes[0].viewpoints_left, r.resumes[1].viewpoints_left);
}

TEST(Resume, WhatIsDoneIsReadFromTheRun) {
  asip::Run run;
  run.plan = RoundPlan(Vec3(1, 3, 1));
  run.trajectory = {{0.0, Vec3(1, 3, 1)}, {5.0, Vec3(4, 2, 1)}};
  run.trajectory.back().yaw = 0.5;
  run.visits = {{0, 1.0, 0.0}, {2, 3.0, 0.0}, {9, 4.0, 0.0}};  // 9: a replacement
  const std::string stop = "mission aborted by the operator at 5.0 s at (4.00, 2.00, 1.00)";
  run.metrics["stop_reason"] = stop;
  run.metrics["unreachable_viewpoints"] = {
      {{"id", 1}, {"reason", "inside an obstacle seen by the sensors (a return within 0.3 m)"}},
      {{"id", 3}, {"reason", stop}},
      {{"id", 4}, {"reason", stop}}};
  const ResumePoint rp = ResumePointOf(run, "r.json");
  EXPECT_EQ(rp.done, (std::vector<int>{0, 1, 2}));  // visited, or skipped for their own reason
  EXPECT_EQ(rp.left, 5);
  EXPECT_EQ(rp.start.t, 5.0);
  EXPECT_EQ(rp.start.p, Vec3(4, 2, 1));
  EXPECT_EQ(rp.start.yaw, 0.5);
  EXPECT_EQ(rp.start.first_replacement_id, 10);  // after the replacement visited

  EXPECT_TRUE(EndedWithMission(run, stop));
  EXPECT_FALSE(EndedWithMission(run, "mission time limit of 100 s reached"));
  run.metrics["sim"]["timed_out"] = true;
  EXPECT_TRUE(EndedWithMission(run, "mission time limit of 100 s reached"));
}

TEST(Resume, TheRemainingPlanDropsWhatIsDoneAndEmptySorties) {
  Plan plan = RoundPlan(Vec3(1, 3, 1));
  plan.sorties.resize(3);
  plan.sorties[0].viewpoints = {0, 1, 2};
  plan.sorties[1].viewpoints = {3, 4};
  plan.sorties[2].viewpoints = {5, 6, 7};
  for (int k = 0; k < 3; ++k) plan.sorties[k].id = k;
  const Plan rest = RemainingPlan(plan, {0, 1, 2, 3, 6});
  std::vector<int> ids;
  for (const Viewpoint& v : rest.viewpoints) ids.push_back(v.id);
  EXPECT_EQ(ids, (std::vector<int>{4, 5, 7}));
  ASSERT_EQ(rest.sorties.size(), 2u);
  EXPECT_EQ(rest.sorties[0].id, 0);
  EXPECT_EQ(rest.sorties[0].viewpoints, (std::vector<int>{3, 4}));  // 3 is not in the plan
  EXPECT_EQ(rest.sorties[1].id, 1);
  EXPECT_EQ(rest.path, plan.path);
}

TEST(Resume, ARunWithNothingToResumeIsRefused) {
  const Scene s = RoundRoom();
  const SimResult done = RunMission(s, RoundPlan(s.start));
  EXPECT_EQ(test::OneLineErrorText<InputError>([&] { ResumePointOf(done.run, "done.json"); }),
            "done.json: every viewpoint of its plan was visited or skipped: nothing to resume");
  asip::Run no_plan = done.run;
  no_plan.plan.reset();
  EXPECT_EQ(test::OneLineErrorText<InputError>([&] { ResumePointOf(no_plan, "np.json"); }),
            "np.json: no plan inside: a run to resume records the plan it flew (`plan`)");
  asip::Run empty;
  empty.plan = RoundPlan(s.start);
  EXPECT_EQ(test::OneLineErrorText<InputError>([&] { ResumePointOf(empty, "e.json"); }),
            "e.json: trajectory: empty, nothing to resume from");
  // A run whose last position lies in a wall of this scene is not of it.
  asip::Run other;
  other.plan = RoundPlan(s.start);
  other.trajectory = {{3.0, Vec3(20, 3, 1)}};
  EXPECT_EQ(test::OneLineErrorText<InputError>([&] { ResumeMission(s, other, "o.json", {}); }),
            "o.json: its last position (20.000, 3.000, 1.000) is not in the free space of the "
            "scene: the run is not of this scene");
}

}  // namespace
}  // namespace asip
