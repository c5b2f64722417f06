// Missions on a battery: a plan split into sorties is flown to completion with landings in
// between, each sortie within the battery and none running flat; a sortie the battery calls
// home early leaves its remainder to the next, which visits it first; a battery that runs flat
// stops the mission with its reason; a flight without a battery is the flight it always was.
#include <gtest/gtest.h>

#include <cmath>

#include "global/sorties.h"
#include "sim/mission.h"
#include "sim/resume.h"
#include "testing/errors.h"
#include "testing/scenes.h"

namespace asip {
namespace {

using test::RoundPlan;
using test::Vp;

Scene Room() { return test::RoundRoom(); }

// RoundPlan split into sorties of at most T = max_flight_s (reserve 0.2) from the start.
Plan SortiePlan(const Vec3& start, double max_flight_s) {
  Plan plan = RoundPlan(start);
  SortieOptions so;
  so.max_flight_s = max_flight_s;
  const LegPath straight = [](const Vec3& a, const Vec3& b) { return std::vector<Vec3>{a, b}; };
  plan.sorties = SplitIntoSorties(plan, {start}, straight, UavLimits{}, so).sorties;
  plan.settings["sorties"] = SortieOptionsToJson(so);
  return plan;
}

// The ids visited, in order.
std::vector<int> VisitedIds(const SimResult& r) {
  std::vector<int> ids;
  for (const Visit& v : r.run.visits) ids.push_back(v.viewpoint);
  return ids;
}

void ExpectEverySortieWithin(const SimResult& r, double max_flight_s) {
  for (const SortieRecord& s : r.battery.sorties) {
    EXPECT_LE(s.flight_time_s, max_flight_s) << "sortie " << s.id;
    EXPECT_LE(s.energy_used_s, max_flight_s) << "sortie " << s.id;
    EXPECT_TRUE(s.landed) << "sortie " << s.id;
  }
}

TEST(SortieFlight, PlanSortiesAreFlownToCompletionWithinTheBattery) {
  const Scene s = Room();
  const double T = 35.0;  // 2 sorties of the estimate 27.7 and 11 s
  const Plan plan = SortiePlan(s.start, T);
  ASSERT_GE(plan.sorties.size(), 2u);
  ASSERT_LE(plan.sorties.size(), 3u);
  for (ExecutionMode mode : {ExecutionMode::kClusters, ExecutionMode::kStop}) {
    SimOptions o;
    o.control.execution = mode;
    const SimResult r = RunMission(s, plan, o);
    const std::string m = ToString(mode);
    ASSERT_TRUE(r.battery.on) << m;
    EXPECT_EQ(r.battery.capacity_s, T) << m;  // the plan's max_flight_s
    EXPECT_DOUBLE_EQ(r.battery.reserve_s, 0.2 * T) << m;
    EXPECT_EQ(r.battery.battery_deaths, 0) << m;
    EXPECT_TRUE(r.unreachable.empty()) << m << ": " << r.unreachable.front().reason;
    EXPECT_EQ(r.run.visits.size(), 8u) << m;
    EXPECT_GE(r.battery.sorties.size(), plan.sorties.size()) << m;
    ExpectEverySortieWithin(r, T);
    EXPECT_EQ(r.collisions, 0) << m;
    // Without early returns each sortie visits its planned viewpoints, in the planned order.
    if (r.battery.early_returns == 0) {
      ASSERT_EQ(r.battery.sorties.size(), plan.sorties.size()) << m;
      for (size_t k = 0; k < plan.sorties.size(); ++k) {
        EXPECT_EQ(r.battery.sorties[k].visited, plan.sorties[k].viewpoints) << m << " " << k;
      }
    }
    // Each sortie after the first takes off where the one before it landed, after it.
    for (size_t k = 1; k < r.battery.sorties.size(); ++k) {
      const SortieRecord& a = r.battery.sorties[k - 1];
      const SortieRecord& b = r.battery.sorties[k];
      EXPECT_EQ(b.home, a.land);
      EXPECT_NEAR(b.takeoff_t, a.takeoff_t + a.flight_time_s, 1e-9);
    }
    const nlohmann::ordered_json& j = r.run.metrics;
    EXPECT_EQ(j["sorties_flown"], r.battery.sorties.size()) << m;
    EXPECT_EQ(j["battery_deaths"], 0) << m;
    EXPECT_EQ(j["battery"]["swaps"], r.battery.sorties.size() - 1) << m;
    EXPECT_EQ(j["battery"]["swap_time_s"], 120.0 * (r.battery.sorties.size() - 1)) << m;
  }
}

TEST(SortieFlight, AnEarlyReturnLeavesTheRemainderToTheNextSortie) {
  const Scene s = Room();
  // Across the room and back, five times, within 5.2 m of the take-off: each viewpoint's
  // round trip fits a battery of 25 s, the whole flight (about 40 s) does not.
  Plan plan;
  plan.method = "test";
  plan.path.push_back(s.start);
  for (int k = 0; k < 5; ++k) {
    plan.viewpoints.push_back(Vp(2 * k, Vec3(2 + k, 1.5, 1), -M_PI / 2));
    plan.viewpoints.push_back(Vp(2 * k + 1, Vec3(2 + k, 4.5, 1), M_PI / 2));
  }
  for (const Viewpoint& v : plan.viewpoints) plan.path.push_back(v.p);
  SimOptions o;
  o.battery.capacity_s = 25;
  const SimResult r = RunMission(s, plan, o);
  ASSERT_TRUE(r.battery.on);
  ASSERT_GE(r.battery.sorties.size(), 2u);
  EXPECT_GE(r.battery.early_returns, 1);
  const SortieRecord& first = r.battery.sorties[0];
  EXPECT_TRUE(first.returned_early);
  ASSERT_FALSE(first.deferred.empty());
  ASSERT_FALSE(r.battery.sorties[1].visited.empty());
  EXPECT_EQ(r.battery.sorties[1].visited.front(), first.deferred.front());
  EXPECT_EQ(VisitedIds(r), (std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7, 8, 9}));
  EXPECT_TRUE(r.unreachable.empty()) << r.unreachable.front().reason;
  EXPECT_EQ(r.battery.battery_deaths, 0);
  ExpectEverySortieWithin(r, 25.0);
  // The reserve is still there at each landing: the call home came in time.
  for (const SortieRecord& k : r.battery.sorties) EXPECT_LE(k.energy_used_s, 25.0 - 0.2 * 25.0);
  EXPECT_TRUE(r.run.settings["sim"].contains("battery"));
}

TEST(SortieFlight, AFlatBatteryStopsTheMissionAndIsCounted) {
  const Scene s = Room();
  SimOptions o;
  o.battery.capacity_s = 15;
  o.battery.check_hz = 1e-3;  // the way home is estimated once, at the take-off
  o.control.execution = ExecutionMode::kStop;
  const SimResult r = RunMission(s, RoundPlan(s.start), o);
  EXPECT_EQ(r.battery.battery_deaths, 1);
  ASSERT_EQ(r.battery.sorties.size(), 1u);
  EXPECT_FALSE(r.battery.sorties[0].landed);
  EXPECT_NEAR(r.battery.sorties[0].energy_used_s, 15.0, 1e-9);
  EXPECT_EQ(r.stop_reason.rfind("battery empty in flight at (", 0), 0u) << r.stop_reason;
  EXPECT_NE(r.stop_reason.find(" s into sortie 0"), std::string::npos) << r.stop_reason;
  ASSERT_FALSE(r.unreachable.empty());
  EXPECT_EQ(r.unreachable.size() + r.run.visits.size(), 8u);
  for (const Unreachable& u : r.unreachable) EXPECT_EQ(u.reason, r.stop_reason);
  EXPECT_EQ(r.run.metrics["battery_deaths"], 1);
  EXPECT_EQ(r.run.metrics["stop_reason"], r.stop_reason);
  // The battery held 15 s of hover: level flight, climbs only in the control's small corrections.
  EXPECT_LE(r.sim_time_s, 15.0 + 1e-9);
  EXPECT_GT(r.sim_time_s, 14.0);
}

TEST(SortieFlight, AFlightWithoutABatteryRecordsNone) {
  const Scene s = Room();
  SimOptions o;
  o.limits.max_viewpoints = 2;
  const SimResult r = RunMission(s, RoundPlan(s.start), o);
  EXPECT_FALSE(r.battery.on);
  EXPECT_EQ(r.run.visits.size(), 2u);
  EXPECT_FALSE(r.run.metrics.contains("sorties_flown"));
  EXPECT_FALSE(r.run.metrics.contains("sorties"));
  EXPECT_FALSE(r.run.settings["sim"].contains("battery"));
}

TEST(SortieFlight, AMissionAbortedInASortieResumesOnAFullBattery) {
  const Scene s = Room();
  const double T = 35.0;
  const Plan plan = SortiePlan(s.start, T);
  const SimResult whole = RunMission(s, plan);
  ASSERT_EQ(whole.battery.sorties.size(), 2u);
  SimOptions o;
  o.limits.abort_at_s = whole.battery.sorties[1].takeoff_t + 3.0;  // into the second sortie
  const SimResult cut = RunMission(s, plan, o);
  ASSERT_EQ(cut.battery.sorties.size(), 2u);
  ASSERT_FALSE(cut.battery.sorties[1].landed);

  const SimResult r = ResumeMission(s, cut.run, "cut.json", SimOptions{});
  EXPECT_TRUE(r.unreachable.empty()) << r.unreachable.front().reason;
  EXPECT_EQ(VisitedIds(r), VisitedIds(whole));  // the sorties' order
  // The interrupted run's two sorties, then the resumed one from where it stopped.
  ASSERT_EQ(r.battery.sorties.size(), 3u);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(r.battery.sorties[k].id, k);
  EXPECT_EQ(r.battery.sorties[2].home, cut.run.trajectory.back().p);
  EXPECT_TRUE(r.battery.sorties[2].landed);
  EXPECT_LE(r.battery.sorties[2].energy_used_s, T);
  EXPECT_EQ(r.battery.battery_deaths, 0);
  EXPECT_EQ(r.run.metrics["sorties_flown"], 3);
}

TEST(SortieFlight, RefusesWhatItCannotFly) {
  const Scene s = Room();
  Plan plan = SortiePlan(s.start, 30.0);
  SimOptions first;
  first.limits.first_viewpoint = 2;
  EXPECT_EQ(test::OneLineErrorText<std::invalid_argument>([&] { RunMission(s, plan, first); }),
            "simulate: first_viewpoint and max_viewpoints do not apply to a plan with sorties");
  plan.settings.erase("sorties");
  EXPECT_EQ(test::OneLineErrorText<std::invalid_argument>([&] { RunMission(s, plan); }),
            "simulate: the plan has sorties but no settings.sorties.max_flight_s: give "
            "battery.capacity_s");
  SimOptions bad;
  bad.battery.home_margin = 0.5;
  EXPECT_EQ(test::OneLineErrorText<std::invalid_argument>([&] { RunMission(s, plan, bad); }),
            "simulate: battery options out of range");
}

}  // namespace
}  // namespace asip
