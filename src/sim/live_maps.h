// The UAV's range sensors in the true world and the live maps their returns build, with the
// distance field over them that the local planners, the MPC and the guard see.
#pragma once

#include <cstdint>
#include <random>

#include "sensing/depth_camera.h"
#include "sensing/lidar.h"
#include "sensing/voxel_map.h"
#include "sim/map_field.h"
#include "sim/sim_options.h"
#include "world/scene.h"

namespace asip {

/// The LiDAR, the depth camera and the down sensor at their rates (in physics steps of
/// o.control.physics_hz), and four maps of `truth`'s bounds: the sensors' log-odds map, the
/// obstacle map (reference walls and every return so far: what the planners avoid, under
/// field()), the returns alone, and the dilated returns the reference map does not explain.
/// Holds a reference to `truth`, which must outlive it.
class LiveMaps {
 public:
  LiveMaps(const Scene& truth, const SimOptions& o);
  LiveMaps(const LiveMaps&) = delete;  // the field refers to the obstacle map
  LiveMaps& operator=(const LiveMaps&) = delete;

  /// The first look from the start: a LiDAR scan, the down sensor, the field around p.
  void Start(const Vec3& p, double yaw);
  /// After physics step `step`: the sensors due at it, then the field update when due.
  void Update(int64_t step, const Vec3& p, double yaw);

  const VoxelMap& map() const { return map_; }                  ///< log-odds (SPEC section 6)
  const VoxelMap& obstacles() const { return obstacles_; }      ///< what the planners avoid
  const VoxelMap& hits() const { return hits_; }                ///< what the sensors revealed
  const VoxelMap& unexplained() const { return unexplained_; }  ///< not in the reference map
  const VoxelMapField& field() const { return field_; }

 private:
  void Sense(const Vec3& p, double yaw);
  void SenseDepth(const Vec3& p, double yaw);
  void SenseDown(const Vec3& p, double yaw);
  // A scan into the log-odds map; its returns also into the obstacle maps, where they stay: a
  // static world's surfaces are not erased by later rays grazing past them.
  void Insert(const Scan& scan);

  RayCaster world_;
  double map_resolution_m_;
  LidarModel lidar_;
  DepthCameraModel depth_;
  DepthCameraModel down_;
  int lidar_every_ = 5, field_every_ = 10;
  int depth_every_ = 0;  // 0: no depth camera
  int down_every_ = 0;   // 0: no down sensor
  VoxelMap map_;
  VoxelMap obstacles_;
  VoxelMap hits_;
  VoxelMap unexplained_;
  VoxelMapField field_;
  std::mt19937_64 rng_;  // range noise
};

/// Physics steps per period of a rate `hz` at the physics rate `base_hz` (at least 1).
int StepsPer(double base_hz, double hz);

}  // namespace asip
