// The hcpp-style baseline (see hcpp_style.h).
//
// Why the defaults are what they are. The candidate standoffs are the range every method may
// use: 1.0 m to the camera's useful range (4.0 m) every 0.25 m. With them, the heights are the
// setting with the least mean flight time (SPEC section 4) at full coverage on `bench global
// --instances 4 --seed 777`, configs 1-5: three heights {0.5, 1.5, 2.5} fly 365-602 s
// (244-358 m, |dyaw| 1.37-1.47 rad); four heights {0.5, 1.2, 1.8, 2.5} fly 450-732 s; three
// heights with standoffs only to 3.0 m fly 352-610 s (about as fast: the far standoffs buy
// hcpp-style little), four heights to 3.0 m 490-825 s. The other settings were chosen for the
// shortest mean plan at full coverage on configs 1-5 (seeds 1-10):
// - tiles of 10 m; 5 m and 7.5 m tiles are 2-6 % longer.
// - a sample step of 0.5 m: 0.4 m is 1 % shorter for 30 % more plan time; 0.7 m is 3 % longer
//   and 1.0 m loses coverage.
// - yaw faces the surface: fans of -30/0/+30 deg are 4 % longer at 4x the plan time, the mean
//   seen direction is as long with more |dyaw| (1.12 rad).
// - a greedy min gain of 0.005 m^2 (0.02 m^2 is 2 % shorter at 99.93 % coverage).
// - each sub-space's path ends toward the next sub-space's centre (a free open path is 5 %
//   longer); more ILS rounds change nothing.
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
