// Ruiz equilibration of the QP data and OSQP's primal / dual infeasibility certificates, shared
// by the ADMM iterations of qp_admm.cpp.
#include <algorithm>
#include <cmath>

#include "local/qp_admm_internal.h"

namespace asip::qp_internal {

double InfNorm(const Eigen::VectorXd& v) { return v.size() ? v.lpNorm<Eigen::Infinity>() : 0.0; }

// Rows of A that belong to a ball.
std::vector<bool> BallRows(const QpProblem& p) {
  std::vector<bool> in_ball(p.A.rows(), false);
  for (const QpBall& b : p.balls) {
    for (int i = b.row; i < b.row + b.size; ++i) in_ball[i] = true;
  }
  return in_ball;
}

// OSQP's primal infeasibility certificate: A'dy ~ 0 and a negative support function of the
// constraint set at dy (u'dy+ + l'dy- for boxes, radius ||dy|| for balls).
bool PrimalInfeasible(const QpProblem& p, const std::vector<bool>& in_ball,
                      const Eigen::VectorXd& dy, double eps) {
  const double norm = InfNorm(dy);
  if (norm < kTiny) return false;
  if (InfNorm(p.A.transpose() * dy) > eps * norm) return false;
  double support = 0.0;
  for (const QpBall& b : p.balls) {
    support += b.radius * dy.segment(b.row, b.size).norm();
    if (b.centre.size()) support += b.centre.dot(dy.segment(b.row, b.size));
  }
  for (Eigen::Index i = 0; i < dy.size(); ++i) {
    if (in_ball[i]) continue;
    if (dy[i] > 0) {
      if (Infinite(p.u[i])) {
        if (dy[i] > eps * norm) return false;
      } else {
        support += p.u[i] * dy[i];
      }
    } else if (dy[i] < 0) {
      if (Infinite(p.l[i])) {
        if (dy[i] < -eps * norm) return false;
      } else {
        support += p.l[i] * dy[i];
      }
    }
  }
  return support < -eps * norm;
}

// OSQP's dual infeasibility certificate: P dx ~ 0, q'dx < 0 and A dx in the recession cone.
bool DualInfeasible(const QpProblem& p, const std::vector<bool>& in_ball, const Eigen::VectorXd& dx,
                    double eps) {
  const double norm = InfNorm(dx);
  if (norm < kTiny) return false;
  if (InfNorm(p.P * dx) > eps * norm) return false;
  if (p.q.dot(dx) >= -eps * norm) return false;
  const Eigen::VectorXd adx = p.A * dx;
  for (Eigen::Index i = 0; i < adx.size(); ++i) {
    if (in_ball[i]) {  // a ball's recession cone is {0}
      if (std::abs(adx[i]) > eps * norm) return false;
      continue;
    }
    const bool lo_inf = Infinite(p.l[i]);
    const bool hi_inf = Infinite(p.u[i]);
    if (!hi_inf && adx[i] > eps * norm) return false;
    if (!lo_inf && adx[i] < -eps * norm) return false;
  }
  return true;
}

Scaling Equilibrate(QpProblem* p, int iterations) {
  const auto n = p->P.rows();
  const auto m = p->A.rows();
  Scaling s{Eigen::VectorXd::Ones(n), Eigen::VectorXd::Ones(m), 1.0};
  auto safe = [](double v) { return v < 1e-4 ? 1.0 : std::min(v, 1e4); };
  for (int it = 0; it < iterations; ++it) {
    Eigen::VectorXd dd(n), ee(m);
    for (Eigen::Index j = 0; j < n; ++j) {
      double norm = p->P.col(j).cwiseAbs().maxCoeff();
      if (m > 0) norm = std::max(norm, p->A.col(j).cwiseAbs().maxCoeff());
      dd[j] = 1.0 / std::sqrt(safe(norm));
    }
    if (m > 0) {  // row maxima column by column (A is column-major)
      const Eigen::VectorXd row_max = p->A.cwiseAbs().rowwise().maxCoeff();
      for (Eigen::Index i = 0; i < m; ++i) ee[i] = 1.0 / std::sqrt(safe(row_max[i]));
    }
    for (const QpBall& b : p->balls) {  // one factor per ball keeps it a ball
      ee.segment(b.row, b.size).setConstant(ee.segment(b.row, b.size).mean());
    }
    p->P.array().colwise() *= dd.array();
    p->P.array().rowwise() *= dd.transpose().array();
    p->q.array() *= dd.array();
    if (m > 0) {
      p->A.array().colwise() *= ee.array();
      p->A.array().rowwise() *= dd.transpose().array();
    }
    s.d = s.d.cwiseProduct(dd);
    s.e = s.e.cwiseProduct(ee);
  }
  if (iterations > 0 && n > 0) {
    double mean_col = 0.0;
    for (Eigen::Index j = 0; j < n; ++j) mean_col += p->P.col(j).cwiseAbs().maxCoeff();
    mean_col /= static_cast<double>(n);
    s.c = 1.0 / safe(std::max(mean_col, InfNorm(p->q)));
    p->P *= s.c;
    p->q *= s.c;
  }
  for (Eigen::Index i = 0; i < m; ++i) {  // scale finite bounds only
    if (!Infinite(p->l[i])) p->l[i] *= s.e[i];
    if (!Infinite(p->u[i])) p->u[i] *= s.e[i];
  }
  for (QpBall& b : p->balls) {
    b.radius *= s.e[b.row];
    if (b.centre.size() == 0) b.centre = Eigen::VectorXd::Zero(b.size);
    b.centre *= s.e[b.row];
  }
  return s;
}

}  // namespace asip::qp_internal
