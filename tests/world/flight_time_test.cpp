// Flight time: hand-computed cases for a straight leg (trapezoidal and triangular), a right
// angle rounded within the tolerance, a stop at a viewpoint on the corner, a yaw turn longer
// than its leg, a reversal, and the refusals.
#include "world/flight_time.h"

#include <gtest/gtest.h>

#include <cmath>

#include "testing/errors.h"
#include "testing/scenes.h"

namespace asip {
namespace {

using test::Vp;

Plan PathPlan(const std::vector<Vec3>& path, const std::vector<Viewpoint>& vps) {
  Plan plan;
  plan.path = path;
  plan.viewpoints = vps;
  return plan;
}

TEST(FlightTime, StraightLegIsTrapezoidalOrTriangular) {
  const UavLimits uav;  // 1 m/s, 1 m/s^2, 0.8 rad/s
  // 10 m: 1 s up to 1 m/s over 0.5 m, 9 m at 1 m/s, 1 s down over 0.5 m.
  const Vec3 s(0, 0, 1);
  const FlightTimeEstimate long_leg =
      EstimateFlightTime(PathPlan({s, Vec3(10, 0, 1)}, {Vp(0, Vec3(10, 0, 1), 0.0)}), uav);
  EXPECT_NEAR(long_leg.total_s, 11.0, 1e-9);
  EXPECT_NEAR(long_leg.moving_s, 11.0, 1e-9);
  EXPECT_NEAR(long_leg.length_m, 10.0, 1e-12);
  EXPECT_EQ(long_leg.legs, 1);
  // 0.5 m: a triangle peaking at sqrt(a * L) = sqrt(0.5) m/s, 2 sqrt(L / a) s.
  const FlightTimeEstimate short_leg =
      EstimateFlightTime(PathPlan({s, Vec3(0.5, 0, 1)}, {Vp(0, Vec3(0.5, 0, 1), 0.0)}), uav);
  EXPECT_NEAR(short_leg.total_s, 2 * std::sqrt(0.5), 1e-9);
  // The same with twice the acceleration: sqrt(2) times faster.
  UavLimits fast = uav;
  fast.a_max_m_s2 = 2.0;
  EXPECT_NEAR(
      EstimateFlightTime(PathPlan({s, Vec3(0.5, 0, 1)}, {Vp(0, Vec3(0.5, 0, 1), 0.0)}), fast)
          .total_s,
      2 * std::sqrt(0.25), 1e-9);
}

TEST(FlightTime, RightAngleCornerIsRoundedWithinTheTolerance) {
  const UavLimits uav;
  // Tolerance 0.1 m at a right angle: the arc's midpoint r (sqrt 2 - 1) from the vertex, so
  // r = 0.1 / (sqrt 2 - 1) and the corner speed is sqrt(a r).
  const double r = 0.1 / (std::sqrt(2.0) - 1);
  const double vc = std::sqrt(r);
  EXPECT_NEAR(CornerSpeed(kPi / 2, 4, 4, 0.1, uav), vc, 1e-12);
  // Each 4 m piece: 1 s up to 1 m/s, (1 - vc) s down to vc, the rest at 1 m/s.
  const double piece = 1 + (1 - vc) + (4 - (1 + (1 - vc * vc)) / 2);
  const std::vector<Vec3> path = {Vec3(0, 0, 1), Vec3(4, 0, 1), Vec3(4, 4, 1)};
  const FlightTimeEstimate e = EstimateFlightTime(PathPlan(path, {Vp(0, path[2], 0.0)}), uav);
  EXPECT_NEAR(e.total_s, 2 * piece, 1e-9);
  // A viewpoint on the corner: a stop there (two 5 s pieces), or rounded when flying through.
  const Plan at_corner = PathPlan(path, {Vp(0, path[1], 0.0), Vp(1, path[2], 0.0)});
  EXPECT_NEAR(EstimateFlightTime(at_corner, uav).total_s, 10.0, 1e-9);
  FlightTimeOptions through;
  through.mode = FlightMode::kFlyThrough;
  EXPECT_NEAR(EstimateFlightTime(at_corner, uav, through).total_s, 2 * piece, 1e-9);
  // A corner on short pieces: the arc must fit in half of the shorter one.
  EXPECT_NEAR(CornerSpeed(kPi / 2, 0.2, 4, 10.0, uav), std::sqrt(0.1), 1e-12);
  // Straight on: v_max; a reversal or zero tolerance: rest.
  EXPECT_DOUBLE_EQ(CornerSpeed(0.0, 1, 1, 0.1, uav), 1.0);
  EXPECT_DOUBLE_EQ(CornerSpeed(kPi, 1, 1, 0.1, uav), 0.0);
  EXPECT_DOUBLE_EQ(CornerSpeed(kPi / 2, 1, 1, 0.0, uav), 0.0);
}

TEST(FlightTime, ReachToleranceLeavesTheBrakingSpeedAtAViewpoint) {
  const UavLimits uav;
  // A viewpoint half-way along 10 m: at rest there, two 5 m pieces of 6 s; reached 0.3 m
  // before it, braking still has sqrt(2 a 0.3) there, and the straight path needs no rounding.
  const std::vector<Vec3> path = {Vec3(0, 0, 1), Vec3(5, 0, 1), Vec3(10, 0, 1)};
  const Plan plan = PathPlan(path, {Vp(0, path[1], 0.0), Vp(1, path[2], 0.0)});
  EXPECT_NEAR(EstimateFlightTime(plan, uav).total_s, 12.0, 1e-9);
  FlightTimeOptions o;
  o.reach_tolerance_m = 0.3;
  const double w = std::sqrt(2 * 0.3);
  const double piece = 1 + (1 - w) + (5 - (2 - w * w) / 2);
  EXPECT_NEAR(EstimateFlightTime(plan, uav, o).total_s, 2 * piece, 1e-9);
}

TEST(FlightTime, YawTurnLongerThanTheLegIsWaitedFor) {
  const UavLimits uav;
  // 0.5 m takes 2 sqrt(0.5) = 1.414 s; turning pi / 2 at 0.8 rad/s takes 1.963 s.
  const Plan plan = PathPlan({Vec3(0, 0, 1), Vec3(0.5, 0, 1)}, {Vp(0, Vec3(0.5, 0, 1), kPi / 2)});
  const FlightTimeEstimate e = EstimateFlightTime(plan, uav);
  EXPECT_NEAR(e.total_s, kPi / 2 / 0.8, 1e-9);
  EXPECT_NEAR(e.moving_s, 2 * std::sqrt(0.5), 1e-9);
  EXPECT_NEAR(e.yaw_wait_s, kPi / 2 / 0.8 - 2 * std::sqrt(0.5), 1e-9);
  EXPECT_EQ(e.yaw_limited_legs, 1);
  // Two viewpoints at one place: the second costs its turn alone (wrapped: 0.4 rad the short
  // way round from pi / 2 to pi / 2 + 0.4).
  const Plan twice =
      PathPlan({Vec3(0, 0, 1), Vec3(0.5, 0, 1)},
               {Vp(0, Vec3(0.5, 0, 1), kPi / 2), Vp(1, Vec3(0.5, 0, 1), kPi / 2 + 0.4)});
  EXPECT_NEAR(EstimateFlightTime(twice, uav).total_s, kPi / 2 / 0.8 + 0.5, 1e-9);
  // The start yaw counts: starting at pi / 2, the turn is free.
  FlightTimeOptions o;
  o.start_yaw_rad = kPi / 2;
  EXPECT_NEAR(EstimateFlightTime(plan, uav, o).total_s, 2 * std::sqrt(0.5), 1e-9);
}

TEST(FlightTime, EmptyPathFliesTheViewpointsAndUnmatchedOnesAreCounted) {
  const UavLimits uav;
  Plan plan = PathPlan({}, {Vp(0, Vec3(0, 0, 1), 0.0), Vp(1, Vec3(10, 0, 1), 0.0)});
  FlightTimeEstimate e = EstimateFlightTime(plan, uav);
  EXPECT_NEAR(e.total_s, 11.0, 1e-9);
  EXPECT_EQ(e.unmatched_viewpoints, 0);
  // A viewpoint 1 m off the path: flown past, its yaw still turned on the way to the next.
  plan.path = {Vec3(0, 0, 1), Vec3(10, 0, 1)};
  plan.viewpoints = {Vp(0, Vec3(5, 1, 1), 0.0), Vp(1, Vec3(10, 0, 1), 0.0)};
  e = EstimateFlightTime(plan, uav);
  EXPECT_EQ(e.unmatched_viewpoints, 1);
  EXPECT_EQ(e.legs, 1);
  EXPECT_NEAR(e.total_s, 11.0, 1e-9);
  // A reversal inside the path: at rest there, so two 5 m pieces of 6 s each.
  plan.path = {Vec3(0, 0, 1), Vec3(5, 0, 1), Vec3(0, 0, 1)};
  plan.viewpoints = {};
  EXPECT_NEAR(EstimateFlightTime(plan, uav).total_s, 12.0, 1e-9);
}

TEST(FlightTime, BadLimitsAndNamesAreRefused) {
  const Plan plan = PathPlan({Vec3(0, 0, 1), Vec3(1, 0, 1)}, {});
  UavLimits uav;
  uav.a_max_m_s2 = 0.0;
  EXPECT_EQ(test::OneLineErrorText<std::invalid_argument>([&] { EstimateFlightTime(plan, uav); }),
            "flight time: v_max (1), a_max (0) and yaw_rate_max (0.8) must be positive");
  FlightTimeOptions o;
  o.corner_tolerance_m = -0.1;
  EXPECT_EQ(
      test::OneLineErrorText<std::invalid_argument>([&] { EstimateFlightTime(plan, {}, o); }),
      "flight time: tolerances must be non-negative (viewpoint 0.1, corner -0.1, reach 0, match "
      "0.05 m)");
  EXPECT_EQ(ParseFlightMode("fly-through"), FlightMode::kFlyThrough);
  EXPECT_EQ(FlightModeName(ParseFlightMode("stop")), "stop");
  EXPECT_EQ(test::OneLineErrorText<std::invalid_argument>([] { ParseFlightMode("hover"); }),
            "flight mode 'hover' is not one of: stop, fly-through");
}

}  // namespace
}  // namespace asip
