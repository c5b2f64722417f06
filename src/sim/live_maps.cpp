// The sensors and the live maps (see live_maps.h).
#include "sim/live_maps.h"

#include <algorithm>
#include <cmath>

namespace asip {
namespace {

// The down sensor's nearest return [m].
constexpr double kDownRangeMin = 0.05;
// Log-odds written into the obstacle maps for a sensor return: occupied for good [1].
constexpr float kReturnLogOdds = 100.0f;

VoxelMapOptions MapOptions(const SimOptions& o) {
  VoxelMapOptions m = o.map;
  m.insert_max_range_m = o.sensors.lidar_insert_range_m;
  return m;
}

}  // namespace

int StepsPer(double base_hz, double hz) {
  return std::max(1, static_cast<int>(std::lround(base_hz / hz)));
}

LiveMaps::LiveMaps(const Scene& truth, const SimOptions& o)
    : world_(BuildSensorWorld(truth, WorldKind::kTrue)),
      map_resolution_m_(o.map.resolution_m),
      map_(MakeSceneMap(truth, MapOptions(o))),
      obstacles_(MakeSceneMap(truth, MapOptions(o))),
      hits_(MakeSceneMap(truth, MapOptions(o))),
      unexplained_(MakeSceneMap(truth, MapOptions(o))),
      field_(truth, obstacles_, o.field),
      rng_(o.sensors.noise_seed) {
  map_.SeedFromScene(truth);
  obstacles_.SeedFromScene(truth);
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
  field_every_ = StepsPer(physics_hz, o.control.field_hz);
}

void LiveMaps::Start(const Vec3& p, double yaw) {
  Sense(p, yaw);
  if (down_every_ > 0) SenseDown(p, yaw);
  field_.Update(p);
}

void LiveMaps::Update(int64_t step, const Vec3& p, double yaw) {
  if (step % lidar_every_ == 0) Sense(p, yaw);
  if (depth_every_ > 0 && step % depth_every_ == 0) SenseDepth(p, yaw);
  if (down_every_ > 0 && step % down_every_ == 0) SenseDown(p, yaw);
  if (step % field_every_ == 0) field_.Update(p);
}

void LiveMaps::Sense(const Vec3& p, double yaw) {
  Insert(SimulateLidar(world_, CameraPose{p, yaw, 0.0}, lidar_, &rng_));
}

void LiveMaps::SenseDepth(const Vec3& p, double yaw) {
  Insert(SimulateDepth(world_, CameraPose{p, yaw, 0.0}, depth_, &rng_));
}

void LiveMaps::SenseDown(const Vec3& p, double yaw) {
  Insert(SimulateDepth(world_, CameraPose{p, yaw, -0.5 * kPi}, down_, &rng_));
}

void LiveMaps::Insert(const Scan& scan) {
  map_.InsertScan(scan);
  for (size_t i = 0; i < scan.points.size(); ++i) {
    if (!scan.hit[i]) continue;
    const Vec3i idx = obstacles_.IndexOf(scan.points[i]);
    hits_.SetLogOdds(idx, kReturnLogOdds);
    // A return the reference map does not explain is dilated by a voxel sideways and
    // downward (not upward, which would close the gap over a box): the sparse beams leave
    // gaps (edges of box tops) that must not look free.
    const bool known = field_.ReferenceDistance(scan.points[i]) < map_resolution_m_;
    const int r = known ? 0 : 1;
    for (int dz = -r; dz <= 0; ++dz) {
      for (int dy = -r; dy <= r; ++dy) {
        for (int dx = -r; dx <= r; ++dx) {
          obstacles_.SetLogOdds(idx + Vec3i(dx, dy, dz), kReturnLogOdds);
          if (!known) unexplained_.SetLogOdds(idx + Vec3i(dx, dy, dz), kReturnLogOdds);
        }
      }
    }
  }
}

}  // namespace asip
