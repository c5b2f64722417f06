// The viewpoint stages of the ASIP planner (see asip_viewpoints.h).
#include "global/asip_viewpoints.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace asip::asip_stages {
namespace {

// Distances from the surface at which gap viewpoints are tried, m.
constexpr double kGapStandoffs_m[] = {0.8, 1.3, 1.9};
// With a GSD target: the same, as shares of its reach L (the disc of cells at the target GSD
// is widest at L / 2; global/gsd_target.h).
constexpr double kGapStandoffsOfReach[] = {0.5, 0.4, 0.65};
// With a GSD target: the sideways offset of the gap viewpoints aimed at a column from either
// side, as a share of the reach.
constexpr double kGapSideOfReach = 0.45;

// Yaw offsets from facing the surface square-on at which gap viewpoints are tried, rad.
constexpr double kGapYawOffsets_rad[] = {0.0, -0.4, 0.4};

// Segment of every target column.
std::vector<int> SegmentOfColumn(const std::vector<SurfaceSegment>& segs, size_t ncols) {
  std::vector<int> out(ncols, -1);
  for (const SurfaceSegment& s : segs) {
    for (int c : s.columns) out[c] = s.id;
  }
  return out;
}

// The gap candidates: at every second column that holds a cell no viewpoint sees yet, views
// aimed at its lowest such cell (FillGaps).
std::vector<Candidate> GapCandidates(const PlanningContext& ctx, const std::vector<int>& seg_of_col,
                                     const AsipOptions& o, const std::vector<uint32_t>& count) {
  const TargetSurface& ts = ctx.surface();
  const int rows = ts.rows();
  const double clearance = ctx.options().uav.radius_m + o.viewpoints.margin_m;
  const double z_lo = std::min(o.viewpoints.min_z_m, 0.5 * ts.wall_height);
  const double z_hi = std::max(z_lo, ts.wall_height - o.viewpoints.ceiling_margin_m);
  const bool gsd = o.viewpoints.gsd_reach_m > 0;
  std::vector<double> standoffs(std::begin(kGapStandoffs_m), std::end(kGapStandoffs_m));
  if (gsd) {
    standoffs.clear();
    for (double f : kGapStandoffsOfReach) standoffs.push_back(f * o.viewpoints.gsd_reach_m);
  }
  std::vector<Candidate> pool;
  int with_gap = 0;
  for (size_t c = 0; c < ts.columns.size(); ++c) {
    // Candidates at every second column that holds an unseen cell, aimed at its lowest one.
    int row = -1;
    for (int r = 0; r < rows && row < 0; ++r) {
      if (count[c * rows + r] == 0) row = r;
    }
    if (row < 0 || (with_gap++ % 2) != 0) continue;
    const CellColumn& col = ts.columns[c];
    const Vec2 n = ts.faces[col.face].normal;
    const Face& face = ts.faces[col.face];
    const Vec2 along = (face.b - face.a).normalized();
    for (double d : standoffs) {
      // Square on with the yaw offsets; with a GSD target also from either side along the
      // face, aimed at the column (cells near an inside corner have no room square on).
      std::vector<std::pair<Vec2, double>> spots;  // position, yaw
      for (double dyaw : kGapYawOffsets_rad) {
        spots.emplace_back(col.xy + d * n, WrapAngle(std::atan2(-n.y(), -n.x()) + dyaw));
      }
      if (gsd) {
        for (double side : {-1.0, 1.0}) {
          const Vec2 xy =
              col.xy + d * n + side * kGapSideOfReach * o.viewpoints.gsd_reach_m * along;
          const Vec2 to = col.xy - xy;
          spots.emplace_back(xy, std::atan2(to.y(), to.x()));
        }
      }
      for (const auto& [xy, yaw] : spots) {
        if (!ctx.Usable(xy, clearance)) continue;
        for (double z : {ts.row_z[row], 0.5 * (z_lo + z_hi)}) {
          Candidate cand;
          cand.vp.segment = seg_of_col[c];
          cand.vp.p = Vec3(xy.x(), xy.y(), std::clamp(z, z_lo, z_hi));
          cand.vp.yaw = yaw;
          // With a GSD target, a camera held at an edge height pitches to the cell it aims at.
          if (gsd) {
            cand.vp.pitch = std::atan2(ts.row_z[row] - cand.vp.p.z(), (col.xy - xy).norm());
          }
          ctx.visibility().SeenCells({cand.vp.p, cand.vp.yaw, cand.vp.pitch}, &cand.seen);
          pool.push_back(std::move(cand));
        }
      }
    }
  }
  return pool;
}

// Viewpoints aimed at cells that no viewpoint sees yet, chosen greedily by new area.
std::vector<Candidate> FillGaps(const PlanningContext& ctx, const std::vector<int>& seg_of_col,
                                const AsipOptions& o, std::vector<uint32_t>* count) {
  const TargetSurface& ts = ctx.surface();
  std::vector<Candidate> pool = GapCandidates(ctx, seg_of_col, o, *count);
  // Lazy greedy on new area.
  auto gain = [&](const Candidate& k) {
    double a = 0.0;
    for (uint32_t cell : k.seen) {
      if ((*count)[cell] == 0) a += ts.CellArea(cell);
    }
    return a;
  };
  std::vector<double> bound(pool.size());
  for (size_t i = 0; i < pool.size(); ++i) bound[i] = gain(pool[i]);
  std::vector<Candidate> chosen;
  while (static_cast<int>(chosen.size()) < o.max_gap_viewpoints) {
    size_t best = pool.size();
    double best_gain = o.gap_min_gain_m2;
    for (size_t i = 0; i < pool.size(); ++i) {
      if (bound[i] <= best_gain) continue;
      bound[i] = gain(pool[i]);  // refresh the stale upper bound
      if (bound[i] > best_gain) {
        best_gain = bound[i];
        best = i;
      }
    }
    if (best == pool.size()) break;
    for (uint32_t cell : pool[best].seen) ++(*count)[cell];
    chosen.push_back(pool[best]);
    bound[best] = 0.0;
  }
  return chosen;
}

// Pattern viewpoints dropped for want of a path rather than of room (a closed room, a blocked
// corridor): when no standoff of the scan is usable but one has room, the viewpoint is
// unreachable and listed, at the largest such standoff, with the reason. The others stay in
// *dropped (no room at any standoff, or room only at one its segment did not choose).
std::vector<UnreachableViewpoint> CutOff(const PlanningContext& ctx,
                                         std::vector<SegmentViewpoint>* dropped,
                                         const ViewpointOptions& o) {
  const double clearance = ctx.options().uav.radius_m + o.margin_m;
  std::vector<UnreachableViewpoint> out;
  std::vector<SegmentViewpoint> kept;
  for (const SegmentViewpoint& sv : *dropped) {
    const Vec2 n(-std::cos(sv.yaw), -std::sin(sv.yaw));  // the segment's normal
    const Vec2 on_surface = Xy(sv.p) - sv.standoff_m * n;
    bool usable = false, cut = false;
    for (double d = o.standoff_m; d >= o.min_standoff_m - 1e-9 && !usable; d -= o.standoff_step_m) {
      const Vec2 xy = on_surface + d * n;
      usable = ctx.Usable(xy, clearance);
      const bool room = !ctx.solids().InsideSolid(xy) && ctx.solids().Clearance(xy) >= clearance &&
                        ctx.travel().grid().ComponentOf(xy) >= 0;
      if (!usable && room && !cut) {
        cut = true;
        out.push_back({Vec3(xy.x(), xy.y(), sv.p.z()), sv.yaw, ctx.WhyUnusable(xy, clearance)});
      }
    }
    if (usable && cut) out.pop_back();
    if (usable || !cut) kept.push_back(sv);
  }
  *dropped = std::move(kept);
  return out;
}

}  // namespace

// The pattern of viewpoints per segment, each with the cells it sees; *cut_off receives the
// dropped pattern viewpoints that lack a path rather than room (see CutOff).
std::vector<Candidate> PatternViewpoints(const PlanningContext& ctx,
                                         const std::vector<SurfaceSegment>& segs,
                                         const AsipOptions& o, ViewpointSet* pattern,
                                         std::vector<UnreachableViewpoint>* cut_off) {
  const double clearance = ctx.options().uav.radius_m + o.viewpoints.margin_m;
  const PositionCheck usable = [&](const Vec2& xy) { return ctx.Usable(xy, clearance); };
  *pattern = GenerateViewpoints(segs, usable, ctx.surface().wall_height, ctx.options().camera,
                                o.viewpoints);
  *cut_off = CutOff(ctx, &pattern->dropped_viewpoints, o.viewpoints);
  pattern->dropped -= static_cast<int>(cut_off->size());
  std::vector<Candidate> vps;
  for (const SegmentViewpoint& sv : pattern->viewpoints) {
    Candidate c;
    c.vp.segment = sv.segment;
    c.vp.p = sv.p;
    c.vp.yaw = sv.yaw;
    c.vp.pitch = sv.pitch;
    ctx.visibility().SeenCells({sv.p, sv.yaw, sv.pitch}, &c.seen);
    vps.push_back(std::move(c));
  }
  return vps;
}

// Per cell: the number of viewpoints that see it.
std::vector<uint32_t> ViewCounts(const TargetSurface& ts, const std::vector<Candidate>& vps) {
  std::vector<uint32_t> count(ts.cell_count(), 0);
  for (const Candidate& c : vps) {
    for (uint32_t cell : c.seen) ++count[cell];
  }
  return count;
}

// Share of the target area in cells seen at least once.
double CoveredShare(const TargetSurface& ts, const std::vector<uint32_t>& count) {
  double a = 0.0;
  for (size_t i = 0; i < count.size(); ++i) a += count[i] ? ts.CellArea(i) : 0.0;
  return a / ts.TotalArea();
}

// What dropping the colliding viewpoints costs: the share of the target area only they would
// have seen.
double DroppedCoverageLoss(const PlanningContext& ctx, const std::vector<SegmentViewpoint>& dropped,
                           const std::vector<uint32_t>& count) {
  const TargetSurface& ts = ctx.surface();
  double loss = 0.0;
  std::vector<uint8_t> extra(ts.cell_count(), 0);
  std::vector<uint32_t> cells;
  for (const SegmentViewpoint& sv : dropped) {
    cells.clear();
    ctx.visibility().SeenCells({sv.p, sv.yaw, sv.pitch}, &cells);
    for (uint32_t cell : cells) {
      if (count[cell] == 0 && !extra[cell]) {
        extra[cell] = 1;
        loss += ts.CellArea(cell);
      }
    }
  }
  return loss / ts.TotalArea();
}

// Appends gap viewpoints (FillGaps) to *vps and *count; returns how many it added.
int AddGapViewpoints(const PlanningContext& ctx, const std::vector<SurfaceSegment>& segs,
                     const AsipOptions& o, std::vector<uint32_t>* count,
                     std::vector<Candidate>* vps) {
  std::vector<Candidate> gaps =
      FillGaps(ctx, SegmentOfColumn(segs, ctx.surface().columns.size()), o, count);
  for (auto& g : gaps) vps->push_back(std::move(g));
  return static_cast<int>(gaps.size());
}

// Drops viewpoints, least useful first, whose cells are (almost) all seen by others: at most
// prune_max_unique_m2 seen by them alone. Returns how many it dropped.
int PruneRedundant(const TargetSurface& ts, const AsipOptions& o, std::vector<uint32_t>* count,
                   std::vector<Candidate>* vps) {
  std::vector<size_t> order(vps->size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return (*vps)[a].seen.size() < (*vps)[b].seen.size();
  });
  std::vector<char> keep(vps->size(), 1);
  int pruned = 0;
  for (size_t i : order) {
    double unique = 0.0;
    for (uint32_t cell : (*vps)[i].seen) unique += (*count)[cell] == 1 ? ts.CellArea(cell) : 0.0;
    if (unique <= o.prune_max_unique_m2) {
      keep[i] = 0;
      ++pruned;
      for (uint32_t cell : (*vps)[i].seen) --(*count)[cell];
    }
  }
  std::vector<Candidate> kept;
  for (size_t i = 0; i < vps->size(); ++i) {
    if (keep[i]) kept.push_back(std::move((*vps)[i]));
  }
  *vps = std::move(kept);
  return pruned;
}

}  // namespace asip::asip_stages
