// The fc-style baseline (see fc_style.h).
//
// Why the defaults are what they are. The candidate standoffs are the range every method may
// use: 1.0 m to the camera's useful range (4.0 m) every 0.25 m. With them, the heights are the
// setting with the least mean flight time (SPEC section 4) at full coverage on `bench global
// --instances 4 --seed 777`, configs 1-5: three heights {0.5, 1.5, 2.5} fly 327-513 s
// (234-335 m, |dyaw| 1.17-1.27 rad); four heights {0.5, 1.2, 1.8, 2.5} fly 445-688 s; three
// heights with standoffs only to 3.0 m fly 327-542 s, four heights to 3.0 m 476-764 s. The far
// standoffs see a whole 3 m wall in one oblique view, so the greedy cover needs fewer, more
// oblique views: shorter plans, more |dyaw|, coarser images. The other settings were chosen
// for the shortest mean plan at full coverage on configs 1-5 (seeds 1-10):
// - tiles of 10 m (3 x 3 on a config-5 scene); 5 m and 7.5 m tiles are 1-2 % longer.
// - a sample step of 0.5 m: finer steps are within 1 % for 50 % more plan time; 0.7 m is 6 %
//   longer and 1.0 m loses coverage.
// - a greedy min gain of 0.005 m^2 (0.02 m^2 is 0.5 % shorter at 99.92 % coverage).
// - each sub-space's path ends toward the next sub-space's centre (a free open path is 5 %
//   longer); more ILS rounds change nothing, as the sub-space ATSPs have 5-40 nodes.
// - yaw faces the mean seen direction, FC-Planner's rule (facing the surface is 2 % shorter).
#include "global/fc_style.h"

#include <algorithm>
#include <cmath>

namespace asip {

nlohmann::ordered_json FcStyleOptionsToJson(const FcStyleOptions& o, const UavLimits& uav) {
  return {{"subspaces", SubspaceOptionsToJson(o.subspaces)},
          {"candidates", SurfaceCandidateOptionsToJson(o.candidates)},
          {"cover", GreedyCoverOptionsToJson(o.cover)},
          {"prune_redundant", o.prune_redundant},
          {"prune_max_unique_m2", o.prune_max_unique_m2},
          {"v_max", uav.v_max_m_s},
          {"yaw_rate_max", uav.yaw_rate_max_rad_s},
          {"tour", SubspaceTourOptionsToJson(o.tour)}};
}

Plan PlanFcStyle(const PlanningContext& ctx, const FcStyleOptions& o, double t0_s) {
  const TargetSurface& ts = ctx.surface();
  const Subspaces subspaces = DecomposeFreeSpace(ctx.travel().grid(), o.subspaces);
  const std::vector<CoverCandidate> candidates = SurfaceCandidates(ctx, o.candidates);

  // Greedy pruning by coverage over all candidates at once.
  std::vector<std::vector<uint32_t>> sets;
  for (const CoverCandidate& c : candidates) sets.push_back(c.seen);
  std::vector<int> pool(candidates.size());
  for (size_t i = 0; i < pool.size(); ++i) pool[i] = static_cast<int>(i);
  const std::vector<double> area = CellAreas(ts);
  std::vector<uint8_t> covered(ts.cell_count(), 0);
  std::vector<int> picks = GreedySetCover(sets, pool, area, &covered, o.cover);
  const int greedy_picks = static_cast<int>(picks.size());
  if (o.prune_redundant) picks = RemoveRedundant(sets, picks, area, o.prune_max_unique_m2);

  PlanDraft draft;
  BaselineViewpoints vps = SplitReachable(ctx, subspaces, candidates, picks, &draft);
  ListCutOff(ctx, o.candidates, o.cover, covered, &draft);  // closed-off rooms, with reasons

  // Time cost: max(travel / v_max, |dyaw| / yaw_rate_max) between viewpoints; travel time
  // alone from the start and to the sub-space centres, which have no yaw.
  const int nv = static_cast<int>(vps.p.size());
  const size_t n = static_cast<size_t>(1 + nv + subspaces.count());
  const UavLimits& uav = ctx.options().uav;
  std::vector<double> cost = vps.travel;
  for (size_t a = 0; a < n; ++a) {
    for (size_t b = 0; b < n; ++b) {
      double& c = cost[a * n + b];
      c /= uav.v_max_m_s;
      const bool both =
          a >= 1 && b >= 1 && a <= static_cast<size_t>(nv) && b <= static_cast<size_t>(nv);
      if (both)
        c = std::max(c,
                     std::abs(WrapAngle(vps.yaw[b - 1] - vps.yaw[a - 1])) / uav.yaw_rate_max_rad_s);
    }
  }
  const SubspaceTour tour = SequenceBySubspace(cost, vps.subspace, subspaces.count(), o.tour);
  AppendTour(tour, vps, &draft);

  draft.method = "fc-style";
  draft.settings[draft.method] = FcStyleOptionsToJson(o, uav);
  draft.extra_metrics["n_subspaces"] = subspaces.count();
  draft.extra_metrics["visited_subspaces"] = static_cast<int>(tour.subspaces.size());
  draft.extra_metrics["candidates"] = static_cast<int>(candidates.size());
  draft.extra_metrics["greedy_viewpoints"] = greedy_picks;
  draft.extra_metrics["pruned_viewpoints"] = greedy_picks - static_cast<int>(picks.size());
  return AssemblePlan(ctx, std::move(draft), t0_s);
}

}  // namespace asip
