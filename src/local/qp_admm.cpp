// ADMM iterations of the dense QP solver (OSQP's splitting): KKT solve with a cached Cholesky
// factor, relaxed projection onto [l, u], termination and infeasibility tests, rho updates.
#include "local/qp_admm.h"

#include <fmt/format.h>

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "local/qp_admm_internal.h"

namespace asip {

std::string ToString(QpStatus status) {
  switch (status) {
    case QpStatus::kSolved:
      return "solved";
    case QpStatus::kPrimalInfeasible:
      return "primal infeasible";
    case QpStatus::kDualInfeasible:
      return "dual infeasible";
    case QpStatus::kMaxIterations:
      return "max iterations";
  }
  return "unknown";
}

namespace {

using qp_internal::BallRows;
using qp_internal::DualInfeasible;
using qp_internal::Equilibrate;
using qp_internal::Infinite;
using qp_internal::InfNorm;
using qp_internal::kTiny;
using qp_internal::PrimalInfeasible;
using qp_internal::Scaling;

constexpr double kRhoMin = 1e-6;
constexpr double kRhoMax = 1e6;

void Validate(const QpProblem& p, const QpOptions& o) {
  const auto n = p.P.rows();
  const auto m = p.A.rows();
  if (p.P.cols() != n || p.q.size() != n) {
    throw std::invalid_argument(
        fmt::format("SolveQp: P is {}x{} and q has {} entries", n, p.P.cols(), p.q.size()));
  }
  if (p.A.cols() != n && m > 0) {
    throw std::invalid_argument(
        fmt::format("SolveQp: A has {} columns, expected {}", p.A.cols(), n));
  }
  if (p.l.size() != m || p.u.size() != m) {
    throw std::invalid_argument(
        fmt::format("SolveQp: A has {} rows but l has {} and u has {}", m, p.l.size(), p.u.size()));
  }
  if (p.P.hasNaN() || p.q.hasNaN() || p.A.hasNaN() || p.l.hasNaN() || p.u.hasNaN()) {
    throw std::invalid_argument("SolveQp: the problem holds a NaN");
  }
  std::vector<bool> used(m, false);
  for (size_t b = 0; b < p.balls.size(); ++b) {
    const QpBall& ball = p.balls[b];
    if (ball.row < 0 || ball.size < 1 || ball.row + ball.size > m || !(ball.radius >= 0) ||
        (ball.centre.size() != 0 && ball.centre.size() != ball.size) || ball.centre.hasNaN()) {
      throw std::invalid_argument(fmt::format(
          "SolveQp: balls[{}] (rows {}..{}, radius {}, centre of {} entries) does not fit {} rows",
          b, ball.row, ball.row + ball.size - 1, ball.radius, ball.centre.size(), m));
    }
    for (int i = ball.row; i < ball.row + ball.size; ++i) {
      if (used[i]) {
        throw std::invalid_argument(fmt::format("SolveQp: balls[{}] overlaps another", b));
      }
      used[i] = true;
    }
  }
  for (Eigen::Index i = 0; i < m; ++i) {
    if (!used[i] && p.l[i] > p.u[i]) {
      throw std::invalid_argument(
          fmt::format("SolveQp: row {} has l = {} > u = {}", i, p.l[i], p.u[i]));
    }
  }
  if (!(o.rho > 0) || !(o.sigma > 0) || !(o.alpha > 0 && o.alpha < 2) || o.max_iterations < 1 ||
      o.check_interval < 1 || !(o.adaptive_rho_tolerance >= 1) || o.adaptive_rho_interval < 1 ||
      o.scaling_iterations < 0) {
    throw std::invalid_argument(
        "SolveQp: options out of range (rho, sigma > 0, 0 < alpha < 2, "
        "iterations and intervals >= 1)");
  }
}

// The linear system matrix P + sigma I + A' diag(rho) A, factorised.
class Kkt {
 public:
  Kkt(const QpProblem& p, double sigma) : p_(p), sigma_(sigma) {}
  void Factorise(const Eigen::VectorXd& rho) {
    const auto n = p_.P.rows();
    k_ = p_.P;
    k_.diagonal().array() += sigma_;
    if (p_.A.rows() > 0) {  // lower triangle of A' diag(rho) A, as LLT reads it
      ar_ = rho.cwiseSqrt().asDiagonal() * p_.A;
      k_.selfadjointView<Eigen::Lower>().rankUpdate(ar_.transpose());
    }
    llt_.compute(k_);
    if (llt_.info() != Eigen::Success || n == 0) {
      if (n == 0) return;
      throw std::invalid_argument(
          "SolveQp: P + sigma I + A' rho A is not positive definite "
          "(P is not positive semi-definite)");
    }
  }
  void Solve(Eigen::VectorXd* rhs) const { llt_.solveInPlace(*rhs); }

 private:
  const QpProblem& p_;
  double sigma_;
  Eigen::MatrixXd k_, ar_;
  Eigen::LLT<Eigen::MatrixXd> llt_;
};

// The copy of a problem the iterations run on: bounds clamped to +-kQpInfinity, the ball rows
// left to the ball projection, then equilibrated.
struct ScaledQp {
  QpProblem p;
  Scaling sc;
  std::vector<bool> in_ball;  // rows of the problem that belong to a ball
  Eigen::VectorXd d_inv, e_inv;
};

ScaledQp Scale(const QpProblem& problem, int scaling_iterations) {
  ScaledQp s;
  s.p = problem;
  s.p.l = s.p.l.cwiseMax(-kQpInfinity);
  s.p.u = s.p.u.cwiseMin(kQpInfinity);
  s.in_ball = BallRows(problem);
  for (const QpBall& b : s.p.balls) {  // the box projection leaves ball rows alone
    s.p.l.segment(b.row, b.size).setConstant(-kQpInfinity);
    s.p.u.segment(b.row, b.size).setConstant(kQpInfinity);
  }
  s.sc = Equilibrate(&s.p, scaling_iterations);
  s.d_inv = s.sc.d.cwiseInverse();
  s.e_inv = s.sc.e.cwiseInverse();
  return s;
}

// Per-row factors of rho: a free row barely penalised, an equality row rho_equality_scale.
Eigen::VectorXd RhoScale(const ScaledQp& s, const QpOptions& o) {
  const Eigen::VectorXd& l = s.p.l;
  const Eigen::VectorXd& u = s.p.u;
  Eigen::VectorXd rho_scale(s.p.A.rows());
  for (Eigen::Index i = 0; i < rho_scale.size(); ++i) {
    if (s.in_ball[i]) {
      rho_scale[i] = 1.0;
    } else if (Infinite(l[i]) && Infinite(u[i])) {
      rho_scale[i] = kRhoMin / o.rho;
    } else if (u[i] - l[i] < 1e-9) {
      rho_scale[i] = o.rho_equality_scale;
    } else {
      rho_scale[i] = 1.0;
    }
  }
  return rho_scale;
}

Eigen::VectorXd RhoVector(double rho, const Eigen::VectorXd& rho_scale) {
  return (rho * rho_scale).cwiseMax(kRhoMin).cwiseMin(kRhoMax);
}

// Each ball's rows of v projected onto the ball.
void ProjectBalls(const std::vector<QpBall>& balls, Eigen::VectorXd* v) {
  for (const QpBall& b : balls) {
    auto seg = v->segment(b.row, b.size);
    const double norm = (seg - b.centre).norm();
    if (norm > b.radius) seg = b.centre + (seg - b.centre) * (b.radius / norm);
  }
}

// Primal and dual residuals of the unscaled problem, with the scales of the relative tests.
struct Residuals {
  double primal = 0.0, dual = 0.0, primal_scale = 0.0, dual_scale = 0.0;
};

// `px` and `aty` are work vectors (P x and A' y on return).
Residuals ComputeResiduals(const ScaledQp& s, const Eigen::VectorXd& x, const Eigen::VectorXd& y,
                           const Eigen::VectorXd& ax, const Eigen::VectorXd& z, double q_norm,
                           Eigen::VectorXd* px_work, Eigen::VectorXd* aty_work) {
  const QpProblem& p = s.p;
  Eigen::VectorXd& px = *px_work;
  Eigen::VectorXd& aty = *aty_work;
  px.noalias() = p.P * x;
  aty.noalias() = p.A.transpose() * y;
  Residuals r;
  r.primal = InfNorm(s.e_inv.cwiseProduct(ax - z));
  r.dual = InfNorm(s.d_inv.cwiseProduct(px + p.q + aty)) / s.sc.c;
  r.primal_scale = std::max(InfNorm(s.e_inv.cwiseProduct(ax)), InfNorm(s.e_inv.cwiseProduct(z)));
  r.dual_scale = std::max({InfNorm(s.d_inv.cwiseProduct(px)) / s.sc.c,
                           InfNorm(s.d_inv.cwiseProduct(aty)) / s.sc.c, q_norm});
  return r;
}

// The rho that balances the relative residuals, within [kRhoMin, kRhoMax].
double BalancedRho(double rho, const Residuals& res) {
  const double ratio = (res.primal / std::max(res.primal_scale, kTiny)) /
                       std::max(res.dual / std::max(res.dual_scale, kTiny), kTiny);
  return std::clamp(rho * std::sqrt(ratio), kRhoMin, kRhoMax);
}

// The iterates in the problem's own scaling, and the objective there.
void Unscale(const QpProblem& problem, const ScaledQp& s, const Eigen::VectorXd& x,
             const Eigen::VectorXd& y, const Eigen::VectorXd& z, QpResult* r) {
  r->x = s.sc.d.cwiseProduct(x);
  r->y = s.sc.e.cwiseProduct(y) / s.sc.c;
  r->z = s.e_inv.cwiseProduct(z);
  r->objective = 0.5 * r->x.dot(problem.P * r->x) + problem.q.dot(r->x);
}

}  // namespace

QpResult SolveQp(const QpProblem& problem, const QpOptions& o, const QpWarmStart& warm) {
  if (problem.A.rows() == 0 && problem.A.cols() != problem.P.rows()) {  // no constraints
    QpProblem fixed = problem;
    fixed.A.resize(0, problem.P.rows());
    return SolveQp(fixed, o, warm);
  }
  Validate(problem, o);
  const auto n = problem.P.rows();
  const auto m = problem.A.rows();
  const ScaledQp s = Scale(problem, o.scaling_iterations);
  const QpProblem& p = s.p;
  const Scaling& sc = s.sc;
  const Eigen::VectorXd rho_scale = RhoScale(s, o);
  double rho = o.rho;
  Eigen::VectorXd rho_vec = RhoVector(rho, rho_scale);

  QpResult r;
  Eigen::VectorXd x =
      warm.x.size() == n ? Eigen::VectorXd(s.d_inv.cwiseProduct(warm.x)) : Eigen::VectorXd::Zero(n);
  Eigen::VectorXd y = warm.y.size() == m ? Eigen::VectorXd(sc.c * s.e_inv.cwiseProduct(warm.y))
                                         : Eigen::VectorXd::Zero(m);
  Eigen::VectorXd ax = p.A * x;
  Eigen::VectorXd z = ax.cwiseMax(p.l).cwiseMin(p.u);
  ProjectBalls(p.balls, &z);

  Kkt kkt(p, o.sigma);
  kkt.Factorise(rho_vec);
  r.factorisations = 1;

  Eigen::VectorXd rhs(n), x_prev(n), y_prev(m), z_tilde(m), z_relaxed(m), px(n), aty(n);
  const double q_norm = InfNorm(s.d_inv.cwiseProduct(p.q)) / sc.c;
  r.status = QpStatus::kMaxIterations;
  int k = 0;
  for (k = 1; k <= o.max_iterations; ++k) {
    x_prev = x;
    y_prev = y;
    rhs = o.sigma * x - p.q;
    if (m > 0) rhs.noalias() += p.A.transpose() * (rho_vec.cwiseProduct(z) - y);
    kkt.Solve(&rhs);  // rhs now holds x~
    z_tilde.noalias() = p.A * rhs;
    x = o.alpha * rhs + (1.0 - o.alpha) * x_prev;
    ax = o.alpha * z_tilde + (1.0 - o.alpha) * ax;
    z_relaxed = o.alpha * z_tilde + (1.0 - o.alpha) * z;
    z = (z_relaxed + y.cwiseQuotient(rho_vec)).cwiseMax(p.l).cwiseMin(p.u);
    ProjectBalls(p.balls, &z);
    y += rho_vec.cwiseProduct(z_relaxed - z);

    const bool last = k == o.max_iterations;
    if (k % o.check_interval != 0 && !last) continue;
    const Residuals res = ComputeResiduals(s, x, y, ax, z, q_norm, &px, &aty);
    r.primal_residual = res.primal;
    r.dual_residual = res.dual;
    if (res.primal <= o.eps_abs + o.eps_rel * res.primal_scale &&
        res.dual <= o.eps_abs + o.eps_rel * res.dual_scale) {
      r.status = QpStatus::kSolved;
      break;
    }
    if (m > 0 && PrimalInfeasible(problem, s.in_ball, sc.e.cwiseProduct(y - y_prev) / sc.c,
                                  o.eps_primal_infeasible)) {
      r.status = QpStatus::kPrimalInfeasible;
      break;
    }
    if (DualInfeasible(problem, s.in_ball, sc.d.cwiseProduct(x - x_prev), o.eps_dual_infeasible)) {
      r.status = QpStatus::kDualInfeasible;
      break;
    }
    if (o.adaptive_rho && m > 0 && k % o.adaptive_rho_interval == 0) {
      const double rho_new = BalancedRho(rho, res);
      if (rho_new > rho * o.adaptive_rho_tolerance || rho_new < rho / o.adaptive_rho_tolerance) {
        rho = rho_new;
        rho_vec = RhoVector(rho, rho_scale);
        kkt.Factorise(rho_vec);
        ++r.factorisations;
      }
    }
  }
  r.iterations = std::min(k, o.max_iterations);
  r.rho = rho;
  Unscale(problem, s, x, y, z, &r);
  return r;
}

}  // namespace asip
