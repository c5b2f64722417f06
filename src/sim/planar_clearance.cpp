// Signed planar clearance with per-cell candidate edges (see planar_clearance.h).
#include "sim/planar_clearance.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "geometry/polygon.h"

namespace asip {
namespace {

// Room for rounding in the candidate and one-region tests [m].
constexpr double kSlack_m = 1e-9;

}  // namespace

PlanarClearance::PlanarClearance(const Solids& solids, const Vec2& lo, const Vec2& hi,
                                 double cell_m)
    : solids_(solids), lo_(lo), cell_m_(cell_m) {
  const Polyline2& b = solids.boundary();
  for (size_t i = 0; i < b.size(); ++i) edges_.push_back({b[i], b[(i + 1) % b.size()]});
  for (const SolidOutline& o : solids.outlines()) {
    const Polyline2& p = o.polygon;
    for (size_t i = 0; i < p.size(); ++i) edges_.push_back({p[i], p[(i + 1) % p.size()]});
  }
  nx_ = std::max(1, static_cast<int>(std::ceil((hi.x() - lo.x()) / cell_m)));
  ny_ = std::max(1, static_cast<int>(std::ceil((hi.y() - lo.y()) / cell_m)));
  const double h = 0.5 * std::sqrt(2.0) * cell_m;
  std::vector<double> d(edges_.size());
  first_.reserve(static_cast<size_t>(nx_) * ny_ + 1);
  inside_.reserve(static_cast<size_t>(nx_) * ny_);
  for (int y = 0; y < ny_; ++y) {
    for (int x = 0; x < nx_; ++x) {
      const Vec2 c = lo_ + Vec2(x + 0.5, y + 0.5) * cell_m;
      double nearest = std::numeric_limits<double>::infinity();
      for (size_t e = 0; e < edges_.size(); ++e) {
        d[e] = PointSegmentDistance(c, edges_[e].first, edges_[e].second);
        nearest = std::min(nearest, d[e]);
      }
      first_.push_back(static_cast<uint32_t>(candidates_.size()));
      for (size_t e = 0; e < edges_.size(); ++e) {
        if (d[e] <= nearest + 2.0 * h + kSlack_m) candidates_.push_back(static_cast<uint32_t>(e));
      }
      inside_.push_back(nearest > h + kSlack_m ? (solids.InsideSolid(c) ? 1 : 0) : -1);
    }
  }
  first_.push_back(static_cast<uint32_t>(candidates_.size()));
}

double PlanarClearance::Signed(const Vec2& q) const {
  const double fx = std::floor((q.x() - lo_.x()) / cell_m_);
  const double fy = std::floor((q.y() - lo_.y()) / cell_m_);
  if (!(fx >= 0 && fy >= 0 && fx < nx_ && fy < ny_) || edges_.empty()) {  // NaN: off the grid
    const double c = solids_.Clearance(q);
    return solids_.InsideSolid(q) ? -c : c;
  }
  const size_t cell = static_cast<size_t>(fy) * nx_ + static_cast<size_t>(fx);
  double best = std::numeric_limits<double>::infinity();
  for (uint32_t k = first_[cell]; k < first_[cell + 1]; ++k) {
    const auto& [a, b] = edges_[candidates_[k]];
    best = std::min(best, PointSegmentDistance(q, a, b));
  }
  const bool inside = inside_[cell] >= 0 ? inside_[cell] == 1 : solids_.InsideSolid(q);
  return inside ? -best : best;
}

}  // namespace asip
