// The live map as a CollisionField: distance window plus reference walls, occupied voxels
// gathered in buckets around the UAV.
#include "sim/map_field.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace asip {

VoxelMapField::VoxelMapField(const Scene& reference, const VoxelMap& map,
                             const MapFieldOptions& options)
    : map_(map),
      solids_(reference),
      planar_(solids_, Xy(map.min_corner()), Xy(map.max_corner())),
      wall_height_(reference.wall_height),
      options_(options),
      sdf_(UnknownAs::kFree) {}

bool VoxelMapField::IsSurfaceVoxel(const Vec3i& index) const {
  static const Vec3i kSteps[6] = {Vec3i(1, 0, 0),  Vec3i(-1, 0, 0), Vec3i(0, 1, 0),
                                  Vec3i(0, -1, 0), Vec3i(0, 0, 1),  Vec3i(0, 0, -1)};
  for (const Vec3i& s : kSteps) {
    if (map_.StateAt(index + s) != VoxelState::kOccupied) return true;
  }
  return false;
}

std::vector<VoxelMapField::Surface>& VoxelMapField::BucketOf(const Vec3i& index) {
  const Vec3i b = (index - map_.lo()) / bucket_voxels_;
  return buckets_[b.x() +
                  static_cast<size_t>(nb_.x()) * (b.y() + static_cast<size_t>(nb_.y()) * b.z())];
}

void VoxelMapField::RebuildBuckets() {
  const double res = map_.resolution();
  bucket_voxels_ = std::max(1, static_cast<int>(std::lround(options_.bucket_m / res)));
  const Vec3i n = map_.size();
  for (int k = 0; k < 3; ++k) nb_[k] = std::max(1, (n[k] + bucket_voxels_ - 1) / bucket_voxels_);
  buckets_.assign(static_cast<size_t>(nb_.x()) * nb_.y() * nb_.z(), {});
  surface_.assign(static_cast<size_t>(n.x()) * n.y() * n.z(), 0);
  uint32_t li = 0;
  for (int z = 0; z < n.z(); ++z) {
    for (int y = 0; y < n.y(); ++y) {
      for (int x = 0; x < n.x(); ++x, ++li) {
        const Vec3i idx = map_.lo() + Vec3i(x, y, z);
        if (map_.StateAt(idx) != VoxelState::kOccupied || !IsSurfaceVoxel(idx)) continue;
        surface_[li] = 1;
        BucketOf(idx).push_back({li, map_.CenterOf(idx)});  // in ascending order
      }
    }
  }
}

void VoxelMapField::RefreshSurface(const Vec3i& index) {
  if (!map_.Contains(index)) return;
  const Vec3i c = index - map_.lo();
  const uint32_t li =
      static_cast<uint32_t>(c.x() + static_cast<size_t>(map_.size().x()) *
                                        (c.y() + static_cast<size_t>(map_.size().y()) * c.z()));
  const bool surface = map_.StateAt(index) == VoxelState::kOccupied && IsSurfaceVoxel(index);
  if (surface == static_cast<bool>(surface_[li])) return;
  surface_[li] = surface;
  std::vector<Surface>& bucket = BucketOf(index);
  const Surface entry{li, map_.CenterOf(index)};
  const auto at = std::lower_bound(bucket.begin(), bucket.end(), entry);
  if (surface) {
    bucket.insert(at, entry);
  } else {
    bucket.erase(at);
  }
}

void VoxelMapField::Update(const Vec3& centre) {
  sdf_.Update(map_);
  if (sdf_.rebuilt()) {
    RebuildBuckets();
  } else {
    static const Vec3i kAround[7] = {Vec3i(0, 0, 0), Vec3i(1, 0, 0),  Vec3i(-1, 0, 0),
                                     Vec3i(0, 1, 0), Vec3i(0, -1, 0), Vec3i(0, 0, 1),
                                     Vec3i(0, 0, -1)};
    for (const Vec3i& v : sdf_.flipped()) {
      for (const Vec3i& s : kAround) RefreshSurface(v + s);
    }
  }
  // The window of a DistanceField of this half extent, clipped to the grid.
  const double res = map_.resolution();
  const Vec3i half = (options_.window_half_extent_m / res).array().round().cast<int>().max(0);
  const Vec3i lo = (map_.IndexOf(centre) - half).cwiseMax(map_.lo());
  const Vec3i hi = (map_.IndexOf(centre) + half).cwiseMin(map_.lo() + map_.size() - Vec3i::Ones());
  window_lo_ = lo;
  window_n_ = (hi - lo + Vec3i::Ones()).cwiseMax(0);
}

bool VoxelMapField::InWindow(const Vec3& p) const {
  if ((window_n_.array() <= 0).any()) return false;
  const Vec3 u = p / map_.resolution() - Vec3::Constant(0.5) - window_lo_.cast<double>();
  return (u.array() >= 0.0).all() &&
         (u.array() <= (window_n_ - Vec3i::Ones()).cast<double>().array()).all();
}

double VoxelMapField::ReferenceDistance(const Vec3& p, Vec3* gradient) const {
  const Vec2 xy = Xy(p);
  auto planar = [&](const Vec2& q) { return planar_.Signed(q); };
  const double d_wall = planar(xy);
  const double d_floor = p.z();
  const double d_ceiling = wall_height_ - p.z();
  const double d = std::min({d_wall, d_floor, d_ceiling});
  if (gradient) {
    if (d == d_floor) {
      *gradient = Vec3(0, 0, 1);
    } else if (d == d_ceiling) {
      *gradient = Vec3(0, 0, -1);
    } else {
      constexpr double h = 1e-3;
      const double gx = (planar(xy + Vec2(h, 0)) - planar(xy - Vec2(h, 0))) / (2 * h);
      const double gy = (planar(xy + Vec2(0, h)) - planar(xy - Vec2(0, h))) / (2 * h);
      *gradient = Vec3(gx, gy, 0);
    }
  }
  return d;
}

double VoxelMapField::Distance(const Vec3& p, Vec3* gradient) const {
  Vec3 g_ref;
  const double d_ref = ReferenceDistance(p, gradient ? &g_ref : nullptr);
  if (!InWindow(p)) {
    if (gradient) *gradient = g_ref;
    return d_ref;
  }
  // Interpolated in the window's own coordinates, as a DistanceField over it would.
  const double res = map_.resolution();
  const Vec3 u = p / res - Vec3::Constant(0.5) - window_lo_.cast<double>();
  const Vec3i o = window_lo_ - sdf_.lo();
  Vec3 g_win;
  const double d_win = Trilinear(
      u, window_n_, res,
      [&](int x, int y, int z) { return sdf_.At(o.x() + x, o.y() + y, o.z() + z); },
      gradient ? &g_win : nullptr);
  if (d_win < d_ref) {
    if (gradient) *gradient = g_win;
    return d_win;
  }
  if (gradient) *gradient = g_ref;
  return d_ref;
}

std::vector<Vec3> VoxelMapField::OccupiedNear(const Vec3& p, double radius) const {
  std::vector<Vec3> out;
  if (buckets_.empty()) return out;
  const Vec3i n = map_.size();
  const Vec3i lo =
      ((map_.IndexOf(p - Vec3::Constant(radius)) - map_.lo()).cwiseMax(0)) / bucket_voxels_;
  const Vec3i hi =
      ((map_.IndexOf(p + Vec3::Constant(radius)) - map_.lo()).cwiseMin(n - Vec3i::Ones())) /
      bucket_voxels_;
  const double r2 = radius * radius;
  for (int z = lo.z(); z <= hi.z(); ++z) {
    for (int y = lo.y(); y <= hi.y(); ++y) {
      for (int x = lo.x(); x <= hi.x(); ++x) {
        const auto& bucket =
            buckets_[x + static_cast<size_t>(nb_.x()) * (y + static_cast<size_t>(nb_.y()) * z)];
        for (const Surface& s : bucket) {
          if ((s.centre - p).squaredNorm() <= r2) out.push_back(s.centre);
        }
      }
    }
  }
  return out;
}

bool AnyOccupiedWithin(const VoxelMap& map, const Vec3& p, double radius) {
  const Vec3i lo = map.IndexOf(p - Vec3::Constant(radius));
  const Vec3i hi = map.IndexOf(p + Vec3::Constant(radius));
  const double r2 = radius * radius;
  for (int z = lo.z(); z <= hi.z(); ++z) {
    for (int y = lo.y(); y <= hi.y(); ++y) {
      for (int x = lo.x(); x <= hi.x(); ++x) {
        const Vec3i idx(x, y, z);
        if (map.StateAt(idx) == VoxelState::kOccupied &&
            (map.CenterOf(idx) - p).squaredNorm() <= r2) {
          return true;
        }
      }
    }
  }
  return false;
}

}  // namespace asip
