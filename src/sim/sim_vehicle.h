// The simulator's true world as a vehicle: the double integrator with the yaw-rate limit (under
// the actuator lag and wind gusts of the faults), the range sensors ray-cast against the true
// walls, obstacles and walking person, and the true clearance with its collisions, counted at
// every physics step. The flight logic sees the odometry estimate (state_estimate.h), and the
// scans, taken from the true pose, arrive registered at the estimated pose, as a real stack
// inserts them. The in-process mission flies it; the ROS simulator node drives it from
// setpoints.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "sim/faults.h"
#include "sim/moving_obstacle.h"
#include "sim/sim_options.h"
#include "sim/sim_sensors.h"
#include "sim/state_estimate.h"
#include "sim/vehicle.h"
#include "world/plan.h"
#include "world/scene.h"
#include "world/solids.h"

namespace asip {

/// Holds a reference to `truth` and to `o`, which must outlive it.
class SimVehicle : public Vehicle {
 public:
  /// At rest at the scene's start, yaw 0, time 0 (or at o.start).
  SimVehicle(const Scene& truth, const SimOptions& o);

  /// The odometry estimate (the true state without estimate errors).
  VehicleState state() const override { return estimate_; }
  void Start(ScanSink* sink) override;
  void Step(const Vec3& a, double yaw_goal, bool control, ScanSink* sink) override;
  bool NeedsLinkWatch() const override { return true; }
  /// From mission time limits.abort_at_s on: "mission aborted by the operator at T s at
  /// (X, Y, Z)", the true state's time and position (the mission takes no step after it).
  std::string StopReason() const override;

  /// The true state now.
  const VehicleState& true_state() const { return s_; }
  /// Entries into true clearance below the UAV radius so far.
  int collisions() const { return collisions_; }
  /// The least true clearance over all steps so far [m]; infinity before the first.
  double min_clearance_m() const { return min_clearance_; }
  /// The least distance from the true UAV position to the walking person's box [m];
  /// infinity without one.
  double min_person_distance_m() const { return min_person_; }
  /// Replaces each sample's state by the true one at its time (the estimate differs from it).
  void TrueTrajectory(std::vector<TrajectorySample>* trajectory) const;
  const SimSensors& sensors() const { return sensors_; }
  const StateEstimator& estimator() const { return estimator_; }
  const MovingObstacle& person() const { return person_; }

 private:
  const Scene& truth_;
  const SimOptions& o_;
  Solids solids_;
  SimSensors sensors_;
  double dt_;
  double t0_ = 0.0;  // mission time of the take-off [s]
  int64_t step_ = 0;
  VehicleState s_;
  VehicleState estimate_;
  StateEstimator estimator_;
  Disturbance disturbance_;
  MovingObstacle person_;
  std::vector<VehicleState> true_log_;  // per step, with an inexact estimator
  bool in_contact_ = false;
  int collisions_ = 0;
  double min_clearance_ = std::numeric_limits<double>::infinity();
  double min_person_ = std::numeric_limits<double>::infinity();
};

}  // namespace asip
