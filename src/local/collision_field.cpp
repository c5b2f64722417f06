// Signed distance and occupied-voxel queries for boxes, spheres and plain point sets, plus the
// sampled segment check shared by every collision field.
#include "local/collision_field.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace asip {

bool CollisionField::SegmentFree(const Vec3& a, const Vec3& b, double clearance,
                                 double step) const {
  const double len = (b - a).norm();
  const int n = std::max(1, static_cast<int>(std::ceil(len / std::max(step, 1e-6))));
  for (int i = 0; i <= n; ++i) {
    if (Distance(a + (b - a) * (static_cast<double>(i) / n)) < clearance) return false;
  }
  return true;
}

namespace {

// Signed distance to one box and its gradient.
double BoxDistance(const Box3& box, const Vec3& p, Vec3* grad) {
  const Vec3 c = 0.5 * (box.min + box.max);
  const Vec3 h = 0.5 * (box.max - box.min);
  const Vec3 d = p - c;
  const Vec3 q = d.cwiseAbs() - h;
  const Vec3 outside = q.cwiseMax(0.0);
  const double out_norm = outside.norm();
  if (out_norm > 0.0) {
    if (grad) {
      for (int i = 0; i < 3; ++i) (*grad)[i] = outside[i] / out_norm * (d[i] < 0 ? -1.0 : 1.0);
    }
    return out_norm;
  }
  int axis = 0;
  q.maxCoeff(&axis);
  if (grad) {
    grad->setZero();
    (*grad)[axis] = d[axis] < 0 ? -1.0 : 1.0;
  }
  return q[axis];
}

double SphereDistance(const Sphere3& s, const Vec3& p, Vec3* grad) {
  const Vec3 d = p - s.centre;
  const double n = d.norm();
  if (grad) *grad = n > 1e-12 ? Vec3(d / n) : Vec3(Vec3::UnitZ());
  return n - s.radius;
}

// Index range of the lattice cells (centres at (i + 0.5) * vs) whose centres lie in [lo, hi];
// at least the cell holding the middle when the interval is thinner than a cell.
void CellRange(double lo, double hi, double vs, int* i0, int* i1) {
  *i0 = static_cast<int>(std::ceil(lo / vs - 0.5));
  *i1 = static_cast<int>(std::floor(hi / vs - 0.5));
  if (*i1 < *i0) *i0 = *i1 = static_cast<int>(std::floor(0.5 * (lo + hi) / vs));
}

}  // namespace

ShapeField::ShapeField(std::vector<Box3> boxes, std::vector<Sphere3> spheres, double voxel_size,
                       double max_distance)
    : boxes_(std::move(boxes)), spheres_(std::move(spheres)), max_distance_(max_distance) {
  if (!(voxel_size > 0.0)) {
    throw std::invalid_argument(fmt::format("ShapeField: voxel_size {} must be > 0", voxel_size));
  }
  const double vs = voxel_size;
  for (size_t b = 0; b < boxes_.size(); ++b) {
    const Box3& box = boxes_[b];
    if ((box.min.array() > box.max.array()).any()) {
      throw std::invalid_argument(fmt::format("ShapeField: boxes[{}] min exceeds max", b));
    }
    int lo[3], hi[3];
    for (int a = 0; a < 3; ++a) CellRange(box.min[a], box.max[a], vs, &lo[a], &hi[a]);
    for (int i = lo[0]; i <= hi[0]; ++i) {
      for (int j = lo[1]; j <= hi[1]; ++j) {
        for (int k = lo[2]; k <= hi[2]; ++k) {
          const bool surface =
              i == lo[0] || i == hi[0] || j == lo[1] || j == hi[1] || k == lo[2] || k == hi[2];
          if (surface) voxels_.push_back(Vec3(i + 0.5, j + 0.5, k + 0.5) * vs);
        }
      }
    }
  }
  for (size_t s = 0; s < spheres_.size(); ++s) {
    const Sphere3& sp = spheres_[s];
    if (!(sp.radius >= 0.0)) {
      throw std::invalid_argument(fmt::format("ShapeField: spheres[{}] radius is negative", s));
    }
    const Vec3 r = Vec3::Constant(sp.radius);
    int lo[3], hi[3];
    for (int a = 0; a < 3; ++a)
      CellRange(sp.centre[a] - r[a], sp.centre[a] + r[a], vs, &lo[a], &hi[a]);
    for (int i = lo[0]; i <= hi[0]; ++i) {
      for (int j = lo[1]; j <= hi[1]; ++j) {
        for (int k = lo[2]; k <= hi[2]; ++k) {
          const Vec3 c = Vec3(i + 0.5, j + 0.5, k + 0.5) * vs;
          if ((c - sp.centre).norm() > sp.radius + 1e-9) continue;
          bool surface = false;
          for (int a = 0; a < 3 && !surface; ++a) {
            for (double sgn : {-1.0, 1.0}) {
              Vec3 nb = c;
              nb[a] += sgn * vs;
              if ((nb - sp.centre).norm() > sp.radius) surface = true;
            }
          }
          if (surface || sp.radius < vs) voxels_.push_back(c);
        }
      }
    }
  }
  for (const Vec3& v : voxels_) {
    const Vec3 b = (v / kBucket).array().floor();
    buckets_[BucketKey(static_cast<int>(b.x()), static_cast<int>(b.y()), static_cast<int>(b.z()))]
        .push_back(v);
  }
}

int64_t ShapeField::BucketKey(int ix, int iy, int iz) {
  constexpr int64_t kOff = int64_t{1} << 20;
  return ((ix + kOff) << 42) | ((iy + kOff) << 21) | (iz + kOff);
}

double ShapeField::Distance(const Vec3& p, Vec3* gradient) const {
  double best = max_distance_;
  if (gradient) gradient->setZero();
  Vec3 g;
  for (const Box3& b : boxes_) {
    const double d = BoxDistance(b, p, &g);
    if (d < best) {
      best = d;
      if (gradient) *gradient = g;
    }
  }
  for (const Sphere3& s : spheres_) {
    const double d = SphereDistance(s, p, &g);
    if (d < best) {
      best = d;
      if (gradient) *gradient = g;
    }
  }
  return best;
}

std::vector<Vec3> ShapeField::OccupiedNear(const Vec3& p, double radius) const {
  std::vector<Vec3> out;
  const double r2 = radius * radius;
  int lo[3], hi[3];
  for (int a = 0; a < 3; ++a) {
    lo[a] = static_cast<int>(std::floor((p[a] - radius) / kBucket));
    hi[a] = static_cast<int>(std::floor((p[a] + radius) / kBucket));
  }
  for (int i = lo[0]; i <= hi[0]; ++i) {
    for (int j = lo[1]; j <= hi[1]; ++j) {
      for (int k = lo[2]; k <= hi[2]; ++k) {
        const auto it = buckets_.find(BucketKey(i, j, k));
        if (it == buckets_.end()) continue;
        for (const Vec3& v : it->second) {
          if ((v - p).squaredNorm() <= r2) out.push_back(v);
        }
      }
    }
  }
  return out;
}

PointField::PointField(std::vector<Vec3> points, double voxel_size, double max_distance)
    : points_(std::move(points)), half_voxel_(0.5 * voxel_size), max_distance_(max_distance) {
  if (!(voxel_size >= 0.0)) {
    throw std::invalid_argument(fmt::format("PointField: voxel_size {} must be >= 0", voxel_size));
  }
}

double PointField::Distance(const Vec3& p, Vec3* gradient) const {
  double best2 = std::numeric_limits<double>::infinity();
  const Vec3* nearest = nullptr;
  for (const Vec3& q : points_) {
    const double d2 = (p - q).squaredNorm();
    if (d2 < best2) {
      best2 = d2;
      nearest = &q;
    }
  }
  if (gradient) gradient->setZero();
  if (!nearest) return max_distance_;
  const double d = std::sqrt(best2);
  if (d - half_voxel_ >= max_distance_) return max_distance_;
  if (gradient && d > 1e-12) *gradient = (p - *nearest) / d;
  return d - half_voxel_;
}

std::vector<Vec3> PointField::OccupiedNear(const Vec3& p, double radius) const {
  std::vector<Vec3> out;
  const double r2 = radius * radius;
  for (const Vec3& q : points_) {
    if ((q - p).squaredNorm() <= r2) out.push_back(q);
  }
  return out;
}

}  // namespace asip
