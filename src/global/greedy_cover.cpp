// Surface-offset candidates, greedy set cover and the baselines' hand-over (see greedy_cover.h).
#include "global/greedy_cover.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <queue>

namespace asip {

nlohmann::ordered_json SurfaceCandidateOptionsToJson(const SurfaceCandidateOptions& o) {
  return {{"sample_step_m", o.sample_step_m},
          {"distances_m", o.distances_m},
          {"heights_m", o.heights_m},
          {"margin_m", o.margin_m},
          {"yaw_offsets_deg", o.yaw_offsets_deg},
          {"mean_direction_yaw", o.mean_direction_yaw}};
}

nlohmann::ordered_json GreedyCoverOptionsToJson(const GreedyCoverOptions& o) {
  return {{"min_gain_m2", o.min_gain_m2}, {"max_picks", o.max_picks}};
}

std::vector<int> SampleColumns(const TargetSurface& ts, double step) {
  std::vector<int> out;
  const int n = static_cast<int>(ts.columns.size());
  int begin = 0;
  while (begin < n) {
    // One chain: [begin, end) with arc positions s.
    std::vector<double> s = {0.0};
    int end = begin + 1;
    while (end < n) {
      const CellColumn& a = ts.columns[end - 1];
      const CellColumn& b = ts.columns[end];
      const double gap = (b.xy - a.xy).norm();
      const double dot = ts.faces[a.face].normal.dot(ts.faces[b.face].normal);
      if (gap > 2.5 * ts.cell_size || dot < 0.5) break;
      s.push_back(s.back() + gap);
      ++end;
    }
    const double length = s.back() + ts.cell_size;
    const int samples = std::max(1, static_cast<int>(std::lround(length / step)));
    int j = 0;
    for (int k = 0; k < samples; ++k) {
      const double target = (k + 0.5) * length / samples - 0.5 * ts.cell_size;
      while (j + 1 < static_cast<int>(s.size()) &&
             std::abs(s[j + 1] - target) <= std::abs(s[j] - target)) {
        ++j;
      }
      if (out.empty() || out.back() != begin + j) out.push_back(begin + j);
    }
    begin = end;
  }
  return out;
}

namespace {

// Every (yaw offset, pitch) pair, yaw offsets outermost.
std::vector<std::pair<double, double>> YawPitchPairs(const std::vector<double>& yaw_offsets_deg,
                                                     const std::vector<double>& pitches) {
  std::vector<std::pair<double, double>> out;
  for (double off : yaw_offsets_deg) {
    for (double pitch : pitches) out.emplace_back(off, pitch);
  }
  return out;
}

}  // namespace

std::vector<CoverCandidate> SurfaceCandidates(const PlanningContext& ctx,
                                              const SurfaceCandidateOptions& o, bool cut_off) {
  const TargetSurface& ts = ctx.surface();
  const FreeGrid& grid = ctx.travel().grid();
  const double clearance = ctx.options().uav.radius_m + o.margin_m;
  const int region = grid.ComponentOf(Xy(ctx.start()));
  std::vector<CoverCandidate> out;
  if (cut_off && region < 0) return out;  // none: the others then keep every region
  std::vector<uint32_t> seen;
  for (int c : SampleColumns(ts, o.sample_step_m)) {
    const Vec2& q = ts.columns[c].xy;
    const Vec2& n = ts.faces[ts.columns[c].face].normal;
    for (double d : o.distances_m) {
      const Vec2 xy = q + d * n;
      if (ctx.solids().InsideSolid(xy) || ctx.solids().Clearance(xy) < clearance) continue;
      if (!grid.IsFree(xy)) continue;
      const bool other_region = region >= 0 && grid.ComponentOf(xy) != region;
      if (other_region != cut_off) continue;
      for (size_t zi = 0; zi < o.heights_m.size(); ++zi) {
        const double z = o.heights_m[zi];
        // Level, and with a GSD target pitched at the edge heights (the first and last).
        std::vector<double> pitches = {0.0};
        if (zi + 1 == o.heights_m.size() && o.gsd_pitch_up_rad != 0) {
          pitches.push_back(o.gsd_pitch_up_rad);
        }
        if (zi == 0 && o.gsd_pitch_down_rad != 0) pitches.push_back(o.gsd_pitch_down_rad);
        for (const auto& [off_deg, pitch] : YawPitchPairs(o.yaw_offsets_deg, pitches)) {
          CoverCandidate cand;
          cand.p = Vec3(xy.x(), xy.y(), z);
          cand.yaw = WrapAngle(std::atan2(-n.y(), -n.x()) + DegToRad(off_deg));
          cand.pitch = pitch;
          ctx.visibility().SeenCells({cand.p, cand.yaw, cand.pitch}, &cand.seen);
          if (o.mean_direction_yaw && !cand.seen.empty()) {
            Vec2 sum = Vec2::Zero();
            for (uint32_t cell : cand.seen) {
              const Vec2 to = Xy(ts.CellCentre(cell)) - xy;
              if (to.norm() > 1e-9) sum += ts.CellArea(cell) * to.normalized();
            }
            if (sum.norm() > 1e-9) {
              cand.yaw = std::atan2(sum.y(), sum.x());
              cand.seen.clear();
              ctx.visibility().SeenCells({cand.p, cand.yaw, cand.pitch}, &cand.seen);
            }
          }
          if (!cand.seen.empty()) out.push_back(std::move(cand));
        }
      }
    }
  }
  return out;
}

void ListCutOff(const PlanningContext& ctx, const SurfaceCandidateOptions& o,
                const GreedyCoverOptions& cover, std::vector<uint8_t> covered, PlanDraft* draft) {
  const std::vector<CoverCandidate> cut = SurfaceCandidates(ctx, o, true);
  std::vector<std::vector<uint32_t>> sets;
  for (const CoverCandidate& c : cut) sets.push_back(c.seen);
  std::vector<int> pool(cut.size());
  std::iota(pool.begin(), pool.end(), 0);
  const double clearance = ctx.options().uav.radius_m + o.margin_m;
  for (int i : GreedySetCover(sets, pool, CellAreas(ctx.surface()), &covered, cover)) {
    draft->unreachable.push_back({cut[i].p, cut[i].yaw, ctx.WhyUnusable(Xy(cut[i].p), clearance)});
  }
}

std::vector<int> GreedySetCover(const std::vector<std::vector<uint32_t>>& sets,
                                const std::vector<int>& pool, const std::vector<double>& cell_area,
                                std::vector<uint8_t>* covered, const GreedyCoverOptions& o) {
  auto gain = [&](int i) {
    double a = 0.0;
    for (uint32_t cell : sets[i]) a += (*covered)[cell] ? 0.0 : cell_area[cell];
    return a;
  };
  // Max-heap on (upper bound of the gain, lower index first).
  struct Entry {
    double bound;
    int index;
    bool operator<(const Entry& e) const {
      return bound != e.bound ? bound < e.bound : index > e.index;
    }
  };
  std::priority_queue<Entry> heap;
  for (int i : pool) heap.push({gain(i), i});
  std::vector<int> picks;
  while (!heap.empty() && (o.max_picks < 0 || static_cast<int>(picks.size()) < o.max_picks)) {
    Entry top = heap.top();
    heap.pop();
    top.bound = gain(top.index);  // refresh: gains only shrink
    if (top.bound < o.min_gain_m2) continue;
    if (!heap.empty() && top < heap.top()) {
      heap.push(top);
      continue;
    }
    picks.push_back(top.index);
    for (uint32_t cell : sets[top.index]) (*covered)[cell] = 1;
  }
  return picks;
}

std::vector<int> RemoveRedundant(const std::vector<std::vector<uint32_t>>& sets,
                                 const std::vector<int>& chosen,
                                 const std::vector<double>& cell_area, double max_unique_m2) {
  std::vector<uint32_t> count(cell_area.size(), 0);
  for (int i : chosen) {
    for (uint32_t cell : sets[i]) ++count[cell];
  }
  std::vector<size_t> order(chosen.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return sets[chosen[a]].size() < sets[chosen[b]].size();
  });
  std::vector<char> keep(chosen.size(), 1);
  for (size_t k : order) {
    double unique = 0.0;
    for (uint32_t cell : sets[chosen[k]]) unique += count[cell] == 1 ? cell_area[cell] : 0.0;
    if (unique > max_unique_m2) continue;
    keep[k] = 0;
    for (uint32_t cell : sets[chosen[k]]) --count[cell];
  }
  std::vector<int> out;
  for (size_t k = 0; k < chosen.size(); ++k) {
    if (keep[k]) out.push_back(chosen[k]);
  }
  return out;
}

std::vector<double> CellAreas(const TargetSurface& ts) {
  std::vector<double> a(ts.cell_count());
  for (size_t i = 0; i < a.size(); ++i) a[i] = ts.CellArea(i);
  return a;
}

BaselineViewpoints SplitReachable(const PlanningContext& ctx, const Subspaces& subspaces,
                                  const std::vector<CoverCandidate>& candidates,
                                  const std::vector<int>& picks, PlanDraft* draft) {
  BaselineViewpoints out;
  for (int i : picks) {
    const CoverCandidate& c = candidates[i];
    const int k = subspaces.Of(Xy(c.p));
    if (k < 0) {
      draft->unreachable.push_back({c.p, c.yaw, "not in the free space"});
      continue;
    }
    out.p.push_back(c.p);
    out.yaw.push_back(c.yaw);
    out.pitch.push_back(c.pitch);
    out.subspace.push_back(k);
  }
  while (true) {  // a second round, if any, recomputes the matrix without the unreachable
    out.travel = SubspaceTravelMatrix(ctx.travel(), ctx.start(), out.p, subspaces);
    BaselineViewpoints kept;
    for (size_t v = 0; v < out.p.size(); ++v) {
      if (std::isfinite(out.travel[v + 1])) {
        kept.p.push_back(out.p[v]);
        kept.yaw.push_back(out.yaw[v]);
        kept.pitch.push_back(out.pitch[v]);
        kept.subspace.push_back(out.subspace[v]);
      } else {
        draft->unreachable.push_back(
            {out.p[v], out.yaw[v], "no collision-free path from the start"});
      }
    }
    if (kept.p.size() == out.p.size()) break;
    out = std::move(kept);
  }
  return out;
}

void AppendTour(const SubspaceTour& tour, const BaselineViewpoints& vps, PlanDraft* draft) {
  for (size_t rank = 0; rank < tour.subspaces.size(); ++rank) {
    for (int v : tour.viewpoints[rank]) {
      Viewpoint vp;
      vp.segment = tour.subspaces[rank];
      vp.cluster = static_cast<int>(rank);
      vp.p = vps.p[v];
      vp.yaw = vps.yaw[v];
      vp.pitch = vps.pitch[v];
      draft->viewpoints.push_back(vp);
    }
  }
}

}  // namespace asip
