// A local Euclidean signed distance field of the occupancy map in a window around the UAV
// (exact EDT, Felzenszwalb-Huttenlocher, separable in x, y, z), with trilinear queries.
#pragma once

#include <vector>

#include "sensing/voxel_map.h"

namespace asip {

struct DistanceFieldOptions {
  Vec3 half_extent_m = Vec3(4.0, 4.0, 2.0);  ///< half size of the window around its centre, m
  UnknownAs unknown = UnknownAs::kFree;      ///< how never-observed voxels count
  bool outside_map_occupied = false;         ///< window voxels outside the map count as occupied
};

/// Distances are between voxel centres, in metres: at a free voxel the distance to the nearest
/// occupied voxel of the window, at an occupied voxel minus the distance to the nearest free
/// one, so that the trilinear interpolant crosses zero on the faces between them. Obstacles
/// outside the window are not seen: a distance is exact while it is smaller than the distance
/// to the window's edge. With no obstacle in the window every distance is max_distance().
class DistanceField {
 public:
  explicit DistanceField(const DistanceFieldOptions& options = {});

  /// Recomputes the window (the map's voxels within half_extent_m of centre) from the map.
  void Update(const VoxelMap& map, const Vec3& centre);

  /// Signed distance at a voxel centre, m; max_distance() outside the window.
  double DistanceAt(const Vec3i& index) const;
  /// Trilinear interpolation of the voxel-centre distances at p, m.
  double Distance(const Vec3& p) const;
  /// The same and its gradient (of the interpolant, 1/m * m); zero gradient outside the window.
  double Distance(const Vec3& p, Vec3* gradient) const;
  /// True when p lies between the centres of the window's outermost voxels.
  bool InWindow(const Vec3& p) const;

  const DistanceFieldOptions& options() const { return options_; }
  /// First voxel index of the window and its size in voxels (zero before the first Update).
  const Vec3i& lo() const { return lo_; }
  const Vec3i& size() const { return n_; }
  double resolution() const { return res_; }
  /// The value reported where no obstacle is in reach: the window's diagonal, m.
  double max_distance() const { return max_distance_; }

 private:
  float At(int x, int y, int z) const {
    return dist_[static_cast<size_t>(x) +
                 static_cast<size_t>(n_.x()) * (y + static_cast<size_t>(n_.y()) * z)];
  }
  void Transform(const std::vector<uint8_t>& site, std::vector<float>* sq) const;

  DistanceFieldOptions options_;
  double res_ = 0.1;
  Vec3i lo_ = Vec3i::Zero();
  Vec3i n_ = Vec3i::Zero();
  double max_distance_ = 0.0;
  std::vector<float> dist_;
  // Scratch buffers kept between updates.
  mutable std::vector<double> f_, d_, z_;
  mutable std::vector<int> v_;
  mutable std::vector<float> g_, in_;
  std::vector<uint8_t> occupied_, free_;
};

/// Squared distances (in voxel units) from each of n samples to the nearest site (f[q] = 0)
/// along one line; f[q] = +infinity marks a non-site. The exact 1D transform of a sampled
/// function (Felzenszwalb and Huttenlocher 2012): d[q] = min_p (q - p)^2 + f[p].
void DistanceTransform1d(const double* f, int n, double* d, int* v, double* z);

}  // namespace asip
