// Which target cells a camera pose sees in a given world (SPEC section 4 "seen"): frustum,
// range and incidence per cell, occlusion by walls once per cell column and by boxes per cell.
#pragma once

#include <cstdint>
#include <vector>

#include "geometry/occlusion_index.h"
#include "sensing/camera.h"
#include "world/target_surface.h"

namespace asip {

class VisibilityEvaluator {
 public:
  /// Keeps references to surface and occluders: both must outlive the evaluator. With
  /// max_gsd_mm > 0 a cell counts as seen only at a ground sampling distance of at most that
  /// (the evaluator's model, eval/view_quality.h: 1000 k d / cos(incidence) with
  /// k = 2 tan(hfov / 2) / image_width_px), mm/px.
  VisibilityEvaluator(const TargetSurface& surface, const OcclusionIndex& occluders,
                      const CameraModel& camera, double max_gsd_mm = 0.0);

  /// Appends to out the index of every cell seen from pose (ascending within a column).
  void SeenCells(const CameraPose& pose, std::vector<uint32_t>* out) const;
  /// Sets seen[i] = 1 for every cell seen from pose; seen has surface.cell_count() entries.
  void MarkSeen(const CameraPose& pose, std::vector<uint8_t>* seen) const;
  /// Whether `cell` is seen from pose: the same test as SeenCells, for one cell.
  bool Sees(const CameraPose& pose, uint32_t cell) const;
  /// Area (m^2) of the cells seen from pose.
  double SeenArea(const CameraPose& pose) const;

  const TargetSurface& surface() const { return surface_; }
  const CameraModel& camera() const { return camera_; }

 private:
  // Whether the point q of a face with normal n, in view from pose, is seen within the GSD
  // limit (always without one).
  bool WithinGsd(const CameraPose& pose, const Vec3& q, const Vec2& n) const;
  template <typename Emit>
  void ForEachSeen(const CameraPose& pose, Emit&& emit) const;
  const TargetSurface& surface_;
  const OcclusionIndex& occluders_;
  CameraModel camera_;
  CameraFrustum frustum_;
  double gsd_k_mm_ = 0.0;  // 1000 k, mm/px per m of range; 0: no GSD limit
  double max_gsd_mm_ = 0.0;
  // Column buckets on a square grid for the range query.
  Vec2 origin_ = Vec2::Zero();
  double bucket_m_ = 1.0;
  int nx_ = 1, ny_ = 1;
  std::vector<std::vector<int>> buckets_;
};

}  // namespace asip
