// The live maps that the range sensors' returns build, with the distance field over them that
// the local planners, the MPC and the guard see.
#pragma once

#include <cstdint>
#include <vector>

#include "sensing/voxel_map.h"
#include "sim/map_field.h"
#include "sim/sim_options.h"
#include "sim/vehicle.h"
#include "world/scene.h"

namespace asip {

/// Four maps of the reference scene's bounds: the sensors' log-odds map, the obstacle map
/// (reference walls and every return so far: what the planners avoid, under field()), the
/// returns alone, and the dilated returns the reference map does not explain; the field is
/// recomputed at o.control.field_hz (in physics steps of o.control.physics_hz). Holds a
/// reference to `reference`, which must outlive it; its obstacles, if any, are not used.
class LiveMaps : public ScanSink {
 public:
  LiveMaps(const Scene& reference, const SimOptions& o);
  LiveMaps(const LiveMaps&) = delete;  // the field refers to the obstacle map
  LiveMaps& operator=(const LiveMaps&) = delete;

  /// A scan into the log-odds map; its returns also into the obstacle maps, where they stay:
  /// a static world's surfaces are not erased by later rays grazing past them.
  void Insert(const Scan& scan, Sensor sensor) override;
  /// The field around p (after the first look from the start).
  void Start(const Vec3& p);
  /// After physics step `step`: the field update around p when due.
  void Update(int64_t step, const Vec3& p);

  const VoxelMap& map() const { return map_; }                  ///< log-odds (SPEC section 6)
  const VoxelMap& obstacles() const { return obstacles_; }      ///< what the planners avoid
  const VoxelMap& hits() const { return hits_; }                ///< what the sensors revealed
  const VoxelMap& unexplained() const { return unexplained_; }  ///< not in the reference map
  /// The voxels of unexplained(), in the order they became occupied (for incremental readers).
  const std::vector<Vec3i>& unexplained_voxels() const { return unexplained_list_; }
  const VoxelMapField& field() const { return field_; }

 private:
  double map_resolution_m_;
  int field_every_ = 10;
  VoxelMap map_;
  VoxelMap obstacles_;
  VoxelMap hits_;
  VoxelMap unexplained_;
  std::vector<Vec3i> unexplained_list_;
  VoxelMapField field_;
};

}  // namespace asip
