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
class StateEstimator {
 public:
  StateEstimator(const FaultOptions& f, double dt);

  /// The estimate of `truth` (at truth.t), advancing the drift by one step.
  VehicleState Estimate(const VehicleState& truth);
  /// Whether the estimate equals the true state at every step (no noise, drift, jump or loss).
  bool exact() const { return exact_; }
  const Vec3& drift() const { return drift_; }  ///< the position drift now [m]
  int jumps() const { return jumps_; }          ///< relocalisation jumps so far

 private:
  const FaultOptions& f_;
  double dt_;
  bool exact_;
  std::mt19937_64 rng_;
  Vec3 drift_ = Vec3::Zero();
  int jumps_ = 0;
  VehicleState last_;  // the last estimate delivered before the odometry was lost
};

}  // namespace asip
