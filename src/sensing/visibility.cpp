// Cells seen from a camera pose (see visibility.h).
#include "sensing/visibility.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace asip {

VisibilityEvaluator::VisibilityEvaluator(const TargetSurface& surface,
                                         const OcclusionIndex& occluders, const CameraModel& camera,
                                         double max_gsd_mm)
    : surface_(surface), occluders_(occluders), camera_(camera), frustum_(camera) {
  if (max_gsd_mm > 0) {
    max_gsd_mm_ = max_gsd_mm;
    gsd_k_mm_ = 1000.0 * 2.0 * std::tan(DegToRad(0.5 * camera.hfov_deg)) /
                static_cast<double>(camera.image_width_px);
  }
  Vec2 lo = Vec2::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (const auto& c : surface_.columns) {
    lo = lo.cwiseMin(c.xy);
    hi = hi.cwiseMax(c.xy);
  }
  if (surface_.columns.empty()) lo = hi = Vec2::Zero();
  bucket_m_ = std::max(
      {1.0, 0.5 * camera_.range_max_m, std::max(hi.x() - lo.x(), hi.y() - lo.y()) / 2048.0});
  origin_ = lo;
  nx_ = static_cast<int>(std::floor((hi.x() - lo.x()) / bucket_m_)) + 1;
  ny_ = static_cast<int>(std::floor((hi.y() - lo.y()) / bucket_m_)) + 1;
  buckets_.assign(static_cast<size_t>(nx_) * ny_, {});
  for (size_t i = 0; i < surface_.columns.size(); ++i) {
    const Vec2& p = surface_.columns[i].xy;
    const int x = static_cast<int>((p.x() - origin_.x()) / bucket_m_);
    const int y = static_cast<int>((p.y() - origin_.y()) / bucket_m_);
    buckets_[y * nx_ + x].push_back(static_cast<int>(i));
  }
}

bool VisibilityEvaluator::WithinGsd(const CameraPose& pose, const Vec3& q, const Vec2& n) const {
  if (max_gsd_mm_ <= 0) return true;
  // GSD = 1000 k d / cos = 1000 k d^2 / (-ray . n); InView makes -ray . n > 0.
  const Vec3 ray = q - pose.p;
  const double facing = -(ray.x() * n.x() + ray.y() * n.y());
  return gsd_k_mm_ * ray.squaredNorm() <= max_gsd_mm_ * facing;
}

template <typename Emit>
void VisibilityEvaluator::ForEachSeen(const CameraPose& pose, Emit&& emit) const {
  const Vec2 c = Xy(pose.p);
  const double r = frustum_.range_max;
  const int x0 = std::max(0, static_cast<int>(std::floor((c.x() - r - origin_.x()) / bucket_m_)));
  const int x1 =
      std::min(nx_ - 1, static_cast<int>(std::floor((c.x() + r - origin_.x()) / bucket_m_)));
  const int y0 = std::max(0, static_cast<int>(std::floor((c.y() - r - origin_.y()) / bucket_m_)));
  const int y1 =
      std::min(ny_ - 1, static_cast<int>(std::floor((c.y() + r - origin_.y()) / bucket_m_)));
  const int rows = surface_.rows();
  const Vec2 fwd(std::cos(pose.yaw), std::sin(pose.yaw));
  const bool level = pose.pitch == 0.0;
  const PoseTrig trig(pose);
  std::vector<BoxCrossing> crossings;
  for (int by = y0; by <= y1; ++by) {
    for (int bx = x0; bx <= x1; ++bx) {
      for (int col : buckets_[by * nx_ + bx]) {
        const CellColumn& column = surface_.columns[col];
        const Vec2& n = surface_.faces[column.face].normal;
        const Vec2 d = column.xy - c;
        const double dh = d.norm();
        // Column-level rejections: beyond range horizontally, behind the face, and (for a
        // level camera, where horizontal and vertical FOV separate) outside the HFOV.
        if (dh > r || n.dot(d) >= 0) continue;
        if (level) {
          const double x = fwd.dot(d), y = Cross2(fwd, d);
          if (x <= 0 || std::abs(y) > frustum_.tan_h * x) continue;
        }
        bool checked_walls = false;
        for (int row = 0; row < rows; ++row) {
          const Vec3 q(column.xy.x(), column.xy.y(), surface_.row_z[row]);
          if (!InView(frustum_, pose, trig, q, n)) continue;
          if (!WithinGsd(pose, q, n)) continue;
          if (!checked_walls) {
            // The ray ends a hair in front of the face so that the face itself and the
            // edges meeting at its ends do not count as occluders.
            const Vec2 end = column.xy + 1e-4 * n;
            if (occluders_.WallsBlock(c, end)) break;
            crossings.clear();
            occluders_.BoxCrossings(c, end, &crossings);
            checked_walls = true;
          }
          if (!crossings.empty() && OcclusionIndex::CrossingsBlock(crossings, pose.p.z(), q.z())) {
            continue;
          }
          emit(static_cast<size_t>(col) * rows + row);
        }
      }
    }
  }
}

void VisibilityEvaluator::SeenCells(const CameraPose& pose, std::vector<uint32_t>* out) const {
  ForEachSeen(pose, [&](size_t cell) { out->push_back(static_cast<uint32_t>(cell)); });
}

void VisibilityEvaluator::MarkSeen(const CameraPose& pose, std::vector<uint8_t>* seen) const {
  ForEachSeen(pose, [&](size_t cell) { (*seen)[cell] = 1; });
}

bool VisibilityEvaluator::Sees(const CameraPose& pose, uint32_t cell) const {
  const CellColumn& column = surface_.columns[surface_.ColumnOf(cell)];
  const Vec2& n = surface_.faces[column.face].normal;
  const Vec2 c = Xy(pose.p);
  const Vec2 d = column.xy - c;
  if (d.norm() > frustum_.range_max || n.dot(d) >= 0) return false;
  const Vec3 q(column.xy.x(), column.xy.y(), surface_.row_z[surface_.RowOf(cell)]);
  if (!InView(frustum_, pose, q, n) || !WithinGsd(pose, q, n)) return false;
  const Vec2 end = column.xy + 1e-4 * n;
  if (occluders_.WallsBlock(c, end)) return false;
  std::vector<BoxCrossing> crossings;
  occluders_.BoxCrossings(c, end, &crossings);
  return crossings.empty() || !OcclusionIndex::CrossingsBlock(crossings, pose.p.z(), q.z());
}

double VisibilityEvaluator::SeenArea(const CameraPose& pose) const {
  double a = 0.0;
  ForEachSeen(pose, [&](size_t cell) { a += surface_.CellArea(cell); });
  return a;
}

}  // namespace asip
