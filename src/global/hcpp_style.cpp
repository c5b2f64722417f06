// The hcpp-style baseline (see hcpp_style.h).
//
// Tuning on generated scenes of configs 1-5 (seeds 1-6 for the sweep, 1-10 to confirm); every
// setting below kept coverage at 100.00 % unless noted; mean length / mean |dyaw| over all:
// - tiles of 7.5 m: 454 m / 1.12 rad; 5 m: 470 / 1.05; 10 m: 444 / 1.11 (kept).
// - heights {0.5, 1.5, 2.5}: 444 m; {0.5, 1.2, 1.8, 2.5}: 390 m / 1.04 rad (kept); five
//   heights: 419 m; {0.8, 2.2}: coverage down to 99.18 %; {0.7, 1.5, 2.3}: 99.73 %.
// - sample step 0.5 m (kept); 0.4 m: 387 m (-1 %) for 30 % more plan time; 0.7 m: +3 %;
//   1.0 m: coverage down to 99.04 %.
// - yaw fans of -30/0/+30 deg around the normal: 404 m, 1.14 rad, 4x plan time; the mean seen
//   direction (FC-Planner's rule): 390 m, 1.12 rad. Kept facing the surface.
// - distances as fc-style (3.0 m added: 323 m, 1.39 rad; left out for the same reason).
// - greedy min gain 0.02 m^2: coverage 99.93 %, -2 % length; kept 0.005 m^2.
// - ending each sub-space toward the next centre (kept): 454 vs 477 m for a free open path;
//   more ILS rounds: no change.
#include "global/hcpp_style.h"

namespace asip {

nlohmann::ordered_json HcppStyleOptionsToJson(const HcppStyleOptions& o) {
  return {{"subspaces", SubspaceOptionsToJson(o.subspaces)},
          {"candidates", SurfaceCandidateOptionsToJson(o.candidates)},
          {"cover", GreedyCoverOptionsToJson(o.cover)},
          {"prune_redundant", o.prune_redundant},
          {"prune_max_unique_m2", o.prune_max_unique_m2},
          {"tour", SubspaceTourOptionsToJson(o.tour)}};
}

Plan PlanHcppStyle(const PlanningContext& ctx, const HcppStyleOptions& o, double t0_s) {
  const TargetSurface& ts = ctx.surface();
  const Subspaces subspaces = DecomposeFreeSpace(ctx.travel().grid(), o.subspaces);
  const std::vector<CoverCandidate> candidates = SurfaceCandidates(ctx, o.candidates);
  const int k_count = subspaces.count();

  // Candidates by sub-space, and the sub-space order from the start over their centres.
  std::vector<std::vector<int>> pool(k_count);
  for (size_t i = 0; i < candidates.size(); ++i) {
    const int k = subspaces.Of(Xy(candidates[i].p));
    if (k >= 0) pool[k].push_back(static_cast<int>(i));
  }
  std::vector<int> used;
  for (int k = 0; k < k_count; ++k) {
    if (!pool[k].empty()) used.push_back(k);
  }
  const std::vector<double> centre_travel =
      SubspaceTravelMatrix(ctx.travel(), ctx.start(), {}, subspaces);
  const std::vector<int> order = OrderSubspaces(centre_travel, k_count, used, o.tour);

  // Coverage-priority selection, sub-space by sub-space in visiting order.
  std::vector<std::vector<uint32_t>> sets;
  for (const CoverCandidate& c : candidates) sets.push_back(c.seen);
  const std::vector<double> area = CellAreas(ts);
  std::vector<uint8_t> covered(ts.cell_count(), 0);
  std::vector<int> picks;
  for (int k : order) {
    const std::vector<int> chosen = GreedySetCover(sets, pool[k], area, &covered, o.cover);
    picks.insert(picks.end(), chosen.begin(), chosen.end());
  }
  const int greedy_picks = static_cast<int>(picks.size());
  if (o.prune_redundant) picks = RemoveRedundant(sets, picks, area, o.prune_max_unique_m2);

  PlanDraft draft;
  const BaselineViewpoints vps = SplitReachable(ctx, subspaces, candidates, picks, &draft);
  ListCutOff(ctx, o.candidates, o.cover, covered, &draft);  // closed-off rooms, with reasons
  const SubspaceTour tour = SequenceBySubspace(vps.travel, vps.subspace, k_count, o.tour, order);
  AppendTour(tour, vps, &draft);

  draft.method = "hcpp-style";
  draft.settings[draft.method] = HcppStyleOptionsToJson(o);
  draft.extra_metrics["n_subspaces"] = k_count;
  draft.extra_metrics["visited_subspaces"] = static_cast<int>(tour.subspaces.size());
  draft.extra_metrics["candidates"] = static_cast<int>(candidates.size());
  draft.extra_metrics["greedy_viewpoints"] = greedy_picks;
  draft.extra_metrics["pruned_viewpoints"] = greedy_picks - static_cast<int>(picks.size());
  return AssemblePlan(ctx, std::move(draft), t0_s);
}

}  // namespace asip
