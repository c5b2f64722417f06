// The odometry estimate of the simulated UAV: what the flight logic and the live map see of
// the true state (faults.h, EstimateOptions), and the odometry's loss for a time window.
#pragma once

#include <random>

#include "sim/faults.h"
#include "sim/vehicle.h"

namespace asip {

/// Per physics step of dt, the estimate of the true state: true + drift + white noise. The
/// drift is a random walk (std drift_m_per_sqrt_s * sqrt(dt) per step and axis); relocalisation
/// jumps arrive as a Poisson process and replace the drift by a fresh offset. While the
/// odometry is lost (f.odom_lost_at_s for f.odom_lost_s) the estimate stays the last one, its
/// odom_age_s growing, and only t follows the clock. Draws from one stream seeded with f.seed.
/// The accelerometer never stops: every estimate carries the true acceleration plus a constant
/// bias (imu_bias_m_s2, drawn once from a stream of its own), which the flight logic integrates
/// while the odometry is lost. Wind and actuator lag are in that reading, as on a real IMU.
class StateEstimator {
 public:
  StateEstimator(const FaultOptions& f, double dt);

  /// The estimate of `truth` (at truth.t), advancing the drift by one step; `accel` is the
  /// acceleration that acted on the UAV during the step [m/s^2].
  VehicleState Estimate(const VehicleState& truth, const Vec3& accel);
  const Vec3& imu_bias() const { return imu_bias_; }  ///< the accelerometer's bias [m/s^2]
  /// Whether the estimate equals the true state at every step (no noise, drift, jump or loss).
  bool exact() const { return exact_; }
  const Vec3& drift() const { return drift_; }  ///< the position drift now [m]
  int jumps() const { return jumps_; }          ///< relocalisation jumps so far

 private:
  // The odometry part of the estimate: true + drift + noise, or the last one while lost.
  VehicleState EstimateOdometry(const VehicleState& truth);

  const FaultOptions& f_;
  double dt_;
  bool exact_;
  std::mt19937_64 rng_;
  Vec3 drift_ = Vec3::Zero();
  Vec3 imu_bias_ = Vec3::Zero();
  int jumps_ = 0;
  VehicleState last_;  // the last estimate delivered before the odometry was lost
};

}  // namespace asip
