// The ASIP global planner (see asip_planner.h).
#include "global/asip_planner.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <numeric>

#include "global/asip_viewpoints.h"

namespace asip {
namespace {

using asip_stages::AddGapViewpoints;
using asip_stages::Candidate;
using asip_stages::CoveredShare;
using asip_stages::DroppedCoverageLoss;
using asip_stages::PatternViewpoints;
using asip_stages::PruneRedundant;
using asip_stages::ViewCounts;

constexpr double kInf = std::numeric_limits<double>::infinity();

// Bin of a viewpoint's position along its segment when ranking viewpoints into columns, m.
constexpr double kColumnBin_m = 0.05;
// ILS rounds of the global TSP when tsp_iterations is automatic (< 0): this many per node, at
// most kTspMaxAutoRounds. The cap bounds the time of plans of thousands of viewpoints (a GSD
// plan): halving the rounds of a 5,900-viewpoint plan from 117,000 lengthens its tour by under
// 0.2 % and saves about 0.3 s of its 2.
constexpr int kTspRoundsPerNode = 20;
constexpr int64_t kTspMaxAutoRounds = 60'000;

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

// TSP cost of a pair of viewpoints with no finite travel distance between them, m. Both have
// a finite distance from the start, but in large scenes far pairs get the straight lower
// bound without a route, so two viewpoints can each count as reachable while no route joins
// them. TspInstance takes finite costs only: the pair gets a cost far above any real leg.
constexpr double kNoRouteCost_m = 1e6;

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
// weighted turn between viewpoints, row-major n x n. When every viewpoint is reachable the
// travel matrix becomes the costs in place (r->dist is taken).
std::vector<double> TourCosts(Reachability* r, const std::vector<Candidate>& vps,
                              double yaw_weight_m_per_rad) {
  const int n = static_cast<int>(r->reachable.size()) + 1;
  const int full = r->points;
  auto node_pt = [&](int k) { return k == 0 ? 0 : r->reachable[k - 1] + 1; };
  std::vector<double> yaw(n, 0.0);
  for (int k = 1; k < n; ++k) yaw[k] = vps[r->reachable[k - 1]].vp.yaw;
  const bool all = n == full;
  std::vector<double> cost = all ? std::move(r->dist) : std::vector<double>(size_t(n) * n, 0.0);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      if (i == j) continue;
      const size_t at = static_cast<size_t>(i) * n + j;
      double c = all ? cost[at] : r->dist[static_cast<size_t>(node_pt(i)) * full + node_pt(j)];
      if (i > 0 && j > 0) c += yaw_weight_m_per_rad * std::abs(WrapAngle(yaw[j] - yaw[i]));
      cost[at] = std::isfinite(c) ? c : kNoRouteCost_m;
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
  topt.max_iterations =
      o.tsp_iterations >= 0
          ? o.tsp_iterations
          : std::max<int64_t>(o.tsp_min_iterations,
                              std::min<int64_t>(int64_t{kTspRoundsPerNode} * n, kTspMaxAutoRounds));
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
  Reachability reach = ReachFromStart(ctx, vps, &draft.unreachable);
  const int n = static_cast<int>(reach.reachable.size()) + 1;
  const TspInstance costs =
      TspInstance::FromMatrix(n, TourCosts(&reach, vps, o.yaw_weight_m_per_rad));
  const std::vector<double>& cost = costs.matrix();
  lap("travel_costs");
  const TspOptions topt = GlobalTspOptions(o, n);
  const TspResult tour = SolveTsp(costs, topt);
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
