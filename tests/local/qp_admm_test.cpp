// Tests of the ADMM QP solver: hand-solved problems (unconstrained, box, equality, OSQP's demo),
// infeasibility certificates, warm start, and random problems against active-set enumeration.
#include "local/qp_admm.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <limits>
#include <random>
#include <stdexcept>

#include "testing/errors.h"

namespace asip {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

QpOptions Tight() {
  QpOptions o;
  o.eps_abs = 1e-8;
  o.eps_rel = 1e-8;
  o.max_iterations = 20000;
  return o;
}

TEST(QpAdmm, UnconstrainedMatchesLinearSolve) {
  QpProblem p;
  p.P = (Eigen::Matrix2d() << 4, 1, 1, 2).finished();
  p.q = Eigen::Vector2d(1, 1);
  const QpResult r = SolveQp(p, Tight());
  ASSERT_EQ(r.status, QpStatus::kSolved);
  const Eigen::Vector2d expected = -p.P.ldlt().solve(p.q);  // (-1/7, -3/7)
  EXPECT_NEAR(r.x[0], -1.0 / 7.0, 1e-6);
  EXPECT_NEAR(r.x[1], -3.0 / 7.0, 1e-6);
  EXPECT_TRUE(r.x.isApprox(expected, 1e-6));
}

TEST(QpAdmm, BoxConstrainedClampsAndGivesMultipliers) {
  // min (x - 3)^2 + (y + 1)^2 over [0, 1]^2: x = (1, 0), multipliers (4, -2).
  QpProblem p;
  p.P = 2.0 * Eigen::Matrix2d::Identity();
  p.q = Eigen::Vector2d(-6, 2);
  p.A = Eigen::Matrix2d::Identity();
  p.l = Eigen::Vector2d(0, 0);
  p.u = Eigen::Vector2d(1, 1);
  const QpResult r = SolveQp(p, Tight());
  ASSERT_EQ(r.status, QpStatus::kSolved);
  EXPECT_NEAR(r.x[0], 1.0, 1e-6);
  EXPECT_NEAR(r.x[1], 0.0, 1e-6);
  EXPECT_NEAR(r.y[0], 4.0, 1e-5);
  EXPECT_NEAR(r.y[1], -2.0, 1e-5);
  EXPECT_NEAR(r.objective, -5.0, 1e-5);  // 1/2 x'Px + q'x = 1 - 6
}

TEST(QpAdmm, EqualityConstrainedMinimumNorm) {
  // min |x|^2 s.t. x1 + x2 + x3 = 1: x = (1/3, 1/3, 1/3).
  QpProblem p;
  p.P = 2.0 * Eigen::Matrix3d::Identity();
  p.q = Eigen::Vector3d::Zero();
  p.A = Eigen::RowVector3d(1, 1, 1);
  p.l = Eigen::VectorXd::Constant(1, 1.0);
  p.u = Eigen::VectorXd::Constant(1, 1.0);
  const QpResult r = SolveQp(p, Tight());
  ASSERT_EQ(r.status, QpStatus::kSolved);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(r.x[i], 1.0 / 3.0, 1e-6);
  EXPECT_NEAR(r.y[0], -2.0 / 3.0, 1e-5);  // 2x + y = 0
}

TEST(QpAdmm, OsqpDemoProblem) {
  // The example of the OSQP documentation; solution (0.3, 0.7).
  QpProblem p;
  p.P = (Eigen::Matrix2d() << 4, 1, 1, 2).finished();
  p.q = Eigen::Vector2d(1, 1);
  p.A = (Eigen::Matrix<double, 3, 2>() << 1, 1, 1, 0, 0, 1).finished();
  p.l = Eigen::Vector3d(1, 0, 0);
  p.u = Eigen::Vector3d(1, 0.7, 0.7);
  const QpResult r = SolveQp(p, Tight());
  ASSERT_EQ(r.status, QpStatus::kSolved);
  EXPECT_NEAR(r.x[0], 0.3, 1e-6);
  EXPECT_NEAR(r.x[1], 0.7, 1e-6);
  EXPECT_NEAR(r.objective, 1.88, 1e-5);
}

TEST(QpAdmm, DetectsPrimalInfeasibility) {
  // x >= 1 and x <= 0.
  QpProblem p;
  p.P = Eigen::MatrixXd::Identity(1, 1);
  p.q = Eigen::VectorXd::Zero(1);
  p.A = Eigen::MatrixXd::Ones(2, 1);
  p.l = Eigen::Vector2d(1, -kInf);
  p.u = Eigen::Vector2d(kInf, 0);
  const QpResult r = SolveQp(p);
  EXPECT_EQ(r.status, QpStatus::kPrimalInfeasible);
  EXPECT_LT(r.iterations, 1000);
  EXPECT_EQ(ToString(r.status), "primal infeasible");
}

TEST(QpAdmm, DetectsDualInfeasibility) {
  // min -x s.t. x >= 0 is unbounded below.
  QpProblem p;
  p.P = Eigen::MatrixXd::Zero(1, 1);
  p.q = -Eigen::VectorXd::Ones(1);
  p.A = Eigen::MatrixXd::Ones(1, 1);
  p.l = Eigen::VectorXd::Zero(1);
  p.u = Eigen::VectorXd::Constant(1, kInf);
  const QpResult r = SolveQp(p);
  EXPECT_EQ(r.status, QpStatus::kDualInfeasible);
}

TEST(QpAdmm, BallConstraintProjectsOntoSphere) {
  // min |x - (3, 4)|^2 s.t. |x - (0, 1)| <= 1: x = (0, 1) + (3, 3) / |(3, 3)|.
  QpProblem p;
  p.P = 2.0 * Eigen::Matrix2d::Identity();
  p.q = Eigen::Vector2d(-6, -8);
  p.A = Eigen::Matrix2d::Identity();
  p.l = Eigen::Vector2d::Constant(-kInf);
  p.u = Eigen::Vector2d::Constant(kInf);
  p.balls.push_back({0, 2, 1.0, Eigen::Vector2d(0, 1)});
  const QpResult r = SolveQp(p, Tight());
  ASSERT_EQ(r.status, QpStatus::kSolved);
  EXPECT_NEAR(r.x[0], std::sqrt(0.5), 1e-5);
  EXPECT_NEAR(r.x[1], 1 + std::sqrt(0.5), 1e-5);
  // With x1 >= 2 as well the problem is infeasible.
  p.A = (Eigen::Matrix<double, 3, 2>() << 1, 0, 0, 1, 1, 0).finished();
  p.l = Eigen::Vector3d(-kInf, -kInf, 2.0);
  p.u = Eigen::Vector3d::Constant(kInf);
  EXPECT_EQ(SolveQp(p).status, QpStatus::kPrimalInfeasible);
  p.balls[0].row = 2;  // rows 2..3 do not exist
  EXPECT_THROW(SolveQp(p), std::invalid_argument);
}

// A random strictly convex QP with n variables and m two-sided inequality rows around a
// feasible point.
QpProblem RandomQp(int n, int m, uint32_t seed) {
  std::mt19937 gen(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  auto rnd = [&](int r, int c) {
    Eigen::MatrixXd x(r, c);
    for (int i = 0; i < r; ++i) {
      for (int j = 0; j < c; ++j) x(i, j) = g(gen);
    }
    return x;
  };
  QpProblem p;
  const Eigen::MatrixXd b = rnd(n, n);
  p.P = b * b.transpose() + 0.1 * Eigen::MatrixXd::Identity(n, n);
  p.q = rnd(n, 1) * 5.0;
  p.A = rnd(m, n);
  const Eigen::VectorXd centre = p.A * rnd(n, 1) * 0.1;
  p.l = centre.array() - 0.5;
  p.u = centre.array() + 0.5;
  return p;
}

// Reference solution by enumerating which rows are active at their lower or upper bound.
Eigen::VectorXd ActiveSetReference(const QpProblem& p) {
  const int n = static_cast<int>(p.P.rows());
  const int m = static_cast<int>(p.A.rows());
  double best = kInf;
  Eigen::VectorXd best_x;
  int combos = 1;
  for (int i = 0; i < m; ++i) combos *= 3;
  for (int c = 0; c < combos; ++c) {
    std::vector<int> rows;
    std::vector<double> rhs;
    for (int i = 0, code = c; i < m; ++i, code /= 3) {
      if (code % 3 == 1) {
        rows.push_back(i);
        rhs.push_back(p.l[i]);
      }
      if (code % 3 == 2) {
        rows.push_back(i);
        rhs.push_back(p.u[i]);
      }
    }
    const int k = static_cast<int>(rows.size());
    if (k > n) continue;
    Eigen::MatrixXd kkt = Eigen::MatrixXd::Zero(n + k, n + k);
    Eigen::VectorXd b(n + k);
    kkt.topLeftCorner(n, n) = p.P;
    b.head(n) = -p.q;
    for (int j = 0; j < k; ++j) {
      kkt.block(0, n + j, n, 1) = p.A.row(rows[j]).transpose();
      kkt.block(n + j, 0, 1, n) = p.A.row(rows[j]);
      b[n + j] = rhs[j];
    }
    const Eigen::VectorXd sol = kkt.fullPivLu().solve(b);
    if (!(kkt * sol).isApprox(b, 1e-9)) continue;
    const Eigen::VectorXd x = sol.head(n);
    const Eigen::VectorXd ax = p.A * x;
    if ((ax.array() < p.l.array() - 1e-9).any() || (ax.array() > p.u.array() + 1e-9).any()) {
      continue;
    }
    const double f = 0.5 * x.dot(p.P * x) + p.q.dot(x);
    if (f < best) {
      best = f;
      best_x = x;
    }
  }
  return best_x;
}

TEST(QpAdmm, RandomProblemsMatchActiveSetEnumeration) {
  for (uint32_t seed = 1; seed <= 20; ++seed) {
    const QpProblem p = RandomQp(3, 5, seed);
    const Eigen::VectorXd expected = ActiveSetReference(p);
    ASSERT_EQ(expected.size(), 3) << "seed " << seed;
    const QpResult r = SolveQp(p, Tight());
    ASSERT_EQ(r.status, QpStatus::kSolved) << "seed " << seed;
    EXPECT_LT((r.x - expected).lpNorm<Eigen::Infinity>(), 1e-5) << "seed " << seed;
  }
}

TEST(QpAdmm, WarmStartTakesFewerIterations) {
  QpProblem p = RandomQp(30, 60, 7);
  QpOptions o;
  o.eps_abs = 1e-6;
  o.eps_rel = 1e-6;
  o.max_iterations = 20000;
  const QpResult first = SolveQp(p, o);
  ASSERT_EQ(first.status, QpStatus::kSolved);
  p.q *= 1.01;  // the next MPC step: a slightly different problem
  const QpResult cold = SolveQp(p, o);
  const QpResult warm = SolveQp(p, o, {first.x, first.y});
  ASSERT_EQ(cold.status, QpStatus::kSolved);
  ASSERT_EQ(warm.status, QpStatus::kSolved);
  EXPECT_LT(warm.iterations, cold.iterations);
  EXPECT_LT((warm.x - cold.x).lpNorm<Eigen::Infinity>(), 1e-3);
}

TEST(QpAdmm, AdaptiveRhoRefactorises) {
  const QpProblem p = RandomQp(10, 20, 3);
  QpOptions o = Tight();
  o.rho = 1e-4;  // far too small: the adaptation must raise it
  const QpResult r = SolveQp(p, o);
  ASSERT_EQ(r.status, QpStatus::kSolved);
  EXPECT_GT(r.factorisations, 1);
  EXPECT_GT(r.rho, o.rho);
}

TEST(QpAdmm, BadInputThrowsWithReason) {
  QpProblem p;
  p.P = Eigen::Matrix2d::Identity();
  p.q = Eigen::Vector3d::Zero();
  const std::string sizes = test::ErrorText<std::invalid_argument>([&] { SolveQp(p); });
  EXPECT_NE(sizes.find("q has 3 entries"), std::string::npos) << sizes;
  p.q = Eigen::Vector2d::Zero();
  p.A = Eigen::Matrix2d::Identity();
  p.l = Eigen::Vector2d(1, 0);
  p.u = Eigen::Vector2d(0, 0);
  const std::string bounds = test::ErrorText<std::invalid_argument>([&] { SolveQp(p); });
  EXPECT_NE(bounds.find("row 0 has l = 1 > u = 0"), std::string::npos) << bounds;
}

}  // namespace
}  // namespace asip
