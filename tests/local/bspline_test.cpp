// Tests of the B-spline, its cost terms and the static planner: evaluation against the basis
// matrix by hand, derivatives and every gradient against finite differences, optimisation.
#include "local/bspline.h"

#include <gtest/gtest.h>

#include <random>

#include "local/bspline_costs.h"
#include "local/bspline_optimizer.h"
#include "local/collision_field.h"
#include "local/grid_search.h"

namespace asip {
namespace {

Eigen::Matrix3Xd RandomPoints(int n, uint32_t seed, double scale = 2.0) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-scale, scale);
  Eigen::Matrix3Xd p(3, n);
  for (int i = 0; i < n; ++i) p.col(i) = Vec3(u(gen), u(gen), u(gen));
  return p;
}

TEST(UniformBSpline, CubicMatchesBasisMatrixByHand) {
  const Eigen::Matrix3Xd ctrl = RandomPoints(8, 1);
  const double dt = 0.4;
  const UniformBSpline s(ctrl, dt);
  EXPECT_EQ(s.num_segments(), 5);
  EXPECT_NEAR(s.duration(), 2.0, 1e-12);
  const Eigen::Matrix4d m = CubicBasisMatrix();
  for (double t : {0.0, 0.13, 0.4, 0.77, 1.2, 1.99, 2.0}) {
    const int i = std::min(static_cast<int>(t / dt), 4);
    const double u = t / dt - i;
    const Eigen::RowVector4d powers(1, u, u * u, u * u * u);
    const Vec3 expected = (powers * m * ctrl.middleCols(i, 4).transpose()).transpose();
    EXPECT_LT((s.Evaluate(t) - expected).norm(), 1e-12) << "t = " << t;
  }
  // The value at a knot is (P_i + 4 P_{i+1} + P_{i+2}) / 6.
  EXPECT_LT((s.Evaluate(0.8) - (ctrl.col(2) + 4 * ctrl.col(3) + ctrl.col(4)) / 6).norm(), 1e-12);
}

TEST(UniformBSpline, DerivativesMatchFiniteDifferences) {
  for (int degree : {2, 3, 4, 5}) {
    const UniformBSpline s(RandomPoints(10, 2 + degree), 0.3, degree);
    const UniformBSpline d1 = s.Derivative();
    const UniformBSpline d2 = d1.Derivative();
    EXPECT_EQ(d1.degree(), degree - 1);
    EXPECT_NEAR(d1.duration(), s.duration(), 1e-12);
    const double h = 1e-5;
    for (double t = 0.05; t < s.duration() - 0.05; t += 0.137) {
      const Vec3 fd1 = (s.Evaluate(t + h) - s.Evaluate(t - h)) / (2 * h);
      EXPECT_LT((d1.Evaluate(t) - fd1).norm(), 1e-6 * (1 + fd1.norm())) << degree << " " << t;
      const Vec3 fd2 = (d1.Evaluate(t + h) - d1.Evaluate(t - h)) / (2 * h);
      EXPECT_LT((d2.Evaluate(t) - fd2).norm(), 1e-5 * (1 + fd2.norm())) << degree << " " << t;
    }
  }
}

TEST(UniformBSpline, TripledEndsStartAndStopAtRest) {
  Eigen::Matrix3Xd ctrl = RandomPoints(9, 3);
  for (int c = 0; c < 3; ++c) {
    ctrl.col(c) = Vec3(1, 2, 3);
    ctrl.col(8 - c) = Vec3(-1, 0, 2);
  }
  const UniformBSpline s(ctrl, 0.25);
  EXPECT_LT((s.Evaluate(0) - Vec3(1, 2, 3)).norm(), 1e-12);
  EXPECT_LT((s.Evaluate(s.duration()) - Vec3(-1, 0, 2)).norm(), 1e-12);
  const UniformBSpline v = s.Derivative();
  const UniformBSpline a = v.Derivative();
  for (double t : {0.0, s.duration()}) {
    EXPECT_LT(v.Evaluate(t).norm(), 1e-12);
    EXPECT_LT(a.Evaluate(t).norm(), 1e-12);
  }
}

TEST(UniformBSpline, BadInputThrows) {
  EXPECT_THROW(UniformBSpline(RandomPoints(3, 1), 0.1, 3), std::invalid_argument);
  EXPECT_THROW(UniformBSpline(RandomPoints(5, 1), 0.0, 3), std::invalid_argument);
  EXPECT_THROW(UniformBSpline(RandomPoints(5, 1), 0.1, -1), std::invalid_argument);
}

TEST(CubicFit, RecoversSplineFromItsKnotSamples) {
  const UniformBSpline s(RandomPoints(11, 9), 0.4);
  const UniformBSpline v = s.Derivative(), a = v.Derivative();
  const double T = s.duration();
  const Eigen::Matrix3Xd c = CubicControlPointsFromSamples(
      s.KnotSamples(), 0.4, v.Evaluate(0), v.Evaluate(T), a.Evaluate(0), a.Evaluate(T));
  EXPECT_LT((c - s.control_points()).lpNorm<Eigen::Infinity>(), 1e-9);
}

TEST(CubicFit, FitsSmoothCurveWithEndDerivatives) {
  // c(t) = (0.6 t, sin t, 1) sampled every 0.5 s with its true end derivatives.
  std::vector<Vec3> samples;
  for (int i = 0; i <= 12; ++i) samples.push_back(Vec3(0.3 * i, std::sin(0.5 * i), 1.0));
  const Vec3 v0(0.6, 1.0, 0), v1(0.6, std::cos(6.0), 0), a1(0, -std::sin(6.0), 0);
  const double dt = 0.5;
  const UniformBSpline s(CubicControlPointsFromSamples(samples, dt, v0, v1, Vec3::Zero(), a1), dt);
  EXPECT_EQ(s.num_segments(), 12);
  const std::vector<Vec3> back = s.KnotSamples();
  ASSERT_EQ(back.size(), samples.size());
  for (size_t i = 0; i < samples.size(); ++i) EXPECT_LT((back[i] - samples[i]).norm(), 0.01);
  EXPECT_LT((s.Derivative().Evaluate(0) - v0).norm(), 0.02);
  EXPECT_LT((s.Evaluate(1.3) - Vec3(0.78, std::sin(1.3), 1)).norm(), 0.01);
}

TEST(TimeAllocation, TrapezoidalProfileByHand) {
  EXPECT_NEAR(TrapezoidalDuration(10.0, 1.0, 1.0), 11.0, 1e-12);  // 1 s up, 9 s cruise, 1 s down
  EXPECT_NEAR(TrapezoidalDuration(0.25, 1.0, 1.0), 1.0, 1e-12);   // triangular: peak 0.5 m/s
  const std::vector<double> s = TrapezoidalArcLengths(10.0, 1.0, 1.0, 0.5);
  ASSERT_EQ(s.size(), 23u);
  EXPECT_NEAR(s[1], 0.125, 1e-12);  // a t^2 / 2
  EXPECT_NEAR(s[4], 1.5, 1e-12);    // 0.5 m of ramp + 1 s at 1 m/s
  EXPECT_DOUBLE_EQ(s.back(), 10.0);
  for (size_t i = 1; i < s.size(); ++i) EXPECT_LE(s[i] - s[i - 1], 0.5 + 1e-12);
  const std::vector<Vec3> pts = PointsAtArcLengths({{0, 0, 0}, {1, 0, 0}, {1, 2, 0}}, {0.5, 2.0});
  EXPECT_LT((pts[0] - Vec3(0.5, 0, 0)).norm(), 1e-12);
  EXPECT_LT((pts[1] - Vec3(1, 1, 0)).norm(), 1e-12);
}

// Central finite-difference gradient of f over all control points.
template <typename F>
Eigen::Matrix3Xd NumericGradient(const Eigen::Matrix3Xd& x, F&& f, double h = 1e-6) {
  Eigen::Matrix3Xd g(3, x.cols());
  for (int c = 0; c < x.cols(); ++c) {
    for (int r = 0; r < 3; ++r) {
      Eigen::Matrix3Xd xp = x, xm = x;
      xp(r, c) += h;
      xm(r, c) -= h;
      g(r, c) = (f(xp) - f(xm)) / (2 * h);
    }
  }
  return g;
}

template <typename F>
void ExpectGradient(const Eigen::Matrix3Xd& x, F&& cost, const char* name) {
  Eigen::Matrix3Xd analytic = Eigen::Matrix3Xd::Zero(3, x.cols());
  const double value = cost(x, &analytic);
  const Eigen::Matrix3Xd numeric =
      NumericGradient(x, [&](const Eigen::Matrix3Xd& y) { return cost(y, nullptr); });
  EXPECT_GT(value, 0.0) << name << ": the test must exercise the term";
  EXPECT_LT((analytic - numeric).lpNorm<Eigen::Infinity>(), 1e-5 * (1 + numeric.norm()))
      << name << "\nanalytic\n"
      << analytic << "\nnumeric\n"
      << numeric;
}

TEST(BsplineCosts, AnalyticGradientsMatchFiniteDifferences) {
  const ShapeField field({{Vec3(-0.5, -0.5, -0.5), Vec3(0.5, 0.4, 0.6)}},
                         {{Vec3(1.5, 1.0, 0.0), 0.6}});
  for (uint32_t seed = 1; seed <= 5; ++seed) {
    const Eigen::Matrix3Xd x = RandomPoints(12, seed, 1.5);
    const Eigen::Matrix3Xd ref = RandomPoints(12, seed + 100, 1.5);
    ExpectGradient(
        x, [&](const Eigen::Matrix3Xd& p, Eigen::Matrix3Xd* g) { return ControlCost(p, ref, g); },
        "control");
    ExpectGradient(
        x, [&](const Eigen::Matrix3Xd& p, Eigen::Matrix3Xd* g) { return SmoothnessCost(p, g); },
        "smooth");
    ExpectGradient(
        x,
        [&](const Eigen::Matrix3Xd& p, Eigen::Matrix3Xd* g) {
          return CollisionCost(p, field, 0.8, g);
        },
        "collision");
    ExpectGradient(
        x,
        [&](const Eigen::Matrix3Xd& p, Eigen::Matrix3Xd* g) {
          return FeasibilityCost(p, 0.9, 1.0, 1.0, g);
        },
        "feasibility");
    const std::vector<WaypointTarget> targets = {{2, Vec3(0.3, -0.2, 0.1)}, {7, Vec3(1, 1, 1)}};
    ExpectGradient(
        x,
        [&](const Eigen::Matrix3Xd& p, Eigen::Matrix3Xd* g) {
          return WaypointCost(p, targets, 0.05, g);
        },
        "waypoint");
    BsplineCostContext ctx;
    ctx.reference = &ref;
    ctx.field = &field;
    ctx.clearance = 0.8;
    ctx.interval = 0.9;
    ctx.waypoints = &targets;
    ExpectGradient(
        x,
        [&](const Eigen::Matrix3Xd& p, Eigen::Matrix3Xd* g) { return TotalCost(p, ctx, g).total; },
        "total");
  }
}

TEST(BsplineCosts, WaypointCostByHand) {
  // Knot 1 of these points is (P1 + 4 P2 + P3) / 6 = (0, 0.5, 0): 0.5 m from the target.
  Eigen::Matrix3Xd p = Eigen::Matrix3Xd::Zero(3, 5);
  p.col(2) = Vec3(0, 0.75, 0);
  const std::vector<WaypointTarget> targets = {{1, Vec3::Zero()}};
  EXPECT_NEAR(WaypointCost(p, targets, 0.3, nullptr), std::pow(0.25 - 0.09, 2), 1e-12);
  EXPECT_EQ(WaypointCost(p, targets, 0.5, nullptr), 0.0);  // within the tolerance: free
}

TEST(ShapeField, DistancesAndGradientsByHand) {
  const ShapeField field({{Vec3(0, 0, 0), Vec3(1, 1, 1)}}, {}, 0.1);
  Vec3 g;
  EXPECT_NEAR(field.Distance(Vec3(2, 0.5, 0.5), &g), 1.0, 1e-12);
  EXPECT_LT((g - Vec3(1, 0, 0)).norm(), 1e-12);
  EXPECT_NEAR(field.Distance(Vec3(2, 2, 0.5), &g), std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(field.Distance(Vec3(0.5, 0.5, 0.9), &g), -0.1, 1e-12);  // inside
  EXPECT_LT((g - Vec3(0, 0, 1)).norm(), 1e-12);
  // Surface voxels of a 10 x 10 x 10 cell box: 1000 - 8^3.
  EXPECT_EQ(field.surface_voxels().size(), 1000u - 512u);
  EXPECT_EQ(field.OccupiedNear(Vec3(1.5, 0.5, 0.5), 0.45).size(), 0u);
  EXPECT_GT(field.OccupiedNear(Vec3(1.5, 0.5, 0.5), 0.6).size(), 0u);
  EXPECT_TRUE(field.SegmentFree(Vec3(-1, -1, 0.5), Vec3(-1, 2, 0.5), 0.5));
  EXPECT_FALSE(field.SegmentFree(Vec3(-1, 0.5, 0.5), Vec3(2, 0.5, 0.5), 0.0));
  const PointField points(field.surface_voxels(), 0.1);
  EXPECT_NEAR(points.Distance(Vec3(2, 0.55, 0.55)), 2.0 - 0.95 - 0.05, 1e-12);
}

TEST(GridSearch, FindsDetourThroughGapAndReportsBlockedEnds) {
  // A wall across y with a gap at x in [2, 3]; the detour must keep 0.3 m clearance.
  const ShapeField field({{Vec3(-5, 0, 0), Vec3(2, 0.2, 3)}, {Vec3(3, 0, 0), Vec3(9, 0.2, 3)}}, {});
  auto occupied = [&](const Vec3& p) { return field.Distance(p) < 0.3; };
  const GridSearchResult r = GridSearch(Vec3(0, -2, 1), Vec3(0, 2, 1), occupied);
  ASSERT_EQ(r.status, GridSearchStatus::kFound);
  EXPECT_LT((r.path.front() - Vec3(0, -2, 1)).norm(), 1e-12);
  EXPECT_LT((r.path.back() - Vec3(0, 2, 1)).norm(), 1e-12);
  for (size_t i = 1; i < r.path.size(); ++i) {
    EXPECT_TRUE(LineFree(r.path[i - 1], r.path[i], occupied, 0.02));
  }
  GridSearchOptions near;
  near.snap_radius = 0.2;  // no free node this close to a goal inside the wall
  EXPECT_EQ(GridSearch(Vec3(0, -2, 1), Vec3(0, 0.1, 1), occupied, near).status,
            GridSearchStatus::kGoalBlocked);
  GridSearchOptions coarse;
  coarse.max_lattice_nodes = 2000;  // forces a coarser lattice; the 1 m gap still fits
  const GridSearchResult c = GridSearch(Vec3(0, -2, 1), Vec3(0, 2, 1), occupied, coarse);
  ASSERT_EQ(c.status, GridSearchStatus::kFound);
  for (size_t i = 1; i < c.path.size(); ++i) {
    EXPECT_TRUE(LineFree(c.path[i - 1], c.path[i], occupied, 0.02));
  }
  GridSearchOptions small;
  small.bounds_margin = 1.0;  // the gap is out of the search box
  EXPECT_EQ(GridSearch(Vec3(0, -2, 1), Vec3(0, 2, 1), occupied, small).status,
            GridSearchStatus::kNoPath);
}

void ExpectEndsFixed(const UniformBSpline& s, const Vec3& start, const Vec3& goal) {
  const Eigen::Matrix3Xd& c = s.control_points();
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(c.col(i), start) << "control point " << i;
    EXPECT_EQ(c.col(c.cols() - 1 - i), goal) << "control point " << c.cols() - 1 - i;
  }
}

TEST(StaticPlanner, OptimisationMovesPathOutOfObstacle) {
  // A straight guide through a 0.6 m box (centred 0.1 m off the line, so that the distance
  // gradient has a sideways part); the optimised curve must go around it.
  const ShapeField field({{Vec3(2.7, -0.2, 0.7), Vec3(3.3, 0.4, 1.3)}}, {});
  const Vec3 start(0, 0, 1), goal(6, 0, 1);
  BsplineOptimizerOptions o;
  const StaticPlanResult r = OptimizeBspline({start, goal}, field, o);
  ASSERT_EQ(r.status, StaticPlanStatus::kOptimized)
      << ToString(r.status) << " attempts " << r.attempts << " clearance " << r.min_clearance;
  ASSERT_TRUE(r.trajectory.has_value());
  EXPECT_GE(r.min_clearance, o.uav.radius_m);
  ExpectEndsFixed(*r.trajectory, start, goal);
  EXPECT_LE(r.trajectory->MaxDerivativeBound(1), o.uav.v_max_m_s + 1e-9);
  EXPECT_LE(r.trajectory->MaxDerivativeBound(2), o.uav.a_max_m_s2 + 1e-9);
  // The guide itself collides: the optimisation did the work.
  const double dt = 0.3;
  const UniformBSpline guide(GuideControlPoints({start, goal}, o, nullptr), dt);
  EXPECT_LT(guide.Evaluate(guide.duration() / 2).y(), 1e-9);
  EXPECT_LT(field.Distance(Vec3(3, 0, 1)), 0.0);
}

TEST(StaticPlanner, ClusterTrajectoryStaysNearViewpoints) {
  std::vector<Vec3> vps;
  for (int i = 0; i < 10; ++i) vps.push_back(Vec3(1.0 * i, 0.8 * (i % 2), 1.5));
  const ShapeField field({{Vec3(-1, 2.0, 0), Vec3(11, 2.2, 3)}}, {});
  const BsplineOptimizerOptions o;
  const StaticPlanResult r = PlanStaticTrajectory(vps, field, o);
  ASSERT_EQ(r.status, StaticPlanStatus::kOptimized);
  ExpectEndsFixed(*r.trajectory, vps.front(), vps.back());
  // Time allocation: within the limits, and not much slower than the trapezoidal profile.
  EXPECT_LE(r.trajectory->MaxDerivativeBound(1), o.uav.v_max_m_s + 1e-9);
  EXPECT_LE(r.trajectory->MaxDerivativeBound(2), o.uav.a_max_m_s2 + 1e-9);
  double length = 0;
  for (size_t i = 1; i < vps.size(); ++i) length += (vps[i] - vps[i - 1]).norm();
  EXPECT_LT(r.trajectory->duration(),
            1.5 * TrapezoidalDuration(length, o.uav.v_max_m_s, o.uav.a_max_m_s2));
  // The optimisation never made the cost worse than the guide's control points.
  double dt = 0;
  const Eigen::Matrix3Xd guide = GuideControlPoints(r.guide_path, o, &dt);
  BsplineCostContext ctx;
  ctx.reference = &guide;
  ctx.field = &field;
  ctx.clearance = o.uav.radius_m + o.safety_margin;
  ctx.interval = dt;
  EXPECT_LE(r.cost.total, TotalCost(guide, ctx, nullptr).total);
  const std::vector<Vec3> samples = r.trajectory->Sample(0.02);
  for (const Vec3& v : vps) {
    double best = 1e9;
    for (const Vec3& p : samples) best = std::min(best, (p - v).norm());
    EXPECT_LT(best, 0.4) << v.transpose();
  }
}

TEST(StaticPlanner, WaypointTermKeepsTheCurveAtTheViewpoints) {
  // A zigzag through 10 viewpoints 1 m apart: without the waypoint term the smoothness term cuts
  // the corners by far more than 0.1 m; with it every viewpoint stays within ~0.1 m.
  std::vector<Vec3> vps;
  for (int i = 0; i < 10; ++i) vps.push_back(Vec3(1.0 * i, 0.8 * (i % 2), 1.5));
  const ShapeField field({{Vec3(-1, 2.0, 0), Vec3(11, 2.2, 3)}}, {});
  BsplineOptimizerOptions o;
  o.waypoint_tolerance = 0.1;
  std::vector<int> all;
  for (int i = 0; i < 10; ++i) all.push_back(i);
  const StaticPlanResult free = OptimizeBspline(vps, field, o);
  const StaticPlanResult held = OptimizeBspline(vps, field, o, all);
  ASSERT_EQ(held.status, StaticPlanStatus::kOptimized);
  const auto worst = [&](const UniformBSpline& s) {
    double w = 0;
    for (const Vec3& v : vps) {
      double best = 1e9;
      for (const Vec3& p : s.Sample(0.01)) best = std::min(best, (p - v).norm());
      w = std::max(w, best);
    }
    return w;
  };
  EXPECT_GT(worst(*free.trajectory), 0.15);
  EXPECT_LT(worst(*held.trajectory), 0.12);
  EXPECT_NEAR(held.waypoint_error, worst(*held.trajectory), 0.03);
  EXPECT_THROW(OptimizeBspline(vps, field, o, {10}), std::invalid_argument);
}

TEST(StaticPlanner, BetweenClustersDetoursAroundWall) {
  const ShapeField field({{Vec3(-5, 0, 0), Vec3(2, 0.2, 3)}, {Vec3(3.5, 0, 0), Vec3(9, 0.2, 3)}},
                         {});
  const Vec3 start(0, -2, 1), goal(0, 2, 1);
  const StaticPlanResult r = PlanStaticTrajectory({start, goal}, field);
  ASSERT_EQ(r.status, StaticPlanStatus::kOptimized);
  EXPECT_GT(r.guide_path.size(), 2u);
  EXPECT_GE(r.min_clearance, 0.3);
  ExpectEndsFixed(*r.trajectory, start, goal);
}

TEST(StaticPlanner, FallsBackToGuideAndReportsNoPath) {
  const ShapeField field({{Vec3(2.5, -0.5, 0.5), Vec3(3.5, 0.5, 1.5)}}, {});
  BsplineOptimizerOptions o;
  o.weights.collision = 0.0;  // nothing pushes the curve out of the box
  o.max_retries = 2;
  const StaticPlanResult r = OptimizeBspline({Vec3(0, 0, 1), Vec3(6, 0, 1)}, field, o);
  EXPECT_EQ(r.status, StaticPlanStatus::kFallback);
  EXPECT_EQ(r.attempts, 3);
  ASSERT_TRUE(r.trajectory.has_value());
  // Goal enclosed by a shell of boxes: no guide path.
  const ShapeField cage({{Vec3(4, -1, 0), Vec3(4.2, 1, 3)},
                         {Vec3(5.8, -1, 0), Vec3(6, 1, 3)},
                         {Vec3(4, -1, 0), Vec3(6, -0.8, 3)},
                         {Vec3(4, 0.8, 0), Vec3(6, 1, 3)},
                         {Vec3(4, -1, 2.8), Vec3(6, 1, 3)},
                         {Vec3(4, -1, -1), Vec3(6, 1, 0)}},
                        {});
  o.search.bounds_margin = 1.5;
  const StaticPlanResult none = PlanStaticTrajectory({Vec3(0, 0, 1), Vec3(5, 0, 1)}, cage, o);
  EXPECT_EQ(none.status, StaticPlanStatus::kNoPath);
  EXPECT_FALSE(none.trajectory.has_value());
}

}  // namespace
}  // namespace asip
