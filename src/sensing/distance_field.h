// A local Euclidean signed distance field of the occupancy map in a window around the UAV
// (exact EDT, Felzenszwalb-Huttenlocher, separable in x, y, z), with trilinear queries.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "sensing/voxel_map.h"

namespace asip {

/// Squared distances (in voxel units) from each of n samples to the nearest site (f[q] = 0)
/// along one line; f[q] = +infinity marks a non-site. The exact 1D transform of a sampled
/// function (Felzenszwalb and Huttenlocher 2012): d[q] = min_p (q - p)^2 + f[p].
void DistanceTransform1d(const double* f, int n, double* d, int* v, double* z);

/// Line buffers of SquaredEdt, kept by callers between transforms.
struct EdtScratch {
  std::vector<double> f, d, z;
  std::vector<int> v;
};

/// Squared Euclidean distance (voxels squared) from every voxel of an n.x() x n.y() x n.z()
/// box (x fastest) to the nearest voxel with site != 0, separably along x, then y, then z;
/// +infinity where the box has no site. Every value is an integer, exact in float.
void SquaredEdt(const std::vector<uint8_t>& site, const Vec3i& n, std::vector<float>* sq,
                EdtScratch* scratch);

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

  DistanceFieldOptions options_;
  double res_ = 0.1;
  Vec3i lo_ = Vec3i::Zero();
  Vec3i n_ = Vec3i::Zero();
  double max_distance_ = 0.0;
  std::vector<float> dist_;
  // Scratch buffers kept between updates.
  EdtScratch scratch_;
  std::vector<float> g_, in_;
  std::vector<uint8_t> occupied_, free_;
};

/// Trilinear interpolation at u (in voxel-centre units of a box of n voxels, clamped to the
/// box) of the values at(x, y, z), x, y, z local to the box, of voxels of side res, with its
/// gradient (1/m times the value's unit) when requested.
template <typename At>
double Trilinear(const Vec3& u, const Vec3i& n, double res, const At& at, Vec3* gradient) {
  int i0[3], i1[3];
  double f[3];
  for (int k = 0; k < 3; ++k) {
    i0[k] = std::clamp(static_cast<int>(std::floor(u[k])), 0, std::max(n[k] - 2, 0));
    i1[k] = std::min(i0[k] + 1, n[k] - 1);
    f[k] = std::clamp(u[k] - i0[k], 0.0, 1.0);
  }
  double v[2][2][2];
  for (int a = 0; a < 2; ++a)
    for (int b = 0; b < 2; ++b)
      for (int c = 0; c < 2; ++c)
        v[a][b][c] = at(a ? i1[0] : i0[0], b ? i1[1] : i0[1], c ? i1[2] : i0[2]);
  const double fx = f[0], fy = f[1], fz = f[2];
  auto lerp = [](double a, double b, double t) { return a + t * (b - a); };
  const double c00 = lerp(v[0][0][0], v[1][0][0], fx), c10 = lerp(v[0][1][0], v[1][1][0], fx);
  const double c01 = lerp(v[0][0][1], v[1][0][1], fx), c11 = lerp(v[0][1][1], v[1][1][1], fx);
  const double c0 = lerp(c00, c10, fy), c1 = lerp(c01, c11, fy);
  if (gradient) {
    const double dx = (1 - fy) * (1 - fz) * (v[1][0][0] - v[0][0][0]) +
                      fy * (1 - fz) * (v[1][1][0] - v[0][1][0]) +
                      (1 - fy) * fz * (v[1][0][1] - v[0][0][1]) +
                      fy * fz * (v[1][1][1] - v[0][1][1]);
    const double dy = (1 - fz) * (c10 - c00) + fz * (c11 - c01);
    const double dz = c1 - c0;
    *gradient = Vec3(dx, dy, dz) / res;
  }
  return lerp(c0, c1, fz);
}

}  // namespace asip
