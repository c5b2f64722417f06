// Internals of the ADMM QP solver shared between its source files: scaling and the
// infeasibility certificates. Not part of the interface.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <vector>

#include "local/qp_admm.h"

namespace asip::qp_internal {

inline constexpr double kTiny = 1e-30;

double InfNorm(const Eigen::VectorXd& v);
inline bool Infinite(double b) { return std::abs(b) >= kQpInfinity; }

/// Rows of A that belong to a ball constraint.
std::vector<bool> BallRows(const QpProblem& p);

/// True when dy (a difference of dual iterates) certifies that no x satisfies the constraints:
/// A'dy ~ 0 and the support function of the constraint set at dy is negative.
bool PrimalInfeasible(const QpProblem& p, const std::vector<bool>& in_ball,
                      const Eigen::VectorXd& dy, double eps);

/// True when dx (a difference of primal iterates) certifies an objective unbounded below:
/// P dx ~ 0, q'dx < 0 and A dx in the recession cone of the constraint set.
bool DualInfeasible(const QpProblem& p, const std::vector<bool>& in_ball, const Eigen::VectorXd& dx,
                    double eps);

/// Modified Ruiz equilibration, as OSQP does: diagonal D (variables) and E (rows) making the
/// columns of [P A'; A 0] of similar infinity norm, and a cost factor c. The solver works on
/// P~ = c D P D, q~ = c D q, A~ = E A D, l~ = E l, u~ = E u (balls scaled alike, one factor per
/// ball); x = D x~, y = E y~ / c.
struct Scaling {
  Eigen::VectorXd d, e;
  double c = 1.0;
};

/// Scales *p in place (`iterations` Ruiz passes; 0 leaves it as it is) and returns the factors.
Scaling Equilibrate(QpProblem* p, int iterations);

}  // namespace asip::qp_internal
