// Face regions of a frame (see face_regions.h).
#include "inspect/face_regions.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "geometry/polygon.h"

namespace asip {

FaceIndex::FaceIndex(std::vector<Face> faces, double wall_height, double bucket_m)
    : faces_(std::move(faces)), wall_height_(wall_height), bucket_m_(bucket_m) {
  if (faces_.empty()) return;
  Vec2 lo = faces_[0].a, hi = faces_[0].a;
  for (const Face& f : faces_) {
    lo = lo.cwiseMin(f.a).cwiseMin(f.b);
    hi = hi.cwiseMax(f.a).cwiseMax(f.b);
  }
  origin_ = lo - Vec2::Constant(1.0);
  nx_ = static_cast<int>((hi.x() - origin_.x() + 1.0) / bucket_m_) + 1;
  ny_ = static_cast<int>((hi.y() - origin_.y() + 1.0) / bucket_m_) + 1;
  buckets_.resize(static_cast<size_t>(nx_) * ny_);
  // A face goes into every bucket its bounding box (grown by one bucket) touches.
  for (size_t f = 0; f < faces_.size(); ++f) {
    const Vec2 a = faces_[f].a.cwiseMin(faces_[f].b), b = faces_[f].a.cwiseMax(faces_[f].b);
    const int x0 = std::max(0, static_cast<int>((a.x() - origin_.x()) / bucket_m_) - 1);
    const int y0 = std::max(0, static_cast<int>((a.y() - origin_.y()) / bucket_m_) - 1);
    const int x1 = std::min(nx_ - 1, static_cast<int>((b.x() - origin_.x()) / bucket_m_) + 1);
    const int y1 = std::min(ny_ - 1, static_cast<int>((b.y() - origin_.y()) / bucket_m_) + 1);
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) buckets_[static_cast<size_t>(y) * nx_ + x].push_back(f);
    }
  }
}

int FaceIndex::Lookup(const Vec3& q, double tol) const {
  if (q.z() < -tol || q.z() > wall_height_ + tol || buckets_.empty()) return -1;
  const int x = static_cast<int>(std::floor((q.x() - origin_.x()) / bucket_m_));
  const int y = static_cast<int>(std::floor((q.y() - origin_.y()) / bucket_m_));
  if (x < 0 || y < 0 || x >= nx_ || y >= ny_) return -1;
  int best = -1;
  double best_d = tol;
  const Vec2 p = Xy(q);
  for (int f : buckets_[static_cast<size_t>(y) * nx_ + x]) {
    const Face& face = faces_[f];
    // On the free side (or within the tolerance behind the face).
    if ((p - face.a).dot(face.normal) < -tol) continue;
    const double d = PointSegmentDistance(p, face.a, face.b);
    if (d <= best_d) {
      best_d = d;
      best = f;
    }
  }
  return best;
}

std::vector<int> FaceRegions(const FaceIndex& index, const Intrinsics& k, const CameraPose& pose,
                             const std::vector<float>& depth, double tol, double max_depth) {
  std::vector<int> regions(depth.size(), 0);
  const Eigen::Matrix3d r = OpticalToWorldRotation(pose);
  auto lift = [&](int i, int j, Vec3* q) {
    const float d = depth[static_cast<size_t>(j) * k.width + i];
    if (!(d > 0) || d > max_depth) return false;
    *q = pose.p + d * (r * Vec3((i + 0.5 - k.cx) / k.fx, (j + 0.5 - k.cy) / k.fy, 1.0));
    return true;
  };
  // The surface normal from the points kStep pixels right (or left) and down (or up) must
  // agree with the face's: floor and ceiling next to a wall are not the wall.
  constexpr int kStep = 2;
  const double min_cos = std::cos(DegToRad(30.0));
  for (int j = 0; j < k.height; ++j) {
    for (int i = 0; i < k.width; ++i) {
      Vec3 q, qu, qv;
      if (!lift(i, j, &q)) continue;
      const int f = index.Lookup(q, tol);
      if (f < 0) continue;
      const int iu = i + kStep < k.width ? i + kStep : i - kStep;
      const int jv = j + kStep < k.height ? j + kStep : j - kStep;
      if (!lift(iu, j, &qu) || !lift(i, jv, &qv)) continue;
      const Vec3 a = qu - q, b = qv - q;
      const Vec3 n(a.y() * b.z() - a.z() * b.y(), a.z() * b.x() - a.x() * b.z(),
                   a.x() * b.y() - a.y() * b.x());
      const Vec2& fn = index.faces()[f].normal;
      if (std::abs(n.x() * fn.x() + n.y() * fn.y()) < min_cos * n.norm()) continue;
      regions[static_cast<size_t>(j) * k.width + i] = f + 1;
    }
  }
  return regions;
}

}  // namespace asip
