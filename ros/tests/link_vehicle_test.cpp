// The link vehicle against a simulated clock and a simulated far end (the true world behind a
// setpoint tracker, as the simulator node runs it): the mission flies as in process, stale
// odometry brakes and holds until it returns, a pause holds, an abort ends the mission.
#include "link_vehicle.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "setpoint_tracking.h"
#include "sim/mission.h"
#include "sim/sim_vehicle.h"
#include "testing/scenes.h"

namespace asip::ros1 {
namespace {

using test::Vp;

// The far end: the true world stepped by the clock, odometry at every physics step (except in
// a blackout), scans as they are taken, each setpoint tracked and answered with odometry.
class FarEnd : public LinkClock, public ScanSink {
 public:
  FarEnd(const Scene& truth, const SimOptions& o)
      : world_(truth, o), tracker_({o.control.control_hz, o.uav.a_max_m_s2, 0.5, 0.1}) {}

  void Attach(LinkVehicle* link) {
    link_ = link;
    world_.Start(this);
    Feed();
  }
  void Blackout(double from, double to) {
    blackout_from_ = from;
    blackout_to_ = to;
  }
  // What the operator does at a given time.
  std::function<void(double)> at_step;

  double Now() override { return world_.state().t; }
  void SleepUntil(double t) override {
    const double dt = 1.0 / 50.0;
    while (world_.state().t + 0.5 * dt <= t) {
      const VehicleState s = world_.state();
      world_.Step(tracker_.Acceleration(s, s.t), tracker_.yaw_goal(s), false, this);
      Feed();
      if (at_step) at_step(world_.state().t);
    }
  }
  void Insert(const Scan& scan, Sensor sensor) override {
    link_->OnScan(scan, sensor, world_.state().t);
  }
  void Publish(const Setpoint& sp) {
    ++setpoints_;
    if (sp.hold) ++holds_;
    tracker_.OnSetpoint(sp, world_.state(), world_.state().t);
    Feed();  // the answer to the setpoint
  }

  const SimVehicle& world() const { return world_; }
  int setpoints() const { return setpoints_; }
  int holds() const { return holds_; }

 private:
  void Feed() {
    const double t = world_.state().t;
    if (t >= blackout_from_ && t < blackout_to_) return;
    link_->OnOdometry(world_.state(), t);
  }

  SimVehicle world_;
  SetpointTracker tracker_;
  LinkVehicle* link_ = nullptr;
  double blackout_from_ = -1.0, blackout_to_ = -1.0;
  int setpoints_ = 0, holds_ = 0;
};

struct Loop {
  Loop(const Scene& truth, const SimOptions& o)
      : far(truth, o),
        link({o.control.physics_hz, o.control.control_hz, 0.3, 0.5, o.uav.a_max_m_s2}, &far,
             [this](const Setpoint& sp) { far.Publish(sp); }) {
    far.Attach(&link);
  }
  FarEnd far;
  LinkVehicle link;
};

Scene Room() { return test::WithStart(test::RectRoom(8, 6), Vec3(2, 3, 1)); }

Plan ThreeViewpoints(const Scene& room) {
  Plan plan;
  plan.method = "test";
  plan.path = {StartOf(room), Vec3(4, 3, 1), Vec3(6, 3, 1), Vec3(6, 4.5, 1.5)};
  plan.viewpoints = {Vp(0, Vec3(4, 3, 1)), Vp(1, Vec3(6, 3, 1), kPi / 2),
                     Vp(2, Vec3(6, 4.5, 1.5), kPi)};
  return plan;
}

SimOptions StopMode() {
  SimOptions o;
  o.control.execution = ExecutionMode::kStop;
  o.view.adaptation = ViewAdaptation::kNominal;
  return o;
}

// With one heading throughout, the far end flies the planner's inputs exactly: the same
// trajectory as in process.
TEST(LinkVehicle, FliesAsInProcessWhenTheLinkIsPerfect) {
  const Scene room = Room();
  Plan plan = ThreeViewpoints(room);
  for (Viewpoint& vp : plan.viewpoints) vp.yaw = 0.0;
  const SimOptions o = StopMode();
  const SimResult in_process = RunMission(room, plan, o);
  Loop loop(room, o);
  const SimResult linked = FlyMission(room, plan, o, &loop.link);
  ASSERT_EQ(linked.run.visits.size(), 3u);
  ASSERT_EQ(linked.run.trajectory.size(), in_process.run.trajectory.size());
  for (size_t k = 0; k < linked.run.trajectory.size(); ++k) {
    ASSERT_LT((linked.run.trajectory[k].p - in_process.run.trajectory[k].p).norm(), 1e-9) << k;
  }
  EXPECT_EQ(loop.far.world().collisions(), 0);
  const LinkStats st = loop.link.stats();
  // One setpoint per control period (and one where a leg starts between them), each answered
  // at once.
  EXPECT_GE(st.setpoints, std::floor(linked.sim_time_s * o.control.control_hz));
  EXPECT_LE(st.setpoints, std::ceil(linked.sim_time_s * o.control.control_hz) + 3);
  EXPECT_EQ(st.round_trip_s.size(), static_cast<size_t>(st.setpoints));
  EXPECT_EQ(loop.far.holds(), 0);
}

// Headings go out at the control rate only, so a new viewpoint's heading starts turning up to a
// control period late: the mission lasts about as long.
TEST(LinkVehicle, HeadingsAtTheControlRateCostLittle) {
  const Scene room = Room();
  const Plan plan = ThreeViewpoints(room);
  for (const ExecutionMode mode : {ExecutionMode::kStop, ExecutionMode::kClusters}) {
    SimOptions o;
    o.control.execution = mode;
    const SimResult in_process = RunMission(room, plan, o);
    Loop loop(room, o);
    const SimResult linked = FlyMission(room, plan, o, &loop.link);
    EXPECT_EQ(linked.run.visits.size(), 3u);
    EXPECT_NEAR(linked.sim_time_s, in_process.sim_time_s, 0.02 * in_process.sim_time_s);
    EXPECT_EQ(loop.far.world().collisions(), 0);
  }
}

TEST(LinkVehicle, StaleOdometryBrakesAndHoldsThenTheMissionCompletes) {
  const Scene room = Room();
  const Plan plan = ThreeViewpoints(room);
  const SimOptions o = StopMode();
  Loop loop(room, o);
  loop.far.Blackout(2.0, 3.0);
  std::string seen_reason;
  LinkState seen_state = LinkState::kIdle;
  loop.far.at_step = [&](double t) {
    if (t > 2.6 && seen_reason.empty()) {
      seen_reason = loop.link.reason();
      seen_state = loop.link.link_state();
    }
  };
  const SimResult r = FlyMission(room, plan, o, &loop.link);
  EXPECT_EQ(seen_state, LinkState::kHolding);
  EXPECT_EQ(seen_reason.rfind("odometry is 0.", 0), 0u) << seen_reason;
  EXPECT_NE(seen_reason.find("s old (limit 0.3 s)"), std::string::npos) << seen_reason;
  // Holding setpoints for the 0.7 s past the timeout, at the control rate.
  EXPECT_NEAR(loop.far.holds(), 0.7 * o.control.control_hz, 2.0);
  EXPECT_EQ(r.run.visits.size(), 3u);
  EXPECT_TRUE(r.unreachable.empty());
  EXPECT_EQ(loop.far.world().collisions(), 0);
  EXPECT_EQ(loop.link.link_state(), LinkState::kFlying);
}

TEST(LinkVehicle, PauseHoldsAndAbortEndsTheMission) {
  const Scene room = Room();
  const Plan plan = ThreeViewpoints(room);
  const SimOptions o = StopMode();
  Loop loop(room, o);
  double speed_in_pause = -1.0;
  loop.far.at_step = [&](double t) {
    if (std::abs(t - 1.5) < 1e-6) loop.link.Pause();
    if (std::abs(t - 3.4) < 1e-6) speed_in_pause = loop.far.world().state().v.norm();
    if (std::abs(t - 3.5) < 1e-6) loop.link.Resume();
    if (std::abs(t - 5.0) < 1e-6) loop.link.Abort();
  };
  const SimResult r = FlyMission(room, plan, o, &loop.link);
  loop.link.Finish();
  EXPECT_LT(speed_in_pause, 0.01);  // braked and held
  EXPECT_EQ(loop.link.link_state(), LinkState::kAborted);
  ASSERT_FALSE(r.unreachable.empty());
  EXPECT_EQ(r.unreachable.back().reason, "mission aborted by the operator");
  EXPECT_NEAR(r.sim_time_s, 5.0, 0.05);
}

TEST(SetpointTracker, ReachesTheSetpointStateAndBrakesWithoutSetpoints) {
  SetpointTracker tr({10.0, 2.0, 0.5, 0.1});
  VehicleState s;
  s.v = Vec3(1, 0, 0);
  Setpoint sp;
  const Vec3 a(0.5, -0.2, 0.1);
  sp.p = s.p + s.v * 0.1 + 0.5 * a * 0.01;
  sp.v = s.v + a * 0.1;
  tr.OnSetpoint(sp, s, 0.0);
  EXPECT_LT((tr.Acceleration(s, 0.05) - a).norm(), 1e-12);
  EXPECT_LT((tr.Acceleration(s, 0.6) - Vec3(-2, 0, 0)).norm(), 1e-12);  // -v/T, clamped
  // Received 30 ms after its stamp, by a vehicle that moved under that input meanwhile: the
  // same input (the latency is compensated).
  VehicleState later = s;
  const double d = 0.03;
  later.p = s.p + s.v * d + 0.5 * a * d * d;
  later.v = s.v + a * d;
  tr.OnSetpoint(sp, later, d);
  EXPECT_LT((tr.Acceleration(later, d) - a).norm(), 1e-9);
}

}  // namespace
}  // namespace asip::ros1
