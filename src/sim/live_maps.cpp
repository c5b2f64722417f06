// The live maps (see live_maps.h).
#include "sim/live_maps.h"

#include "sim/sim_sensors.h"

namespace asip {
namespace {

// Log-odds written into the obstacle maps for a sensor return: occupied for good [1].
constexpr float kReturnLogOdds = 100.0f;

VoxelMapOptions MapOptions(const SimOptions& o) {
  VoxelMapOptions m = o.map;
  m.insert_max_range_m = o.sensors.lidar_insert_range_m;
  return m;
}

}  // namespace

LiveMaps::LiveMaps(const Scene& reference, const SimOptions& o)
    : map_resolution_m_(o.map.resolution_m),
      map_(MakeSceneMap(reference, MapOptions(o))),
      obstacles_(MakeSceneMap(reference, MapOptions(o))),
      hits_(MakeSceneMap(reference, MapOptions(o))),
      unexplained_(MakeSceneMap(reference, MapOptions(o))),
      field_(reference, obstacles_, o.field) {
  map_.SeedFromScene(reference);
  obstacles_.SeedFromScene(reference);
  field_every_ = StepsPer(o.control.physics_hz, o.control.field_hz);
}

void LiveMaps::Start(const Vec3& p) { field_.Update(p); }

void LiveMaps::Update(int64_t step, const Vec3& p) {
  if (step % field_every_ == 0) field_.Update(p);
}

void LiveMaps::Insert(const Scan& scan, Sensor /*sensor*/) {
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
          if (known) continue;
          const Vec3i q = idx + Vec3i(dx, dy, dz);
          if (unexplained_.Contains(q) && unexplained_.StateAt(q) != VoxelState::kOccupied) {
            unexplained_list_.push_back(q);
          }
          unexplained_.SetLogOdds(q, kReturnLogOdds);
        }
      }
    }
  }
}

}  // namespace asip
