// Surface regions of a frame from its depth and pose alone: each pixel lifted into the world
// and assigned to the target face of the reference map whose plane it lies on (within a
// tolerance), so a region is the part of one wall face that the frame sees. Floor, ceiling,
// hidden obstacles and anything off the map's faces get no region. This stands in for the
// region proposals of a segmentation model, with the map as the prior.
#pragma once

#include <vector>

#include "imaging/pinhole.h"
#include "world/target_surface.h"

namespace asip {

/// A bucket grid over the target faces for point-to-face queries.
class FaceIndex {
 public:
  FaceIndex(std::vector<Face> faces, double wall_height, double bucket_m = 0.5);

  const std::vector<Face>& faces() const { return faces_; }
  double wall_height() const { return wall_height_; }
  /// The face nearest q within tolerance_m (m) whose free side q is on or near, or -1.
  int Lookup(const Vec3& q, double tolerance_m) const;

 private:
  std::vector<Face> faces_;
  double wall_height_ = 3.0;
  Vec2 origin_ = Vec2::Zero();
  double bucket_m_ = 0.5;
  int nx_ = 1, ny_ = 1;
  std::vector<std::vector<int>> buckets_;
};

/// Per pixel of a depth image (m along the optical axis, 0 = none): target face + 1, or 0 (also
/// for depths beyond max_depth_m, the camera's useful range).
std::vector<int> FaceRegions(const FaceIndex& index, const Intrinsics& k, const CameraPose& pose,
                             const std::vector<float>& depth, double tolerance_m,
                             double max_depth_m);

}  // namespace asip
