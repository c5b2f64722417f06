// The simulated range sensors (see sim_sensors.h).
#include "sim/sim_sensors.h"

#include <algorithm>
#include <cmath>

#include "sim/moving_obstacle.h"

namespace asip {
namespace {

// The down sensor's nearest return [m].
constexpr double kDownRangeMin = 0.05;

// Whether t lies in the window [at, at + length).
bool InWindow(double t, double at, double length) {
  return length > 0 && t >= at && t < at + length;
}

// The scan with the person's box in view, into sink.
void Emit(Scan scan, ScanSink::Sensor sensor, const MovingObstacle* person, ScanSink* sink) {
  if (person) person->Occlude(&scan);
  sink->Insert(scan, sensor);
}

}  // namespace

int StepsPer(double base_hz, double hz) {
  return std::max(1, static_cast<int>(std::lround(base_hz / hz)));
}

SimSensors::SimSensors(const Scene& truth, const SimOptions& o)
    : world_(BuildSensorWorld(truth, WorldKind::kTrue)),
      rng_(o.sensors.noise_seed),
      dt_(1.0 / o.control.physics_hz),
      faults_(o.faults) {
  const SimSensorOptions& s = o.sensors;
  const double physics_hz = o.control.physics_hz;
  lidar_.horizontal_beams = s.lidar_horizontal_beams;
  lidar_.vertical_beams = s.lidar_vertical_beams;
  lidar_.noise_std_m = s.lidar_noise_std_m;
  lidar_every_ = StepsPer(physics_hz, s.lidar_hz);
  if (s.depth_hz > 0) {
    depth_ = DepthFromCamera(o.camera, s.depth_width, s.depth_height);
    depth_.noise_std_m = s.lidar_noise_std_m;
    depth_every_ = StepsPer(physics_hz, s.depth_hz);
  }
  if (s.down_hz > 0) {
    down_.hfov_deg = down_.vfov_deg = s.down_fov_deg;
    down_.width = down_.height = s.down_rays;
    down_.range_min_m = kDownRangeMin;
    down_.range_max_m = s.down_range_m;
    down_.noise_std_m = s.lidar_noise_std_m;
    down_every_ = StepsPer(physics_hz, s.down_hz);
  }
}

void SimSensors::Start(const Vec3& p, double yaw, ScanSink* sink) {
  sink->Insert(SimulateLidar(world_, CameraPose{p, yaw, 0.0}, lidar_, &rng_),
               ScanSink::Sensor::kLidar);
  if (down_every_ > 0) {
    sink->Insert(SimulateDepth(world_, CameraPose{p, yaw, kDownSensorPitch}, down_, &rng_),
                 ScanSink::Sensor::kDown);
  }
}

void SimSensors::Update(int64_t step, const Vec3& p, double yaw, ScanSink* sink,
                        const MovingObstacle* person) {
  const double t = static_cast<double>(step) * dt_;
  if (step % lidar_every_ == 0 &&
      !InWindow(t, faults_.lidar_dropout_at_s, faults_.lidar_dropout_s)) {
    Emit(SimulateLidar(world_, CameraPose{p, yaw, 0.0}, lidar_, &rng_), ScanSink::Sensor::kLidar,
         person, sink);
  }
  if (depth_every_ > 0 && step % depth_every_ == 0 &&
      !InWindow(t, faults_.depth_dropout_at_s, faults_.depth_dropout_s)) {
    Emit(SimulateDepth(world_, CameraPose{p, yaw, 0.0}, depth_, &rng_), ScanSink::Sensor::kDepth,
         person, sink);
  }
  if (down_every_ > 0 && step % down_every_ == 0) {
    Emit(SimulateDepth(world_, CameraPose{p, yaw, kDownSensorPitch}, down_, &rng_),
         ScanSink::Sensor::kDown, person, sink);
  }
}

}  // namespace asip
