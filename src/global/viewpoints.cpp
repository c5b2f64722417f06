// Viewpoints per segment (see viewpoints.h).
#include "global/viewpoints.h"

#include <algorithm>
#include <cmath>

namespace asip {
namespace {

// Centres of n equal pieces of [lo, hi].
std::vector<double> Centres(double lo, double hi, int n) {
  std::vector<double> c;
  for (int k = 0; k < n; ++k) c.push_back(lo + (hi - lo) * (k + 0.5) / n);
  return c;
}

}  // namespace

PositionCheck ClearanceCheck(const Solids& solids, double uav_radius_m, const ViewpointOptions& o) {
  const double clearance = uav_radius_m + o.margin_m;
  return [&solids, clearance](const Vec2& xy) {
    return !solids.InsideSolid(xy) && solids.Clearance(xy) >= clearance;
  };
}

ViewpointSet GenerateViewpoints(const std::vector<SurfaceSegment>& segments,
                                const PositionCheck& usable, double wall_height,
                                const CameraModel& camera, const ViewpointOptions& o) {
  ViewpointSet out;
  const double tan_h = std::tan(DegToRad(0.5 * camera.hfov_deg));
  const double tan_v = std::tan(DegToRad(0.5 * camera.vfov_deg));
  const double z_lo = std::min(o.min_z_m, 0.5 * wall_height);
  const double z_hi = std::max(z_lo, wall_height - o.ceiling_margin_m);
  for (const SurfaceSegment& seg : segments) {
    const double yaw = std::atan2(-seg.normal.y(), -seg.normal.x());
    // Try the nominal standoff, then closer ones, until every viewpoint has room.
    std::vector<SegmentViewpoint> best, best_dropped;
    int best_missing = -1;
    bool reduced = false;
    for (double d = o.standoff_m; d >= o.min_standoff_m - 1e-9; d -= o.standoff_step_m) {
      const double along = 2.0 * d * tan_h * (1.0 - o.overlap);
      const double up = 2.0 * d * tan_v * (1.0 - o.vertical_overlap);
      const int ncol = std::max(1, static_cast<int>(std::ceil(seg.length_m / along - 1e-9)));
      // Rows cover the cell centres from cell_margin_m to wall_height - cell_margin_m; each
      // row's band is `up` tall around its height.
      const double span = std::max(0.0, wall_height - 2.0 * o.cell_margin_m);
      const int nrow = std::max(1, static_cast<int>(std::ceil(span / up - 1e-9)));
      std::vector<double> zs = Centres(o.cell_margin_m, wall_height - o.cell_margin_m, nrow);
      for (double& z : zs) z = std::clamp(z, z_lo, z_hi);
      std::vector<SegmentViewpoint> vps, lost;
      int missing = 0;
      const std::vector<double> ss = Centres(0.0, seg.length_m, ncol);
      for (int k = 0; k < ncol; ++k) {
        const Vec2 on_surface = seg.a + ss[k] * seg.dir;
        const Vec2 xy = on_surface + d * seg.normal;
        const bool ok = usable(xy);
        for (int r = 0; r < nrow; ++r) {
          if (!ok) {
            ++missing;
            lost.push_back({seg.id, k, r, Vec3(xy.x(), xy.y(), zs[r]), yaw, d});
            continue;
          }
          vps.push_back({seg.id, k, r, Vec3(xy.x(), xy.y(), zs[r]), yaw, d});
        }
      }
      if (best_missing < 0 || missing < best_missing) {
        best = vps;
        best_dropped = lost;
        best_missing = missing;
        reduced = d < o.standoff_m - 1e-9;
      }
      if (missing == 0) break;
    }
    if (reduced) out.moved += static_cast<int>(best.size());
    out.dropped += std::max(0, best_missing);
    out.dropped_viewpoints.insert(out.dropped_viewpoints.end(), best_dropped.begin(),
                                  best_dropped.end());
    out.viewpoints.insert(out.viewpoints.end(), best.begin(), best.end());
  }
  return out;
}

}  // namespace asip
