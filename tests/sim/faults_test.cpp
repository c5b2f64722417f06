// The simulator's faults one by one: the odometry estimate's drift, jumps and loss against their
// statistics, the actuator lag and the gusts by hand, the walking person's walk, occlusion and
// collision; and in closed-loop flight, the reaction each fault must trigger: brake and hold on
// a sensor dropout and go on, hold on a short odometry loss, land in place on a long one.
#include "sim/faults.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <map>
#include <tuple>

#include "sim/live_maps.h"
#include "sim/mission.h"
#include "sim/moving_obstacle.h"
#include "sim/sim_vehicle.h"
#include "sim/state_estimate.h"
#include "testing/scenes.h"

namespace asip {
namespace {

using test::Vp;

constexpr double kDt = 0.02;  // the default physics step [s]

class DropSink : public ScanSink {
 public:
  void Insert(const Scan& /*scan*/, Sensor /*sensor*/) override {}
};

VehicleState At(double t, const Vec3& p) {
  VehicleState s;
  s.t = t;
  s.p = p;
  return s;
}

TEST(StateEstimator, IsExactByDefault) {
  const FaultOptions f;
  StateEstimator e(f, kDt);
  EXPECT_TRUE(e.exact());
  const VehicleState s = At(1.0, Vec3(1, 2, 3));
  const VehicleState q = e.Estimate(s, Vec3::Zero());
  EXPECT_EQ(q.p, s.p);
  EXPECT_EQ(q.odom_age_s, 0.0);
}

TEST(StateEstimator, DriftIsARandomWalkGrowingWithTheSquareRootOfTime) {
  FaultOptions f;
  f.estimate.drift_m_per_sqrt_s = 0.01;
  const int runs = 400, steps = 2500;  // 50 s each
  double sum_sq = 0.0;
  for (int r = 0; r < runs; ++r) {
    f.seed = static_cast<uint64_t>(r + 1);
    StateEstimator e(f, kDt);
    for (int k = 1; k <= steps; ++k) e.Estimate(At(k * kDt, Vec3::Zero()), Vec3::Zero());
    sum_sq += e.drift().squaredNorm();
  }
  // Per axis the variance is 0.01^2 * 50 s; three axes.
  const double expected = 3 * 0.01 * 0.01 * steps * kDt;
  EXPECT_NEAR(sum_sq / runs, expected, 0.15 * expected);
}

TEST(StateEstimator, RelocalisationJumpsArriveAtTheirRate) {
  FaultOptions f;
  f.estimate.jump_rate_hz = 0.5;
  f.estimate.jump_std_m = 0.05;
  StateEstimator e(f, kDt);
  const int steps = 50000;  // 1000 s: 500 jumps expected, std sqrt(500) ~ 22
  for (int k = 1; k <= steps; ++k) e.Estimate(At(k * kDt, Vec3::Zero()), Vec3::Zero());
  EXPECT_NEAR(e.jumps(), 500, 90);
  EXPECT_GT(e.drift().norm(), 0.0);  // the drift is the last jump's offset (no random walk)
  EXPECT_LT(e.drift().norm(), 0.05 * 6);
}

TEST(StateEstimator, LostOdometryFreezesTheEstimateAndAgesIt) {
  FaultOptions f;
  f.odom_lost_at_s = 1.0;
  f.odom_lost_s = 0.5;
  StateEstimator e(f, kDt);
  VehicleState q;
  for (int k = 1; k <= 100; ++k) {
    q = e.Estimate(At(k * kDt, Vec3(k * kDt, 0, 1)), Vec3::Zero());
    const double t = k * kDt;
    if (!(t >= 1.0 && t < 1.0 + 0.5)) {
      EXPECT_NEAR(q.p.x(), t, 1e-12) << t;
      EXPECT_EQ(q.odom_age_s, 0.0);
    } else {
      EXPECT_NEAR(q.p.x(), 0.98, 1e-12) << t;  // the last fresh estimate, at 0.98 s
      EXPECT_NEAR(q.odom_age_s, t - 0.98, 1e-9);
      EXPECT_NEAR(q.t, t, 1e-12);
    }
  }
}

TEST(StateEstimator, TheAccelerometerReadsTheAccelerationPlusItsBiasEvenWhileOdometryIsLost) {
  FaultOptions f;
  f.odom_lost_at_s = 0.5;
  f.odom_lost_s = 1.0;
  const Vec3 accel(0.3, -0.2, 0.1);
  StateEstimator unbiased(f, kDt);
  EXPECT_EQ(unbiased.imu_bias(), Vec3::Zero());
  const VehicleState q = unbiased.Estimate(At(1.0, Vec3::Zero()), accel);  // lost at 1 s
  EXPECT_GT(q.odom_age_s, 0.0);
  EXPECT_TRUE(q.has_imu);
  EXPECT_EQ(q.imu_accel, accel);
  // The bias is one draw per mission of std imu_bias_m_s2 per axis: over 400 seeds its mean
  // square is 3 std^2, and every reading of a mission carries the same bias.
  f.estimate.imu_bias_m_s2 = 0.02;
  double sum_sq = 0.0;
  for (int r = 0; r < 400; ++r) {
    f.seed = static_cast<uint64_t>(r + 1);
    StateEstimator e(f, kDt);
    const Vec3 b = e.imu_bias();
    sum_sq += b.squaredNorm();
    EXPECT_NEAR((e.Estimate(At(0.1, Vec3::Zero()), accel).imu_accel - accel - b).norm(), 0, 1e-15);
    EXPECT_NEAR((e.Estimate(At(0.9, Vec3::Zero()), accel).imu_accel - accel - b).norm(), 0, 1e-15);
  }
  EXPECT_NEAR(sum_sq / 400, 3 * 0.02 * 0.02, 0.15 * 3 * 0.02 * 0.02);
}

TEST(Disturbance, ActuatorLagIsFirstOrder) {
  FaultOptions f;
  f.actuator_lag_s = 0.1;
  Disturbance d(f, kDt);
  Vec3 a = Vec3::Zero();
  for (int k = 0; k < 5; ++k) a = d.Apply(Vec3(1, 0, 0), k * kDt);  // 0.1 s: one time constant
  EXPECT_NEAR(a.x(), 1.0 - std::exp(-1.0), 1e-12);
  FaultOptions none;
  Disturbance exact(none, kDt);
  EXPECT_EQ(exact.Apply(Vec3(0.3, -0.2, 0.1), 0.0), Vec3(0.3, -0.2, 0.1));
}

TEST(Disturbance, GustsStayWithinTheirPeakAndAreSeeded) {
  FaultOptions f;
  f.gust_accel_m_s2 = 0.5;
  f.gust_rate_hz = 0.5;
  f.gust_duration_s = 1.0;
  Disturbance d(f, kDt), again(f, kDt);
  double peak = 0.0, windy = 0.0;
  for (int k = 0; k < 50000; ++k) {  // 1000 s
    const double t = k * kDt;
    const Vec3 a = d.Apply(Vec3::Zero(), t);
    EXPECT_EQ(a, again.Apply(Vec3::Zero(), t));
    peak = std::max(peak, a.norm());
    if (a.norm() > 0) windy += kDt;
  }
  EXPECT_LE(peak, 0.5);
  EXPECT_GT(peak, 0.4);  // some of the ~330 gusts come near the peak
  // Gusts of 1 s arrive 2 s apart on average after the previous one ends: windy a third of the
  // time.
  EXPECT_NEAR(windy / 1000.0, 1.0 / 3.0, 0.06);
}

TEST(MovingObstacle, WalksBackAndForthAndOccludesRays) {
  FaultOptions f;
  f.person_speed_m_s = 1.0;
  f.person_path = {Vec2(1, 1), Vec2(4, 1)};
  MovingObstacle m(f);
  ASSERT_TRUE(m.active());
  const Vec3 far(10, 10, 1);
  for (int k = 0; k < 100; ++k) m.Step(kDt, far);  // 2 s
  EXPECT_NEAR(m.position().x(), 3.0, 1e-9);
  for (int k = 0; k < 100; ++k) m.Step(kDt, far);  // 4 s: 3 m out, 1 m back
  EXPECT_NEAR(m.position().x(), 3.0, 1e-9);
  EXPECT_NEAR(m.Clearance(Vec3(3.0, 1.0, 2.8)), 1.0, 1e-9);  // 1 m above the 1.8 m box
  Scan scan;
  scan.origin = Vec3(3.0, 5.0, 1.0);
  scan.points = {Vec3(3.0, -3.0, 1.0), Vec3(6.0, 5.0, 1.0)};
  scan.hit = {0, 0};
  m.Occlude(&scan);
  EXPECT_NEAR(scan.points[0].y(), 1.25, 1e-9);  // the box's far side from the sensor: y = 1.25
  EXPECT_EQ(scan.hit[0], 1);
  EXPECT_EQ(scan.points[1], Vec3(6.0, 5.0, 1.0));  // away from the box: unchanged
  EXPECT_EQ(scan.hit[1], 0);
}

TEST(MovingObstacle, CountsACollisionInTheTrueWorldAndYields) {
  const Scene room = test::WithStart(test::RectRoom(8, 6), Vec3(4, 3, 1));
  SimOptions o;
  o.faults.person_speed_m_s = 1.0;
  o.faults.person_path = {Vec2(1, 3), Vec2(7, 3)};
  DropSink sink;
  {
    SimVehicle v(room, o);  // hovering in the person's way
    v.Start(&sink);
    for (int k = 0; k < 250; ++k) v.Step(Vec3::Zero(), 0.0, k % 5 == 0, &sink);
    EXPECT_EQ(v.collisions(), 1);
    EXPECT_LT(v.min_person_distance_m(), 0.0);  // walked through the UAV
  }
  o.faults.person_yield_m = 1.0;
  SimVehicle v(room, o);
  v.Start(&sink);
  for (int k = 0; k < 250; ++k) v.Step(Vec3::Zero(), 0.0, k % 5 == 0, &sink);
  EXPECT_EQ(v.collisions(), 0);
  EXPECT_GE(v.min_person_distance_m(), 1.0);  // waits within a step of 1 m
  EXPECT_LT(v.min_person_distance_m(), 1.0 + 1.0 * kDt + 1e-9);
}

// A 12 x 6 m room, three viewpoints along it.
Scene Hall() { return test::WithStart(test::RectRoom(12, 6), Vec3(1.0, 3.0, 1.0)); }

Plan HallPlan(const Scene& s) {
  Plan plan;
  plan.method = "test";
  plan.path = {s.start, Vec3(4, 3, 1), Vec3(8, 3, 1), Vec3(11, 3, 1)};
  plan.viewpoints = {Vp(0, Vec3(4, 3, 1)), Vp(1, Vec3(8, 3, 1)), Vp(2, Vec3(11, 3, 1))};
  return plan;
}

// The true speed of the run's samples in [from, to] s, at most.
double MaxSpeed(const Run& run, double from, double to) {
  double v = 0.0;
  for (const TrajectorySample& q : run.trajectory) {
    if (q.t >= from && q.t <= to) v = std::max(v, q.v.norm());
  }
  return v;
}

TEST(LinkWatch, SensorDropoutBrakesAndHoldsThenTheMissionGoesOn) {
  const Scene s = Hall();
  SimOptions o;
  const SimResult clean = RunMission(s, HallPlan(s), o);
  EXPECT_EQ(clean.link_holds, 0);
  o.faults.lidar_dropout_at_s = 3.0;
  o.faults.lidar_dropout_s = 2.0;
  o.faults.depth_dropout_at_s = 3.0;
  o.faults.depth_dropout_s = 2.0;
  const SimResult r = RunMission(s, HallPlan(s), o);
  EXPECT_EQ(r.run.visits.size(), 3u);
  EXPECT_TRUE(r.unreachable.empty());
  EXPECT_EQ(r.collisions, 0);
  EXPECT_EQ(r.link_holds, 1);
  // Held from 0.3 s after the depth camera's last image (2.8 s; 5 Hz) until the first scans
  // after the window (5.0 s).
  EXPECT_NEAR(r.link_hold_s, 5.0 - 3.1, 0.05);
  // Braked from the flight's speed (cluster flight's, near v_max) to rest within 1.5 s, then
  // still.
  EXPECT_GT(MaxSpeed(clean.run, 3.2, 3.2), 0.8);
  EXPECT_LT(MaxSpeed(r.run, 4.6, 5.0), 0.05);
  EXPECT_GT(r.sim_time_s, clean.sim_time_s + 1.0);  // the hold costs time
  EXPECT_TRUE(r.stop_reason.empty());
}

TEST(LinkWatch, ShortOdometryLossHoldsLongLossLandsInPlace) {
  const Scene s = Hall();
  SimOptions o;
  o.faults.odom_lost_at_s = 3.0;
  o.faults.odom_lost_s = 2.0;
  const SimResult held = RunMission(s, HallPlan(s), o);
  // Every viewpoint visited, with the replacements repair planned for views the frozen
  // estimate's misregistered scans seem to block.
  EXPECT_TRUE(held.unreachable.empty());
  EXPECT_EQ(held.run.visits.size(), 3u + held.replacements.size());
  EXPECT_EQ(held.link_holds, 1);
  EXPECT_TRUE(held.stop_reason.empty());
  EXPECT_EQ(held.collisions, 0);

  o.faults.odom_lost_s = 60.0;
  const SimResult landed = RunMission(s, HallPlan(s), o);
  EXPECT_EQ(landed.collisions, 0);
  ASSERT_FALSE(landed.stop_reason.empty());
  EXPECT_EQ(landed.stop_reason.rfind("odometry lost for more than 5 s: landed in place at (", 0),
            0u)
      << landed.stop_reason;
  EXPECT_EQ(landed.run.metrics["stop_reason"], landed.stop_reason);
  ASSERT_FALSE(landed.unreachable.empty());
  for (const Unreachable& u : landed.unreachable) EXPECT_EQ(u.reason, landed.stop_reason);
  // Down to the UAV radius and the margin over the floor, as the downward range sensor measures
  // it while blind, at rest, well before the time limit.
  const TrajectorySample& end = landed.run.trajectory.back();
  EXPECT_NEAR(end.p.z(), o.uav.radius_m + 0.05, 0.03);
  EXPECT_LT(end.v.norm(), 0.1);
  EXPECT_LT(landed.sim_time_s, 3.0 + 5.0 + 10.0);
  EXPECT_FALSE(landed.timed_out);
}

TEST(Faults, WindLagAndDriftFlyWithoutCollisionsAndCountOnTheTrueState) {
  const Scene s = Hall();
  SimOptions o;
  o.faults.gust_accel_m_s2 = 0.6;
  o.faults.gust_rate_hz = 0.5;
  o.faults.actuator_lag_s = 0.1;
  o.faults.estimate.position_noise_m = 0.01;
  o.faults.estimate.velocity_noise_m_s = 0.02;
  o.faults.estimate.drift_m_per_sqrt_s = 0.01;
  const SimResult r = RunMission(s, HallPlan(s), o);
  EXPECT_EQ(r.run.visits.size(), 3u);
  EXPECT_EQ(r.collisions, 0);
  // The run's trajectory is the true one: it starts at the true start and moves smoothly (the
  // noisy estimate jumps by centimetres between samples at rest).
  EXPECT_EQ(r.run.trajectory.front().p, s.start);
  for (size_t k = 1; k < r.run.trajectory.size(); ++k) {
    const TrajectorySample& a = r.run.trajectory[k - 1];
    const TrajectorySample& b = r.run.trajectory[k];
    EXPECT_LE((b.p - a.p).norm(), 1.1 * (b.t - a.t) + 1e-9) << b.t;
  }
}

// The person walks past a hovering UAV; each voxel the log-odds map held occupied on the person
// must be free again (seen through by later rays) soon after the person left it. The figure is
// in simulated seconds, the same on every machine.
TEST(MovingObstacle, TheLiveLogOddsMapClearsTheVoxelsThePersonLeft) {
  const Scene room = test::WithStart(test::RectRoom(10, 8), Vec3(5, 2, 1));
  SimOptions o;
  o.faults.person_speed_m_s = 1.2;
  o.faults.person_path = {Vec2(2, 5), Vec2(8, 5)};
  SimVehicle v(room, o);
  LiveMaps maps(room, o);
  v.Start(&maps);
  const VoxelMap& m = maps.map();
  // Per voxel: the last time it lay in the person's box, and whether it was ever occupied.
  std::map<std::tuple<int, int, int>, double> left_at;
  std::map<std::tuple<int, int, int>, double> cleared_after;
  const int steps = 250;  // 5 s: once along the path
  for (int k = 1; k <= steps; ++k) {
    v.Step(Vec3::Zero(), kPi / 2, k % 5 == 0, &maps);
    const double t = k * kDt;
    const Aabb3 b = v.person().box();
    for (double x = b.min.x(); x <= b.max.x(); x += 0.05) {
      for (double y = b.min.y(); y <= b.max.y(); y += 0.05) {
        for (double z = 0.3; z <= 1.7; z += 0.1) {
          const Vec3i i = m.IndexOf(Vec3(x, y, z));
          left_at[{i.x(), i.y(), i.z()}] = t;
        }
      }
    }
    for (const auto& [key, at] : left_at) {
      const Vec3i i(std::get<0>(key), std::get<1>(key), std::get<2>(key));
      if (at < t && m.StateAt(i) != VoxelState::kOccupied && !cleared_after.count(key)) {
        cleared_after[key] = t - at;
      }
    }
  }
  // Voxels left at least 1.5 s before the end: all but a few that no later ray crosses are
  // cleared, the slowest within 1.5 s.
  double slowest = 0.0;
  int checked = 0, stuck = 0;
  for (const auto& [key, at] : left_at) {
    if (at > steps * kDt - 1.5) continue;
    const Vec3i i(std::get<0>(key), std::get<1>(key), std::get<2>(key));
    ++checked;
    stuck += m.StateAt(i) == VoxelState::kOccupied ? 1 : 0;
    if (cleared_after.count(key)) slowest = std::max(slowest, cleared_after[key]);
  }
  EXPECT_GT(checked, 1000);
  EXPECT_LT(stuck, checked / 100);
  EXPECT_LT(slowest, 1.5);
  std::cout << "slowest clearing of a voxel the person left: " << slowest << " s; " << stuck
            << " of " << checked << " still occupied\n";
}

}  // namespace
}  // namespace asip
