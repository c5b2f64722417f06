// The ASIP global planner (see asip_planner.h).
#include "global/asip_planner.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <numeric>

namespace asip {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Distances from the surface at which gap viewpoints are tried, m.
constexpr double kGapStandoffs_m[] = {0.8, 1.3, 1.9};
// Yaw offsets from facing the surface square-on at which gap viewpoints are tried, rad.
constexpr double kGapYawOffsets_rad[] = {0.0, -0.4, 0.4};
// Bin of a viewpoint's position along its segment when ranking viewpoints into columns, m.
constexpr double kColumnBin_m = 0.05;
// ILS rounds of the global TSP per node when tsp_iterations is automatic (< 0).
constexpr int kTspRoundsPerNode = 20;

struct Candidate {
  Viewpoint vp;
  std::vector<uint32_t> seen;
};

// Segment of every target column.
std::vector<int> SegmentOfColumn(const std::vector<SurfaceSegment>& segs, size_t ncols) {
  std::vector<int> out(ncols, -1);
  for (const SurfaceSegment& s : segs) {
    for (int c : s.columns) out[c] = s.id;
  }
  return out;
}

// Viewpoints aimed at cells that no viewpoint sees yet, chosen greedily by new area.
std::vector<Candidate> FillGaps(const PlanningContext& ctx, const std::vector<int>& seg_of_col,
                                const AsipOptions& o, std::vector<uint32_t>* count) {
  const TargetSurface& ts = ctx.surface();
  const int rows = ts.rows();
  const double clearance = ctx.options().uav.radius_m + o.viewpoints.margin_m;
  const double z_lo = std::min(o.viewpoints.min_z_m, 0.5 * ts.wall_height);
  const double z_hi = std::max(z_lo, ts.wall_height - o.viewpoints.ceiling_margin_m);
  std::vector<Candidate> pool;
  int with_gap = 0;
  for (size_t c = 0; c < ts.columns.size(); ++c) {
    // Candidates at every second column that holds an unseen cell, aimed at its lowest one.
    int row = -1;
    for (int r = 0; r < rows && row < 0; ++r) {
      if ((*count)[c * rows + r] == 0) row = r;
    }
    if (row < 0 || (with_gap++ % 2) != 0) continue;
    const Vec2 n = ts.faces[ts.columns[c].face].normal;
    for (double d : kGapStandoffs_m) {
      const Vec2 xy = ts.columns[c].xy + d * n;
      if (!ctx.Usable(xy, clearance)) continue;
      for (double dyaw : kGapYawOffsets_rad) {
        for (double z : {ts.row_z[row], 0.5 * (z_lo + z_hi)}) {
          Candidate cand;
          cand.vp.segment = seg_of_col[c];
          cand.vp.p = Vec3(xy.x(), xy.y(), std::clamp(z, z_lo, z_hi));
          cand.vp.yaw = WrapAngle(std::atan2(-n.y(), -n.x()) + dyaw);
          ctx.visibility().SeenCells({cand.vp.p, cand.vp.yaw}, &cand.seen);
          pool.push_back(std::move(cand));
        }
      }
    }
  }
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

// Column index of each viewpoint along its segment: the rank of its distinct position.
std::vector<int> ColumnIndices(const std::vector<Candidate>& vps,
                               const std::vector<SurfaceSegment>& segs) {
  std::map<int, std::vector<double>> along;
  auto pos = [&](const Candidate& c) {
    const SurfaceSegment& s = segs[c.vp.segment];
    return std::round((Xy(c.vp.p) - s.a).dot(s.dir) / kColumnBin_m);
  };
  for (const Candidate& c : vps) along[c.vp.segment].push_back(pos(c));
  for (auto& [seg, v] : along) {
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
  }
  std::vector<int> out;
  for (const Candidate& c : vps) {
    const auto& v = along[c.vp.segment];
    out.push_back(static_cast<int>(std::lower_bound(v.begin(), v.end(), pos(c)) - v.begin()));
  }
  return out;
}

// LocalReorder of one cluster: the members as a path from `entry` that ends where the next
// cluster is cheapest to reach. Solved as a closed asymmetric tour over entry, members and an
// anchor standing for the next cluster (arc k -> anchor costs the cheapest step from k into
// it), with the anchor forced straight back to the entry.
std::vector<int> ReorderCluster(int entry, const std::vector<int>& members,
                                const std::vector<int>& next,
                                const std::function<double(int, int)>& d, TspOptions opt) {
  if (members.size() <= 1) return members;
  const bool anchored = !next.empty();
  const int m = static_cast<int>(members.size()) + 1 + (anchored ? 1 : 0);
  const int anchor = m - 1;
  constexpr double kBlocked = 1e7;
  auto node = [&](int k) { return k == 0 ? entry : members[k - 1]; };
  std::vector<double> cost(static_cast<size_t>(m) * m, 0.0);
  for (int i = 0; i < m; ++i) {
    for (int j = 0; j < m; ++j) {
      if (i == j) continue;
      double c;
      if (anchored && i == anchor) {
        c = j == 0 ? 0.0 : kBlocked;
      } else if (anchored && j == anchor) {
        c = kBlocked;
        if (i != 0) {
          for (int n : next) c = std::min(c, d(node(i), n));
        }
      } else if (anchored && j == 0) {
        c = kBlocked;  // only the anchor returns to the entry
      } else {
        c = d(node(i), node(j));
      }
      cost[static_cast<size_t>(i) * m + j] = c;
    }
  }
  opt.open_path = !anchored;  // without a next cluster: a plain open path from the entry
  opt.start_node = 0;
  opt.max_iterations = std::max<int64_t>(50, 10 * m);
  std::vector<int> initial(m);
  std::iota(initial.begin(), initial.end(), 0);
  const TspResult r = ImproveTour(TspInstance::FromMatrix(m, cost), initial, opt);
  std::vector<int> out;
  for (int k : r.tour) {
    if (k != 0 && !(anchored && k == anchor)) out.push_back(node(k));
  }
  return out;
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

// TSP cost of a pair of viewpoints with no finite travel distance between them, m. Both have
// a finite distance from the start, but in large scenes far pairs get the straight lower
// bound without a route, so two viewpoints can each count as reachable while no route joins
// them. TspInstance takes finite costs only: the pair gets a cost far above any real leg.
constexpr double kNoRouteCost_m = 1e6;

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
    ctx.visibility().SeenCells({sv.p, sv.yaw}, &c.seen);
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
    ctx.visibility().SeenCells({sv.p, sv.yaw}, &cells);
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

// Travel distances among the start and the viewpoints, and which viewpoints the start reaches.
struct Reachability {
  std::vector<double> dist;    ///< row-major over start (point 0) and viewpoints (i + 1), m
  int points = 0;              ///< side of dist
  std::vector<int> reachable;  ///< viewpoints with a path from the start, in order
};

// Reachability from the start; unreachable viewpoints go to *unreachable, not into the tour.
Reachability ReachFromStart(const PlanningContext& ctx, const std::vector<Candidate>& vps,
                            std::vector<UnreachableViewpoint>* unreachable) {
  Reachability r;
  std::vector<Vec3> pts = {ctx.start()};
  for (const Candidate& c : vps) pts.push_back(c.vp.p);
  r.dist = ctx.travel().DistanceMatrix(pts);
  r.points = static_cast<int>(pts.size());
  for (size_t i = 0; i < vps.size(); ++i) {
    if (r.dist[i + 1] < kInf) {
      r.reachable.push_back(static_cast<int>(i));
    } else {
      unreachable->push_back({vps[i].vp.p, vps[i].vp.yaw, "no collision-free path from the start"});
    }
  }
  return r;
}

// TSP costs among start (node 0) and reachable viewpoints (node k + 1): travel plus the
// weighted turn between viewpoints, row-major n x n.
std::vector<double> TourCosts(const Reachability& r, const std::vector<Candidate>& vps,
                              double yaw_weight_m_per_rad) {
  const int n = static_cast<int>(r.reachable.size()) + 1;
  const int full = r.points;
  auto node_pt = [&](int k) { return k == 0 ? 0 : r.reachable[k - 1] + 1; };
  auto yaw_of = [&](int k) { return k == 0 ? 0.0 : vps[r.reachable[k - 1]].vp.yaw; };
  std::vector<double> cost(static_cast<size_t>(n) * n, 0.0);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      if (i == j) continue;
      double c = r.dist[static_cast<size_t>(node_pt(i)) * full + node_pt(j)];
      if (i > 0 && j > 0) c += yaw_weight_m_per_rad * std::abs(WrapAngle(yaw_of(j) - yaw_of(i)));
      cost[static_cast<size_t>(i) * n + j] = std::isfinite(c) ? c : kNoRouteCost_m;
    }
  }
  return cost;
}

// Options of the global TSP over n nodes: an open path from the start.
TspOptions GlobalTspOptions(const AsipOptions& o, int n) {
  TspOptions topt;
  topt.open_path = true;
  topt.start_node = 0;
  topt.seed = o.seed;
  topt.time_limit_s = o.tsp_time_limit_s;
  topt.max_iterations = o.tsp_iterations >= 0
                            ? o.tsp_iterations
                            : std::max<int64_t>(o.tsp_min_iterations, kTspRoundsPerNode * n);
  return topt;
}

// Clusters of the tour nodes `order` (1..n-1): Remap by segment, then (ASIP, not flat)
// MergeOutliers and LocalReorder on the TSP costs.
std::vector<Cluster> ClusterTour(const std::vector<int>& order, const std::vector<int>& reachable,
                                 const std::vector<Candidate>& vps,
                                 const std::vector<SurfaceSegment>& segs,
                                 const std::vector<double>& cost, const AsipOptions& o,
                                 const TspOptions& topt) {
  const int n = static_cast<int>(reachable.size()) + 1;
  std::vector<int> segment_of(n, -1);
  for (int k = 1; k < n; ++k) segment_of[k] = vps[reachable[k - 1]].vp.segment;
  std::vector<Cluster> clusters = Remap(order, segment_of);
  if (!o.clustering) return clusters;
  std::vector<Candidate> rvps;
  for (int r : reachable) rvps.push_back(vps[r]);
  const std::vector<int> cols_r = ColumnIndices(rvps, segs);
  std::vector<int> column_of(n, 0);
  for (int k = 1; k < n; ++k) column_of[k] = cols_r[k - 1];
  auto d = [&](int a, int b) { return cost[static_cast<size_t>(a) * n + b]; };
  clusters = MergeOutliers(clusters, o.clusters, column_of, d);
  return LocalReorder(
      clusters, [&](int entry, const std::vector<int>& members, const std::vector<int>& next) {
        return ReorderCluster(entry < 0 ? 0 : entry, members, next, d, topt);
      });
}

// The viewpoints in visiting order, cluster by cluster, with their cluster ids.
std::vector<Viewpoint> VisitOrder(const std::vector<Cluster>& clusters,
                                  const std::vector<int>& reachable,
                                  const std::vector<Candidate>& vps) {
  std::vector<Viewpoint> out;
  for (size_t ci = 0; ci < clusters.size(); ++ci) {
    for (int k : clusters[ci].members) {
      Viewpoint v = vps[reachable[k - 1]].vp;
      v.cluster = static_cast<int>(ci);
      out.push_back(v);
    }
  }
  return out;
}

// Counts of what each stage did, for the plan's metrics.
struct StageCounts {
  int segments = 0;
  int clusters = 0;
  int pattern_viewpoints = 0;
  int moved = 0;
  int dropped = 0;
  int gap_added = 0;
  int pruned = 0;
  double pattern_coverage = 0.0;
  double dropped_coverage_loss = 0.0;
  double tsp_length_m = 0.0;
};

// Method, settings, segments and metrics of the draft.
void DescribeDraft(const std::vector<SurfaceSegment>& segs, const AsipOptions& o,
                   const StageCounts& s, PlanDraft* draft) {
  for (const SurfaceSegment& seg : segs) {
    draft->segments.push_back({seg.id, seg.normal, seg.length_m});
  }
  draft->method = o.clustering ? "asip" : "flat";
  draft->settings[draft->method] = AsipOptionsToJson(o);
  auto& m = draft->extra_metrics;
  m["n_segments"] = s.segments;
  m["n_clusters"] = s.clusters;
  m["pattern_viewpoints"] = s.pattern_viewpoints;
  m["moved_viewpoints"] = s.moved;
  m["dropped_viewpoints"] = s.dropped;
  m["gap_viewpoints"] = s.gap_added;
  m["pruned_viewpoints"] = s.pruned;
  m["pattern_coverage"] = s.pattern_coverage;
  // Coverage the dropped viewpoints alone would have added to the pattern (before gap
  // filling, which aims at what they leave unseen).
  m["dropped_coverage_loss"] = s.dropped_coverage_loss;
  m["tsp_length_m"] = s.tsp_length_m;
}

}  // namespace

nlohmann::ordered_json AsipOptionsToJson(const AsipOptions& o) {
  const auto& s = o.segmentation;
  const auto& v = o.viewpoints;
  return {{"segmentation",
           {{"smoothness_deg", s.smoothness_deg},
            {"curvature_max_per_m", s.curvature_max_per_m},
            {"neighbour_factor", s.neighbour_factor}}},
          {"viewpoints",
           {{"standoff_m", v.standoff_m},
            {"min_standoff_m", v.min_standoff_m},
            {"overlap", v.overlap},
            {"vertical_overlap", v.vertical_overlap},
            {"min_z_m", v.min_z_m},
            {"ceiling_margin_m", v.ceiling_margin_m},
            {"margin_m", v.margin_m}}},
          {"clusters", {{"tau_initial", o.clusters.tau_initial}, {"tau_max", o.clusters.tau_max}}},
          {"clustering", o.clustering},
          {"fill_gaps", o.fill_gaps},
          {"gap_min_gain_m2", o.gap_min_gain_m2},
          {"prune_redundant", o.prune_redundant},
          {"prune_max_unique_m2", o.prune_max_unique_m2},
          {"yaw_weight_m_per_rad", o.yaw_weight_m_per_rad},
          {"tsp_iterations", o.tsp_iterations},
          {"seed", o.seed}};
}

Plan PlanAsip(const PlanningContext& ctx, const AsipOptions& o, double t0_s) {
  const TargetSurface& ts = ctx.surface();
  nlohmann::ordered_json timing;  // seconds per stage, for users tuning large scenes
  double t_mark = SteadySeconds();
  timing["context"] = t_mark - t0_s;
  auto lap = [&](const char* stage) {
    const double now = SteadySeconds();
    timing[stage] = now - t_mark;
    t_mark = now;
  };
  StageCounts counts;
  const std::vector<SurfaceSegment> segs = SegmentSurface(ts, o.segmentation);
  lap("segmentation");
  ViewpointSet pattern;
  std::vector<UnreachableViewpoint> cut_off;
  std::vector<Candidate> vps = PatternViewpoints(ctx, segs, o, &pattern, &cut_off);
  lap("viewpoints");
  std::vector<uint32_t> count = ViewCounts(ts, vps);
  counts.pattern_coverage = CoveredShare(ts, count);
  counts.dropped_coverage_loss = DroppedCoverageLoss(ctx, pattern.dropped_viewpoints, count);
  if (o.fill_gaps) counts.gap_added += AddGapViewpoints(ctx, segs, o, &count, &vps);
  if (o.prune_redundant) {
    counts.pruned = PruneRedundant(ts, o, &count, &vps);
    // Pruning may leave a few cells (at most prune_max_unique_m2 per viewpoint) unseen: aim
    // new viewpoints at them.
    if (o.fill_gaps) counts.gap_added += AddGapViewpoints(ctx, segs, o, &count, &vps);
  }
  lap("gaps_and_pruning");
  PlanDraft draft;
  draft.unreachable = std::move(cut_off);
  const Reachability reach = ReachFromStart(ctx, vps, &draft.unreachable);
  const int n = static_cast<int>(reach.reachable.size()) + 1;
  const std::vector<double> cost = TourCosts(reach, vps, o.yaw_weight_m_per_rad);
  lap("travel_costs");
  const TspOptions topt = GlobalTspOptions(o, n);
  const TspResult tour = SolveTsp(TspInstance::FromMatrix(n, cost), topt);
  const std::vector<int> order(tour.tour.begin() + 1, tour.tour.end());  // nodes 1..n-1
  lap("tsp");
  const std::vector<Cluster> clusters =
      ClusterTour(order, reach.reachable, vps, segs, cost, o, topt);
  draft.viewpoints = VisitOrder(clusters, reach.reachable, vps);
  lap("clusters");
  draft.extra_metrics["timing_s"] = timing;
  counts.segments = static_cast<int>(segs.size());
  counts.clusters = static_cast<int>(clusters.size());
  counts.pattern_viewpoints = static_cast<int>(pattern.viewpoints.size());
  counts.moved = pattern.moved;
  counts.dropped = pattern.dropped;
  counts.tsp_length_m = tour.length;
  DescribeDraft(segs, o, counts, &draft);
  return AssemblePlan(ctx, std::move(draft), t0_s);
}

}  // namespace asip
