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

// The footprint pattern of one segment at standoff d: columns spaced by the footprint width
// times (1 - overlap), in as many level rows as the wall height needs, column by column.
void LevelPatternAt(const SurfaceSegment& seg, double yaw, double d, double wall_height,
                    double z_lo, double z_hi, double tan_h, double tan_v, const ViewpointOptions& o,
                    const PositionCheck& usable, std::vector<SegmentViewpoint>* vps,
                    std::vector<SegmentViewpoint>* lost, int* missing) {
  const double along = 2.0 * d * tan_h * (1.0 - o.overlap);
  const double up = 2.0 * d * tan_v * (1.0 - o.vertical_overlap);
  const int ncol = std::max(1, static_cast<int>(std::ceil(seg.length_m / along - 1e-9)));
  // Rows cover the cell centres from cell_margin_m to wall_height - cell_margin_m; each
  // row's band is `up` tall around its height.
  const double span = std::max(0.0, wall_height - 2.0 * o.cell_margin_m);
  const int nrow = std::max(1, static_cast<int>(std::ceil(span / up - 1e-9)));
  std::vector<double> zs = Centres(o.cell_margin_m, wall_height - o.cell_margin_m, nrow);
  for (double& z : zs) z = std::clamp(z, z_lo, z_hi);
  const std::vector<double> ss = Centres(0.0, seg.length_m, ncol);
  for (int k = 0; k < ncol; ++k) {
    const Vec2 on_surface = seg.a + ss[k] * seg.dir;
    const Vec2 xy = on_surface + d * seg.normal;
    const bool ok = usable(xy);
    for (int r = 0; r < nrow; ++r) {
      if (!ok) {
        ++*missing;
        lost->push_back({seg.id, k, r, Vec3(xy.x(), xy.y(), zs[r]), yaw, d});
        continue;
      }
      vps->push_back({seg.id, k, r, Vec3(xy.x(), xy.y(), zs[r]), yaw, d});
    }
  }
}

// One row of a segment's pattern: flight height, pitch and spacing along the segment.
struct RowSpec {
  double z = 0.0;
  double pitch = 0.0;
  double spacing = 0.0;
};

// The rows of the GSD target at standoff d (global/gsd_target.h): level rows within reach of
// [z_lo, z_hi], then a pitched row at z_hi (z_lo) for the cells above (below) them.
std::vector<RowSpec> GsdRows(double d, double wall_height, double z_lo, double z_hi, double tan_h,
                             double tan_v, const ViewpointOptions& o) {
  const double reach = o.gsd_reach_m;
  const double b = d * tan_v;  // half the footprint's height
  const double along = 2.0 * d * tan_h * (1.0 - o.overlap);
  const double c_lo = o.cell_margin_m, c_hi = wall_height - o.cell_margin_m;
  std::vector<RowSpec> rows;
  for (double z : GsdLevelRows(d, wall_height, tan_v, o)) rows.push_back({z, 0.0, along});
  // Beyond the level rows: one pitched row at the edge height aimed at the band's centre, as
  // wide as the band's farthest cell is still at the target GSD.
  const auto edge = [&](double z, double band_near, double band_far) {
    const double w = std::abs(band_far - z);
    const double u2 = d * (reach - d) - w * w;
    if (u2 <= 0) return;  // out of reach at this standoff (GsdReport tells why)
    const double spacing = std::min(along, 2.0 * std::sqrt(u2) * (1.0 - o.overlap));
    rows.push_back({z, std::atan2(0.5 * (band_near + band_far) - z, d), spacing});
  };
  const double keep = (1.0 - o.vertical_overlap) * b;  // band edge kept by the level row
  if (c_hi > z_hi + keep) edge(z_hi, z_hi + keep, c_hi);
  if (c_lo < z_lo - keep) edge(z_lo, z_lo - keep, c_lo);
  return rows;
}

// A GSD viewpoint without room at its column (near an inside corner): moved along the segment
// toward its middle, in steps of kShiftStep_m up to kMaxShift_m, until it has room, turned to
// face its column's point on the surface. False when no step has room.
bool ShiftInward(const SurfaceSegment& seg, const Vec2& on_surface, double s, double d,
                 const PositionCheck& usable, SegmentViewpoint* sv) {
  constexpr double kShiftStep_m = 0.05, kMaxShift_m = 0.5;
  const double toward = s < 0.5 * seg.length_m ? 1.0 : -1.0;
  for (double t = kShiftStep_m; t <= kMaxShift_m + 1e-9; t += kShiftStep_m) {
    const Vec2 xy = on_surface + d * seg.normal + toward * t * seg.dir;
    if (!usable(xy)) continue;
    const Vec2 to = on_surface - xy;
    sv->p = Vec3(xy.x(), xy.y(), sv->p.z());
    sv->yaw = std::atan2(to.y(), to.x());
    return true;
  }
  return false;
}

// The GSD pattern of one segment at standoff d, row by row (each row its own columns).
void GsdPatternAt(const SurfaceSegment& seg, double yaw, double d, const std::vector<RowSpec>& rows,
                  const PositionCheck& usable, std::vector<SegmentViewpoint>* vps,
                  std::vector<SegmentViewpoint>* lost, int* missing) {
  for (size_t r = 0; r < rows.size(); ++r) {
    const int ncol =
        std::max(1, static_cast<int>(std::ceil(seg.length_m / rows[r].spacing - 1e-9)));
    const std::vector<double> ss = Centres(0.0, seg.length_m, ncol);
    for (int k = 0; k < ncol; ++k) {
      const Vec2 on_surface = seg.a + ss[k] * seg.dir;
      const Vec2 xy = on_surface + d * seg.normal;
      SegmentViewpoint sv{seg.id, k, static_cast<int>(r), Vec3(xy.x(), xy.y(), rows[r].z),
                          yaw,    d, rows[r].pitch};
      if (usable(xy) || ShiftInward(seg, on_surface, ss[k], d, usable, &sv)) {
        vps->push_back(sv);
      } else {
        ++*missing;
        lost->push_back(sv);
      }
    }
  }
}

}  // namespace

FlightHeights FlightHeightsOf(double wall_height, const ViewpointOptions& o) {
  FlightHeights h;
  h.z_lo = std::min(o.min_z_m, 0.5 * wall_height);
  h.z_hi = std::max(h.z_lo, wall_height - o.ceiling_margin_m);
  return h;
}

std::vector<double> GsdLevelRows(double d, double wall_height, double tan_v,
                                 const ViewpointOptions& o) {
  const FlightHeights h = FlightHeightsOf(wall_height, o);
  const double b = d * tan_v;
  const double up = 2.0 * b * (1.0 - o.vertical_overlap);
  const double lo = std::max(o.cell_margin_m, h.z_lo - b);
  const double hi = std::min(wall_height - o.cell_margin_m, h.z_hi + b);
  const int n = std::max(1, static_cast<int>(std::ceil((hi - lo) / up - 1e-9)));
  std::vector<double> zs = Centres(lo, hi, n);
  for (double& z : zs) z = std::clamp(z, h.z_lo, h.z_hi);
  return zs;
}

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
  const FlightHeights heights = FlightHeightsOf(wall_height, o);
  const double z_lo = heights.z_lo, z_hi = heights.z_hi;
  for (const SurfaceSegment& seg : segments) {
    const double yaw = std::atan2(-seg.normal.y(), -seg.normal.x());
    // Try the nominal standoff, then closer ones, until every viewpoint has room.
    std::vector<SegmentViewpoint> best, best_dropped;
    int best_missing = -1;
    bool reduced = false;
    for (double d = o.standoff_m; d >= o.min_standoff_m - 1e-9; d -= o.standoff_step_m) {
      std::vector<SegmentViewpoint> vps, lost;
      int missing = 0;
      if (o.gsd_reach_m > 0) {
        GsdPatternAt(seg, yaw, d, GsdRows(d, wall_height, z_lo, z_hi, tan_h, tan_v, o), usable,
                     &vps, &lost, &missing);
      } else {
        LevelPatternAt(seg, yaw, d, wall_height, z_lo, z_hi, tan_h, tan_v, o, usable, &vps, &lost,
                       &missing);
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
