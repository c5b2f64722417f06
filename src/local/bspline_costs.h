// The cost terms of the static planner's B-spline optimisation (after ViGO), each a function of
// the control points with its analytic gradient: control, smoothness, collision, feasibility.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "local/collision_field.h"

namespace asip {

/// Every function below returns its cost and, when `gradient` is not null, ADDS the cost's
/// gradient with respect to each control point to the matching column of *gradient (3 x n, the
/// caller zeroes it). Control points are 3 x n, columns in curve order.

/// J_control = sum_i ||P_i - R_i||^2 [m^2]: deviation of the control points from the guide
/// control points R (sampled from the input path), which keeps the curve near the viewpoints.
double ControlCost(const Eigen::Matrix3Xd& ctrl, const Eigen::Matrix3Xd& reference,
                   Eigen::Matrix3Xd* gradient);

/// J_smooth = sum_i ||P_{i+3} - 3 P_{i+2} + 3 P_{i+1} - P_i||^2 [m^2]: squared third differences,
/// proportional to the integral of squared jerk for a fixed knot interval.
double SmoothnessCost(const Eigen::Matrix3Xd& ctrl, Eigen::Matrix3Xd* gradient);

/// J_collision = sum_i max(0, clearance - d(P_i))^2 [m^2] with d the field's distance. By the
/// convex hull property, control points kept clear keep the curve nearly as clear.
double CollisionCost(const Eigen::Matrix3Xd& ctrl, const CollisionField& field, double clearance,
                     Eigen::Matrix3Xd* gradient);

/// J_feasibility = sum_i max(0, ||V_i||^2 / v_max^2 - 1)^2 + sum_i max(0, ||A_i||^2 / a_max^2 -
/// 1)^2 [-] over the velocity control points V_i = (P_{i+1} - P_i) / dt and the acceleration
/// control points A_i = (P_{i+2} - 2 P_{i+1} + P_i) / dt^2 (which bound speed and acceleration).
double FeasibilityCost(const Eigen::Matrix3Xd& ctrl, double interval, double v_max, double a_max,
                       Eigen::Matrix3Xd* gradient);

/// A point the curve must pass near: the cubic's position at knot t_k = k dt, which is
/// (P_k + 4 P_{k+1} + P_{k+2}) / 6.
struct WaypointTarget {
  int knot = 0;           ///< k, in 0..num_segments
  Vec3 p = Vec3::Zero();  ///< the point [m]
};

/// J_waypoint = sum_j max(0, ||B(t_kj) - w_j||^2 - tolerance^2)^2 [m^4]: zero while the curve is
/// within `tolerance` of every waypoint at its knot, which keeps the viewpoints on the curve
/// while the smoothness term rounds the corners between them.
double WaypointCost(const Eigen::Matrix3Xd& ctrl, const std::vector<WaypointTarget>& waypoints,
                    double tolerance, Eigen::Matrix3Xd* gradient);

/// Weights of the terms, a_control J_control + a_smooth J_smooth + a_collision J_collision +
/// a_feasibility J_feasibility + a_waypoint J_waypoint.
struct BsplineCostWeights {
  double control = 1.0;      ///< a_control [1/m^2]
  double smooth = 10.0;      ///< a_smooth [1/m^2]
  double collision = 100.0;  ///< a_collision [1/m^2]
  double feasibility = 1.0;  ///< a_feasibility [-]
  double waypoint = 1e6;     ///< a_waypoint [1/m^4]
};

/// The terms' values at one set of control points (unweighted) and the weighted total.
struct BsplineCostTerms {
  double control = 0.0;
  double smooth = 0.0;
  double collision = 0.0;
  double feasibility = 0.0;
  double waypoint = 0.0;
  double total = 0.0;
};

/// Everything the total cost depends on besides the control points.
struct BsplineCostContext {
  const Eigen::Matrix3Xd* reference = nullptr;             ///< guide control points R (3 x n)
  const CollisionField* field = nullptr;                   ///< obstacles; null skips J_collision
  double clearance = 0.5;                                  ///< distance J_collision asks for [m]
  double interval = 0.25;                                  ///< knot interval dt [s]
  double v_max = 1.0;                                      ///< [m/s]
  double a_max = 1.0;                                      ///< [m/s^2]
  const std::vector<WaypointTarget>* waypoints = nullptr;  ///< null or empty skips J_waypoint
  double waypoint_tolerance = 0.1;  ///< distance J_waypoint allows at each waypoint [m]
  BsplineCostWeights weights;
};

/// Weighted total cost with every term; gradient (3 x n) ADDED as above when not null.
BsplineCostTerms TotalCost(const Eigen::Matrix3Xd& ctrl, const BsplineCostContext& context,
                           Eigen::Matrix3Xd* gradient);

}  // namespace asip
