// The flight-time estimate against the simulator: the demo's plan (config 5, seed 1) flown in
// its world without the hidden obstacles takes within 10 % of the stop-mode estimate under
// the limits the simulator flies with (its reference's cruise speed and braking, its reach
// tolerance). The plan's own figure, at the UAV's full limits with a stop at each viewpoint,
// lies within 15 % of the flight.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "global/planner.h"
#include "sim/mission.h"
#include "world/flight_time.h"
#include "world/generator.h"

namespace asip {
namespace {

TEST(FlightTimeVsSimulator, DemoPlanStopModeEstimateIsWithinTenPercent) {
  GeneratorOptions g;  // the demo's scene
  g.config = 5;
  g.seed = 1;
  g.obstacles = 5;
  Scene scene = GenerateScene(g);
  scene.obstacles.clear();  // no hidden obstacles: the flight follows the plan
  const Plan plan = PlanScene(scene, "asip", GlobalPlanOptions{});
  SimOptions sim;
  sim.control.execution = ExecutionMode::kStop;  // the estimate of stop mode
  const SimResult r = RunMission(scene, plan, sim);
  ASSERT_TRUE(r.unreachable.empty()) << r.unreachable.front().reason;
  ASSERT_FALSE(r.timed_out);
  UavLimits flown = sim.uav;
  flown.v_max_m_s = std::min(flown.v_max_m_s, sim.control.follow.v_ref);
  flown.a_max_m_s2 = std::min(flown.a_max_m_s2, sim.control.follow.a_ref);
  FlightTimeOptions reached;
  reached.reach_tolerance_m = sim.control.reach_tolerance_m;
  const FlightTimeEstimate e = EstimateFlightTime(plan, flown, reached);
  EXPECT_EQ(e.unmatched_viewpoints, 0);
  EXPECT_EQ(e.legs, static_cast<int>(plan.viewpoints.size()));
  EXPECT_NEAR(e.total_s, r.sim_time_s, 0.10 * r.sim_time_s)
      << "estimate " << e.total_s << " s (moving " << e.moving_s << ", yaw wait " << e.yaw_wait_s
      << "), simulated " << r.sim_time_s << " s";
  // The plan's figure: full limits, at rest at every viewpoint.
  const double planned = plan.metrics.value("flight_time_s", -1.0);
  EXPECT_NEAR(planned, EstimateFlightTime(plan, sim.uav).total_s, 1e-9);
  EXPECT_NEAR(planned, r.sim_time_s, 0.15 * r.sim_time_s);
}

}  // namespace
}  // namespace asip
