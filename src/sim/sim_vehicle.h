// The simulator's true world as a vehicle: the double integrator with the yaw-rate limit, the
// range sensors ray-cast against the true walls and obstacles, and the true clearance with
// its collisions, counted at every physics step. The in-process mission flies it; the ROS
// simulator node drives it from setpoints.
#pragma once

#include <limits>

#include "sim/sim_options.h"
#include "sim/sim_sensors.h"
#include "sim/vehicle.h"
#include "world/scene.h"
#include "world/solids.h"

namespace asip {

/// Holds a reference to `truth` and to `o`, which must outlive it.
class SimVehicle : public Vehicle {
 public:
  /// At rest at the scene's start, yaw 0.
  SimVehicle(const Scene& truth, const SimOptions& o);

  VehicleState state() const override { return s_; }
  void Start(ScanSink* sink) override;
  void Step(const Vec3& a, double yaw_goal, bool control, ScanSink* sink) override;

  /// Entries into true clearance below the UAV radius so far.
  int collisions() const { return collisions_; }
  /// The least true clearance over all steps so far [m]; infinity before the first.
  double min_clearance_m() const { return min_clearance_; }
  const SimSensors& sensors() const { return sensors_; }

 private:
  const Scene& truth_;
  const SimOptions& o_;
  Solids solids_;
  SimSensors sensors_;
  double dt_;
  int64_t step_ = 0;
  VehicleState s_;
  bool in_contact_ = false;
  int collisions_ = 0;
  double min_clearance_ = std::numeric_limits<double>::infinity();
};

}  // namespace asip
