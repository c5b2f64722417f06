// The vehicle seam: the true world's double integrator and yaw-rate limit by hand, and
// FlyMission with a vehicle that forwards to the true world flies as RunMission does, reports
// its progress, and ends with an operator's stop reason.
#include "sim/vehicle.h"

#include <gtest/gtest.h>

#include "sim/mission.h"
#include "sim/sim_vehicle.h"
#include "testing/scenes.h"

namespace asip {
namespace {

using test::Vp;

class CountingSink : public ScanSink {
 public:
  void Insert(const Scan& /*scan*/, Sensor sensor) override { ++count[static_cast<int>(sensor)]; }
  int count[3] = {0, 0, 0};
};

TEST(SimVehicle, IntegratesTheDoubleIntegratorAndTheYawRateLimit) {
  const Scene room = test::WithStart(test::RectRoom(8, 6), Vec3(2, 3, 1));
  SimOptions o;
  o.uav.yaw_rate_max_rad_s = 0.5;
  SimVehicle v(room, o);
  CountingSink sink;
  v.Start(&sink);
  EXPECT_EQ(sink.count[0], 1);                               // the first LiDAR look
  const int steps = static_cast<int>(o.control.physics_hz);  // 1 s
  for (int k = 0; k < steps; ++k) v.Step(Vec3(1, 0, 0), 2.0, k % 5 == 0, &sink);
  const VehicleState s = v.state();
  EXPECT_NEAR(s.t, 1.0, 1e-12);
  EXPECT_NEAR(s.p.x(), 2.0 + 0.5, 1e-9);  // x = a t^2 / 2
  EXPECT_NEAR(s.v.x(), 1.0, 1e-9);
  EXPECT_NEAR(s.yaw, 0.5, 1e-9);  // 1 s at 0.5 rad/s toward 2 rad
  EXPECT_EQ(sink.count[0], 1 + static_cast<int>(o.sensors.lidar_hz));
  EXPECT_EQ(v.collisions(), 0);
  // The true clearance counts walls (the floor and ceiling only when crossed): the x = 0 wall
  // after the first step.
  const double dt = 1.0 / o.control.physics_hz;
  EXPECT_NEAR(v.min_clearance_m(), 2.0 + 0.5 * dt * dt, 1e-9);
}

// The true world behind a forwarding vehicle that can be told to stop after some steps.
class Forwarding : public Vehicle {
 public:
  Forwarding(const Scene& truth, const SimOptions& o, int stop_after)
      : inner_(truth, o), stop_after_(stop_after) {}
  VehicleState state() const override { return inner_.state(); }
  void Start(ScanSink* sink) override { inner_.Start(sink); }
  void Step(const Vec3& a, double yaw_goal, bool control, ScanSink* sink) override {
    inner_.Step(a, yaw_goal, control, sink);
    ++steps_;
  }
  std::string StopReason() const override {
    return stop_after_ >= 0 && steps_ >= stop_after_ ? "aborted by the operator" : "";
  }

 private:
  SimVehicle inner_;
  int stop_after_;
  int steps_ = 0;
};

Plan TwoViewpoints(const Scene& room) {
  Plan plan;
  plan.method = "test";
  plan.path = {StartOf(room), Vec3(4, 3, 1), Vec3(6, 3, 1)};
  plan.viewpoints = {Vp(0, Vec3(4, 3, 1)), Vp(1, Vec3(6, 3, 1), kPi / 2)};
  return plan;
}

TEST(FlyMission, FliesAsRunMissionWithTheTrueWorldBehindTheSeam) {
  const Scene room = test::WithStart(test::RectRoom(8, 6), Vec3(2, 3, 1));
  const Plan plan = TwoViewpoints(room);
  SimOptions o;
  std::vector<FlightProgress> seen;
  o.observer = [&seen](const FlightProgress& p) { seen.push_back(p); };
  const SimResult in_process = RunMission(room, plan, o);
  const size_t periods = seen.size();
  Forwarding vehicle(room, o, -1);
  const SimResult forwarded = FlyMission(room, plan, o, &vehicle);
  ASSERT_EQ(forwarded.run.trajectory.size(), in_process.run.trajectory.size());
  for (size_t k = 0; k < in_process.run.trajectory.size(); ++k) {
    EXPECT_EQ(forwarded.run.trajectory[k].p, in_process.run.trajectory[k].p) << k;
  }
  ASSERT_EQ(forwarded.run.visits.size(), 2u);
  // The observer: every control period, the viewpoint index rising, the visits counted.
  ASSERT_EQ(seen.size(), 2 * periods);
  EXPECT_EQ(seen.front().viewpoint, 0);
  EXPECT_EQ(seen.front().visited, 0);
  EXPECT_EQ(seen.front().viewpoints, 2);
  EXPECT_EQ(seen[periods - 1].viewpoint, 1);
  EXPECT_EQ(seen[periods - 1].visited, 1);
}

TEST(FlyMission, AnOperatorsStopSkipsTheRestWithItsReason) {
  const Scene room = test::WithStart(test::RectRoom(8, 6), Vec3(2, 3, 1));
  const Plan plan = TwoViewpoints(room);
  SimOptions o;
  Forwarding vehicle(room, o, 10);
  const SimResult r = FlyMission(room, plan, o, &vehicle);
  EXPECT_TRUE(r.run.visits.empty());
  ASSERT_EQ(r.unreachable.size(), 2u);
  EXPECT_EQ(r.unreachable[1].reason, "aborted by the operator");
  EXPECT_NEAR(r.sim_time_s, 10 / o.control.physics_hz, 1e-12);
}

}  // namespace
}  // namespace asip
