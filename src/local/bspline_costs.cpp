// Values and analytic gradients of the B-spline cost terms over control points.
#include "local/bspline_costs.h"

#include <stdexcept>

namespace asip {

double ControlCost(const Eigen::Matrix3Xd& ctrl, const Eigen::Matrix3Xd& reference,
                   Eigen::Matrix3Xd* gradient) {
  if (reference.cols() != ctrl.cols()) {
    throw std::invalid_argument("ControlCost: reference and control points differ in number");
  }
  const Eigen::Matrix3Xd diff = ctrl - reference;
  if (gradient) *gradient += 2.0 * diff;
  return diff.squaredNorm();
}

double SmoothnessCost(const Eigen::Matrix3Xd& ctrl, Eigen::Matrix3Xd* gradient) {
  double cost = 0.0;
  const auto n = ctrl.cols();
  for (Eigen::Index i = 0; i + 3 < n; ++i) {
    const Vec3 j = ctrl.col(i + 3) - 3.0 * ctrl.col(i + 2) + 3.0 * ctrl.col(i + 1) - ctrl.col(i);
    cost += j.squaredNorm();
    if (gradient) {
      gradient->col(i + 3) += 2.0 * j;
      gradient->col(i + 2) -= 6.0 * j;
      gradient->col(i + 1) += 6.0 * j;
      gradient->col(i) -= 2.0 * j;
    }
  }
  return cost;
}

double CollisionCost(const Eigen::Matrix3Xd& ctrl, const CollisionField& field, double clearance,
                     Eigen::Matrix3Xd* gradient) {
  double cost = 0.0;
  Vec3 g;
  for (Eigen::Index i = 0; i < ctrl.cols(); ++i) {
    const double d = field.Distance(ctrl.col(i), gradient ? &g : nullptr);
    const double e = clearance - d;
    if (e <= 0.0) continue;
    cost += e * e;
    if (gradient) gradient->col(i) -= 2.0 * e * g;
  }
  return cost;
}

namespace {

// max(0, ||w||^2 / limit^2 - 1)^2 and its gradient with respect to w.
double Excess(const Vec3& w, double limit, Vec3* dw) {
  const double inv = 1.0 / (limit * limit);
  const double e = w.squaredNorm() * inv - 1.0;
  if (e <= 0.0) {
    dw->setZero();
    return 0.0;
  }
  *dw = 4.0 * e * inv * w;
  return e * e;
}

}  // namespace

double FeasibilityCost(const Eigen::Matrix3Xd& ctrl, double interval, double v_max, double a_max,
                       Eigen::Matrix3Xd* gradient) {
  if (!(interval > 0.0) || !(v_max > 0.0) || !(a_max > 0.0)) {
    throw std::invalid_argument("FeasibilityCost: interval, v_max and a_max must be > 0");
  }
  const double inv_dt = 1.0 / interval;
  const double inv_dt2 = inv_dt * inv_dt;
  const auto n = ctrl.cols();
  double cost = 0.0;
  Vec3 dw;
  for (Eigen::Index i = 0; i + 1 < n; ++i) {
    const Vec3 v = (ctrl.col(i + 1) - ctrl.col(i)) * inv_dt;
    cost += Excess(v, v_max, &dw);
    if (gradient) {
      gradient->col(i + 1) += dw * inv_dt;
      gradient->col(i) -= dw * inv_dt;
    }
  }
  for (Eigen::Index i = 0; i + 2 < n; ++i) {
    const Vec3 a = (ctrl.col(i + 2) - 2.0 * ctrl.col(i + 1) + ctrl.col(i)) * inv_dt2;
    cost += Excess(a, a_max, &dw);
    if (gradient) {
      gradient->col(i + 2) += dw * inv_dt2;
      gradient->col(i + 1) -= 2.0 * dw * inv_dt2;
      gradient->col(i) += dw * inv_dt2;
    }
  }
  return cost;
}

double WaypointCost(const Eigen::Matrix3Xd& ctrl, const std::vector<WaypointTarget>& waypoints,
                    double tolerance, Eigen::Matrix3Xd* gradient) {
  double cost = 0.0;
  const double tol2 = tolerance * tolerance;
  for (const WaypointTarget& w : waypoints) {
    const int k = w.knot;
    if (k < 0 || k + 2 >= ctrl.cols()) continue;
    const Vec3 d = (ctrl.col(k) + 4.0 * ctrl.col(k + 1) + ctrl.col(k + 2)) / 6.0 - w.p;
    const double excess = d.squaredNorm() - tol2;
    if (excess <= 0.0) continue;
    cost += excess * excess;
    if (gradient) {
      const Vec3 g = 4.0 * excess * d / 6.0;  // d/dB of excess^2, times dB/dP_k
      gradient->col(k) += g;
      gradient->col(k + 1) += 4.0 * g;
      gradient->col(k + 2) += g;
    }
  }
  return cost;
}

BsplineCostTerms TotalCost(const Eigen::Matrix3Xd& ctrl, const BsplineCostContext& c,
                           Eigen::Matrix3Xd* gradient) {
  BsplineCostTerms t;
  const BsplineCostWeights& w = c.weights;
  Eigen::Matrix3Xd g;
  Eigen::Matrix3Xd* gp = gradient ? &g : nullptr;
  auto add = [&](double weight, double* term, auto&& eval) {
    if (weight == 0.0) return;
    if (gp) g.setZero(3, ctrl.cols());
    *term = eval();
    t.total += weight * *term;
    if (gradient) *gradient += weight * g;
  };
  if (c.reference) add(w.control, &t.control, [&] { return ControlCost(ctrl, *c.reference, gp); });
  add(w.smooth, &t.smooth, [&] { return SmoothnessCost(ctrl, gp); });
  if (c.field) {
    add(w.collision, &t.collision, [&] { return CollisionCost(ctrl, *c.field, c.clearance, gp); });
  }
  add(w.feasibility, &t.feasibility,
      [&] { return FeasibilityCost(ctrl, c.interval, c.v_max, c.a_max, gp); });
  if (c.waypoints && !c.waypoints->empty()) {
    add(w.waypoint, &t.waypoint,
        [&] { return WaypointCost(ctrl, *c.waypoints, c.waypoint_tolerance, gp); });
  }
  return t;
}

}  // namespace asip
