// Tests of the MPC in closed loop on the double integrator: tracking a straight reference, the
// input and speed bounds at every step, stopping before a wall, and braking when a solve fails.
#include "local/mpc.h"

#include <gtest/gtest.h>

#include "local/bspline_optimizer.h"
#include "local/collision_field.h"

namespace asip {
namespace {

// Reference of constant velocity v from p0, starting at time t [s].
std::vector<MpcState> StraightReference(const Vec3& p0, const Vec3& v, double t, int n, double dt) {
  std::vector<MpcState> ref(n + 1);
  for (int k = 0; k <= n; ++k) {
    ref[k].p = p0 + v * (t + k * dt);
    ref[k].v = v;
  }
  return ref;
}

MpcState Step(const MpcState& x, const Vec3& a, double dt) {
  return {x.p + dt * x.v + 0.5 * dt * dt * a, x.v + dt * a};
}

const ShapeField kEmpty({}, {});

TEST(Mpc, RolloutAndBrakingByHand) {
  std::vector<Vec3> p, v;
  Rollout({Vec3(0, 0, 1), Vec3(1, 0, 0)}, {Vec3(-1, 0, 0), Vec3(-1, 0, 0)}, 0.1, &p, &v);
  ASSERT_EQ(p.size(), 3u);
  EXPECT_NEAR(p[1].x(), 0.1 - 0.005, 1e-12);
  EXPECT_NEAR(v[2].x(), 0.8, 1e-12);
  const std::vector<Vec3> b = BrakingInputs(Vec3(0.25, -1.0, 0), 12, 0.1, 1.0);
  EXPECT_NEAR(b[0].x(), -1.0, 1e-12);
  EXPECT_NEAR(b[2].x(), -0.5, 1e-12);  // only what is left of 0.25 m/s
  EXPECT_NEAR(b[3].x(), 0.0, 1e-12);
  EXPECT_NEAR(b[9].y(), 1.0, 1e-12);
  EXPECT_NEAR(b[10].y(), 0.0, 1e-12);
}

TEST(Mpc, TracksStraightReference) {
  MpcController mpc;
  const MpcOptions& o = mpc.options();
  const Vec3 v_ref(0.5, 0.2, 0.0);
  MpcState x{Vec3(0, 0, 1), Vec3::Zero()};
  double t = 0;
  for (int step = 0; step < 80; ++step, t += o.dt) {
    const MpcSolution s =
        mpc.Solve(x, StraightReference(Vec3(0, 0, 1), v_ref, t, o.horizon, o.dt), kEmpty);
    ASSERT_EQ(s.status, MpcStatus::kSolved) << "step " << step;
    ASSERT_EQ(s.a.size(), static_cast<size_t>(o.horizon));
    ASSERT_EQ(s.p.size(), static_cast<size_t>(o.horizon + 1));
    x = Step(x, s.a.front(), o.dt);
  }
  EXPECT_LT((x.p - (Vec3(0, 0, 1) + v_ref * t)).norm(), 0.05);
  EXPECT_LT((x.v - v_ref).norm(), 0.02);
}

TEST(Mpc, RespectsInputAndSpeedBoundsAtEveryStep) {
  MpcController mpc;
  const MpcOptions& o = mpc.options();
  const UavLimits& uav = mpc.uav();
  MpcState x{Vec3(0, 0, 1), Vec3(0, -0.5, 0)};
  std::vector<MpcState> far(o.horizon + 1);
  for (auto& r : far) r.p = Vec3(20, 15, 3);  // far away: the bounds must bind
  int warm_iterations = 0;
  for (int step = 0; step < 60; ++step) {
    const MpcSolution s = mpc.Solve(x, far, kEmpty);
    ASSERT_EQ(s.status, MpcStatus::kSolved)
        << "step " << step << " " << ToString(s.qp_status) << " " << s.qp_iterations;
    for (int k = 0; k < o.horizon; ++k) {
      EXPECT_LE(s.a[k].cwiseAbs().maxCoeff(), uav.a_max_m_s2 + 1e-12) << step << " " << k;
    }
    for (int k = 0; k <= o.horizon; ++k) {
      EXPECT_LE(s.v[k].cwiseAbs().maxCoeff(), uav.v_max_m_s + 0.01) << step << " " << k;
    }
    if (step > 0) warm_iterations = std::max(warm_iterations, s.qp_iterations);
    x = Step(x, s.a.front(), o.dt);
    EXPECT_LE(x.v.norm(), uav.v_max_m_s * 1.02) << "speed along the motion, step " << step;
  }
  EXPECT_GT(x.v.norm(), 0.9 * uav.v_max_m_s);  // it does fly at the limit
  EXPECT_LT(warm_iterations, o.qp.max_iterations);
}

TEST(Mpc, StopsBeforeWall) {
  // The reference flies straight through a wall at x = 3.
  const ShapeField wall({{Vec3(3.0, -3, 0), Vec3(3.2, 3, 3)}}, {}, 0.1);
  MpcController mpc;
  const MpcOptions& o = mpc.options();
  const UavLimits& uav = mpc.uav();
  MpcState x{Vec3(0, 0, 1), Vec3(0.5, 0, 0)};
  double t = 0;
  int planes = 0;
  for (int step = 0; step < 100; ++step, t += o.dt) {
    const MpcSolution s = mpc.Solve(
        x, StraightReference(Vec3(0.5 * 0.0, 0, 1), Vec3(1, 0, 0), t, o.horizon, o.dt), wall);
    EXPECT_NE(s.status, MpcStatus::kBraking)
        << "step " << step << " " << ToString(s.qp_status) << " " << s.qp_iterations << " at "
        << x.p.transpose() << " v " << x.v.transpose();
    planes = std::max(planes, s.num_planes);
    x = Step(x, s.a.front(), o.dt);
    ASSERT_GE(wall.Distance(x.p), uav.radius_m) << "step " << step << " at " << x.p.transpose();
  }
  EXPECT_GT(planes, 0);
  EXPECT_GT(x.p.x(), 2.0);      // it did approach the wall
  EXPECT_LT(x.v.norm(), 0.05);  // and came to a stop
}

TEST(Mpc, KeepsPreviousThenBrakesWhenSolvesFail) {
  MpcOptions o;
  o.qp.max_iterations = 1;  // every QP fails
  MpcController mpc({}, o);
  MpcState x{Vec3(0, 0, 1), Vec3(1, 0, 0)};
  const auto ref = StraightReference(Vec3(2, 1, 1), Vec3::Zero(), 0, o.horizon, o.dt);
  // No previous solution: brake at a_max along -x until at rest.
  const MpcSolution first = mpc.Solve(x, ref, kEmpty);
  EXPECT_EQ(first.status, MpcStatus::kBraking);
  EXPECT_NE(first.qp_status, QpStatus::kSolved);
  EXPECT_NEAR(first.a[0].x(), -1.0, 1e-12);
  EXPECT_NEAR(first.v.back().norm(), 0.0, 1e-12);
  // The previous (braking) trajectory is still free: kept.
  x = Step(x, first.a.front(), o.dt);
  const MpcSolution second = mpc.Solve(x, ref, kEmpty);
  EXPECT_EQ(second.status, MpcStatus::kKeptPrevious);
  EXPECT_LT((second.p[1] - first.p[2]).norm(), 1e-12);
  // An obstacle appears on the kept trajectory: brake.
  x = Step(x, second.a.front(), o.dt);
  const ShapeField box({{Vec3(0.3, -0.2, 0.8), Vec3(0.5, 0.2, 1.2)}}, {});
  const MpcSolution third = mpc.Solve(x, ref, box);
  EXPECT_EQ(third.status, MpcStatus::kBraking);
}

TEST(Mpc, FliesStaticPlanPastObstacles) {
  // The static planner's cluster trajectory, tracked in closed loop: clear of every obstacle,
  // within the bounds, and at rest near the last viewpoint at the end.
  std::vector<Vec3> vps;
  for (int i = 0; i < 10; ++i) vps.push_back(Vec3(1.0 * i, 0.8 * (i % 2), 1.5));
  const ShapeField field(
      {{Vec3(-1, 2.0, 0), Vec3(11, 2.2, 3)}, {Vec3(4.3, -0.1, 0), Vec3(4.7, 0.3, 2.5)}}, {});
  const StaticPlanResult plan = PlanStaticTrajectory(vps, field);
  ASSERT_EQ(plan.status, StaticPlanStatus::kOptimized);
  MpcController mpc;
  const MpcOptions& o = mpc.options();
  const UavLimits& uav = mpc.uav();
  MpcState x{vps.front(), Vec3::Zero()};
  double min_clearance = 1e9;
  for (double t = 0; t < plan.trajectory->duration() + 2.0; t += o.dt) {
    const MpcSolution s =
        mpc.Solve(x, SampleReference(*plan.trajectory, t, o.horizon, o.dt), field);
    ASSERT_EQ(s.status, MpcStatus::kSolved) << "t = " << t;
    EXPECT_LE(s.a.front().cwiseAbs().maxCoeff(), uav.a_max_m_s2 + 1e-12);
    x = Step(x, s.a.front(), o.dt);
    EXPECT_LE(x.v.norm(), uav.v_max_m_s + 0.01) << "t = " << t;
    min_clearance = std::min(min_clearance, field.Distance(x.p));
  }
  EXPECT_GE(min_clearance, uav.radius_m);
  EXPECT_LT((x.p - vps.back()).norm(), 0.05);
  EXPECT_LT(x.v.norm(), 0.05);
}

TEST(Mpc, ReferenceFromSpline) {
  Eigen::Matrix3Xd c(3, 7);
  for (int i = 0; i < 7; ++i) c.col(i) = Vec3(std::clamp(i - 2, 0, 2), 0, 1);
  const UniformBSpline s(c, 0.5);
  const std::vector<MpcState> ref = SampleReference(s, 0.0, 20, 0.1);
  ASSERT_EQ(ref.size(), 21u);
  EXPECT_LT((ref[0].p - Vec3(0, 0, 1)).norm(), 1e-12);
  EXPECT_LT((ref[10].p - s.Evaluate(1.0)).norm(), 1e-12);
  EXPECT_LT((ref[10].v - s.Derivative().Evaluate(1.0)).norm(), 1e-12);
  EXPECT_LT((ref[20].p - Vec3(2, 0, 1)).norm(), 1e-12);  // past the end: at rest at the goal
  EXPECT_LT(ref[20].v.norm(), 1e-12);
}

TEST(Mpc, BadInputThrows) {
  MpcOptions o;
  o.horizon = 0;
  EXPECT_THROW(MpcController(UavLimits{}, o), std::invalid_argument);
  MpcController mpc;
  EXPECT_THROW(mpc.Solve({}, std::vector<MpcState>(3), kEmpty), std::invalid_argument);
}

}  // namespace
}  // namespace asip
