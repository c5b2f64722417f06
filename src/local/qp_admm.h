// A small dense convex QP solver, min 1/2 x'Px + q'x s.t. l <= Ax <= u, by ADMM in the manner
// of OSQP: Ruiz scaling, a cached Cholesky factor of the KKT system, over-relaxation, rho
// adaptation, infeasibility certificates, warm start.
//
// Why our own: Debian 12 packages no QP solver usable from C++ (no OSQP, qpOASES, HiGHS QP or
// ProxQP), and the MPC needs only ~60 variables and ~200 rows, where a dense factorisation of
// P + sigma I + A' diag(rho) A costs far less than a general sparse solver's set-up. It also
// detects primal and dual infeasibility from the iterate differences, as OSQP does, so that an
// infeasible problem is reported as a status value instead of running to the iteration limit.
#pragma once

#include <Eigen/Core>
#include <limits>
#include <string>
#include <vector>

namespace asip {

/// A Euclidean-ball constraint ||(A x)[row .. row + size) - centre|| <= radius on consecutive
/// rows of A (a second-order cone with a fixed right-hand side); l and u of those rows are
/// ignored.
struct QpBall {
  int row = 0;             ///< first row of A
  int size = 3;            ///< number of rows
  double radius = 1.0;     ///< [units of A x]
  Eigen::VectorXd centre;  ///< `size` entries, or empty for the origin [units of A x]
};

/// min 1/2 x'Px + q'x  s.t.  l <= A x <= u  and the ball constraints. P must be symmetric
/// positive semi-definite; use +-infinity (or |bound| >= kQpInfinity) for missing bounds and
/// l_i == u_i for equalities. The ADMM projection handles a ball as easily as a box, so a speed
/// limit |v| <= v_max needs no polyhedral approximation.
struct QpProblem {
  Eigen::MatrixXd P;          ///< n x n
  Eigen::VectorXd q;          ///< n
  Eigen::MatrixXd A;          ///< m x n (m may be 0)
  Eigen::VectorXd l;          ///< m
  Eigen::VectorXd u;          ///< m
  std::vector<QpBall> balls;  ///< non-overlapping row groups
};

/// Bounds at or beyond this magnitude count as infinite.
inline constexpr double kQpInfinity = 1e20;

enum class QpStatus {
  kSolved,            ///< residuals below the tolerances
  kPrimalInfeasible,  ///< a certificate y with A'y = 0 and negative support was found
  kDualInfeasible,    ///< unbounded below: a direction d with Pd = 0, q'd < 0, Ad feasible
  kMaxIterations,     ///< QpOptions::max_iterations reached; x is the last iterate
};
std::string ToString(QpStatus status);

struct QpOptions {
  double rho = 0.1;                     ///< initial ADMM penalty (inequality rows) [-]
  double rho_equality_scale = 1e3;      ///< rows with l == u get rho times this [-]
  double sigma = 1e-6;                  ///< proximal regularisation of x [-]
  double alpha = 1.6;                   ///< over-relaxation in (0, 2) [-]
  double eps_abs = 1e-4;                ///< absolute residual tolerance [problem units]
  double eps_rel = 1e-4;                ///< relative residual tolerance [-]
  double eps_primal_infeasible = 1e-5;  ///< tolerance of the primal infeasibility certificate
  double eps_dual_infeasible = 1e-5;    ///< tolerance of the dual infeasibility certificate
  int max_iterations = 4000;            ///< ADMM iterations before giving up
  int check_interval = 5;               ///< iterations between termination checks
  bool adaptive_rho = true;             ///< rescale rho from the residual ratio (refactorises)
  double adaptive_rho_tolerance = 5.0;  ///< refactorise when rho would change by this factor
  int adaptive_rho_interval = 25;       ///< iterations between rho updates (multiple of the check)
  int scaling_iterations = 10;  ///< Ruiz equilibration passes (0: solve the problem as given)
};

/// Starting point; either part may be left empty (size 0) to start from zero.
struct QpWarmStart {
  Eigen::VectorXd x;  ///< primal, n
  Eigen::VectorXd y;  ///< dual, m
};

struct QpResult {
  QpStatus status = QpStatus::kMaxIterations;
  Eigen::VectorXd x;             ///< primal solution, n
  Eigen::VectorXd y;             ///< dual solution (Lagrange multipliers of l <= Ax <= u), m
  Eigen::VectorXd z;             ///< A x projected onto [l, u], m
  double objective = 0.0;        ///< 1/2 x'Px + q'x at x
  double primal_residual = 0.0;  ///< ||Ax - z||_inf
  double dual_residual = 0.0;    ///< ||Px + q + A'y||_inf
  int iterations = 0;
  int factorisations = 0;  ///< Cholesky factorisations (1 + rho updates)
  double rho = 0.0;        ///< final rho
};

/// Solves the QP. @throws std::invalid_argument when the sizes disagree, a number is NaN,
/// l > u somewhere, a ball is out of range or overlaps another, or the options are out of range.
QpResult SolveQp(const QpProblem& problem, const QpOptions& options = {},
                 const QpWarmStart& warm_start = {});

}  // namespace asip
