// The live map as a CollisionField: distance window plus reference walls, occupied voxels
// gathered in buckets around the UAV.
#include "sim/map_field.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace asip {

namespace {

DistanceFieldOptions WindowOptions(const MapFieldOptions& o) {
  DistanceFieldOptions d;
  d.half_extent_m = o.window_half_extent_m;
  d.unknown = UnknownAs::kFree;
  d.outside_map_occupied = false;
  return d;
}

}  // namespace

VoxelMapField::VoxelMapField(const Scene& reference, const VoxelMap& map,
                             const MapFieldOptions& options)
    : map_(map),
      solids_(reference),
      wall_height_(reference.wall_height),
      options_(options),
      edt_(WindowOptions(options)) {}

bool VoxelMapField::IsSurfaceVoxel(const Vec3i& index) const {
  static const Vec3i kSteps[6] = {Vec3i(1, 0, 0),  Vec3i(-1, 0, 0), Vec3i(0, 1, 0),
                                  Vec3i(0, -1, 0), Vec3i(0, 0, 1),  Vec3i(0, 0, -1)};
  for (const Vec3i& s : kSteps) {
    if (map_.StateAt(index + s) != VoxelState::kOccupied) return true;
  }
  return false;
}

void VoxelMapField::Update(const Vec3& centre) {
  edt_.Update(map_, centre);
  const double res = map_.resolution();
  const Vec3i lo = edt_.lo();
  const Vec3i n = edt_.size();
  covered_lo_ = lo.cast<double>() * res;
  covered_hi_ = (lo + n).cast<double>() * res;
  bucket_lo_ = covered_lo_;
  const double b = options_.bucket_m;
  for (int k = 0; k < 3; ++k) {
    nb_[k] = std::max(1, static_cast<int>(std::ceil((covered_hi_[k] - covered_lo_[k]) / b)));
  }
  buckets_.assign(static_cast<size_t>(nb_.x()) * nb_.y() * nb_.z(), {});
  for (int z = 0; z < n.z(); ++z) {
    for (int y = 0; y < n.y(); ++y) {
      for (int x = 0; x < n.x(); ++x) {
        const Vec3i idx = lo + Vec3i(x, y, z);
        if (map_.StateAt(idx) != VoxelState::kOccupied || !IsSurfaceVoxel(idx)) continue;
        const Vec3 c = map_.CenterOf(idx);
        Eigen::Vector3i bi = ((c - bucket_lo_) / b).array().floor().cast<int>();
        bi = bi.cwiseMax(0).cwiseMin(nb_ - Eigen::Vector3i::Ones());
        buckets_[bi.x() +
                 static_cast<size_t>(nb_.x()) * (bi.y() + static_cast<size_t>(nb_.y()) * bi.z())]
            .push_back(c);
      }
    }
  }
}

double VoxelMapField::ReferenceDistance(const Vec3& p, Vec3* gradient) const {
  const Vec2 xy = Xy(p);
  auto planar = [&](const Vec2& q) {
    const double c = solids_.Clearance(q);
    return solids_.InsideSolid(q) ? -c : c;
  };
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
  if (edt_.size().x() == 0 || !edt_.InWindow(p)) {
    if (gradient) *gradient = g_ref;
    return d_ref;
  }
  Vec3 g_win;
  const double d_win = edt_.Distance(p, gradient ? &g_win : nullptr);
  if (d_win < d_ref) {
    if (gradient) *gradient = g_win;
    return d_win;
  }
  if (gradient) *gradient = g_ref;
  return d_ref;
}

bool VoxelMapField::BucketsCover(const Vec3& p, double radius) const {
  if (buckets_.empty()) return false;
  for (int k = 0; k < 3; ++k) {
    if (p[k] - radius < covered_lo_[k] || p[k] + radius > covered_hi_[k]) return false;
  }
  return true;
}

void VoxelMapField::ScanVoxels(const Vec3& p, double radius, std::vector<Vec3>* out) const {
  const Vec3i lo = map_.IndexOf(p - Vec3::Constant(radius));
  const Vec3i hi = map_.IndexOf(p + Vec3::Constant(radius));
  const double r2 = radius * radius;
  for (int z = lo.z(); z <= hi.z(); ++z) {
    for (int y = lo.y(); y <= hi.y(); ++y) {
      for (int x = lo.x(); x <= hi.x(); ++x) {
        const Vec3i idx(x, y, z);
        if (map_.StateAt(idx) != VoxelState::kOccupied) continue;
        const Vec3 c = map_.CenterOf(idx);
        if ((c - p).squaredNorm() <= r2 && IsSurfaceVoxel(idx)) out->push_back(c);
      }
    }
  }
}

std::vector<Vec3> VoxelMapField::OccupiedNear(const Vec3& p, double radius) const {
  std::vector<Vec3> out;
  if (!BucketsCover(p, radius)) {
    ScanVoxels(p, radius, &out);
    return out;
  }
  const double b = options_.bucket_m;
  const Eigen::Vector3i lo =
      ((p - Vec3::Constant(radius) - bucket_lo_) / b).array().floor().cast<int>().max(0).matrix();
  const Eigen::Vector3i hi = ((p + Vec3::Constant(radius) - bucket_lo_) / b)
                                 .array()
                                 .floor()
                                 .cast<int>()
                                 .min((nb_ - Eigen::Vector3i::Ones()).array())
                                 .matrix();
  const double r2 = radius * radius;
  for (int z = lo.z(); z <= hi.z(); ++z) {
    for (int y = lo.y(); y <= hi.y(); ++y) {
      for (int x = lo.x(); x <= hi.x(); ++x) {
        const auto& bucket =
            buckets_[x + static_cast<size_t>(nb_.x()) * (y + static_cast<size_t>(nb_.y()) * z)];
        for (const Vec3& c : bucket) {
          if ((c - p).squaredNorm() <= r2) out.push_back(c);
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
