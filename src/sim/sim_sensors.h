// The simulated UAV's range sensors in the true world: the LiDAR, the depth camera and the down
// sensor at their rates, ray-cast against the true world's walls and obstacles.
#pragma once

#include <cstdint>
#include <random>

#include "sensing/depth_camera.h"
#include "sensing/lidar.h"
#include "sim/sim_options.h"
#include "sim/vehicle.h"
#include "world/scene.h"

namespace asip {

class MovingObstacle;

/// The sensors of o.sensors at their rates, in physics steps of o.control.physics_hz; the
/// range noise is drawn from one stream seeded with o.sensors.noise_seed. The LiDAR and the
/// depth camera are silent during their dropout windows of o.faults.
class SimSensors {
 public:
  SimSensors(const Scene& truth, const SimOptions& o);

  /// The first look from the start: a LiDAR scan and the down sensor.
  void Start(const Vec3& p, double yaw, ScanSink* sink);
  /// After physics step `step`: the sensors due at it; `person`, if any, is seen too.
  void Update(int64_t step, const Vec3& p, double yaw, ScanSink* sink,
              const MovingObstacle* person = nullptr);

  const LidarModel& lidar() const { return lidar_; }
  /// The depth camera's model; depth_every() == 0 when there is none.
  const DepthCameraModel& depth() const { return depth_; }
  const DepthCameraModel& down() const { return down_; }
  int lidar_every() const { return lidar_every_; }
  int depth_every() const { return depth_every_; }
  int down_every() const { return down_every_; }

 private:
  RayCaster world_;
  LidarModel lidar_;
  DepthCameraModel depth_;
  DepthCameraModel down_;
  int lidar_every_ = 5;
  int depth_every_ = 0;  // 0: no depth camera
  int down_every_ = 0;   // 0: no down sensor
  std::mt19937_64 rng_;  // range noise
  double dt_;            // physics step [s]
  const FaultOptions& faults_;
};

/// The down sensor's pose pitch: straight down [rad].
constexpr double kDownSensorPitch = -0.5 * kPi;

/// Physics steps per period of a rate `hz` at the physics rate `base_hz` (at least 1).
int StepsPer(double base_hz, double hz);

}  // namespace asip
