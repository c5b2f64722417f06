// Coverage repair in flight: after each viewpoint visited or skipped, replacement viewpoints for
// the target cells lost with it (CoverageRepair), inserted into the route at the cheapest
// places still ahead.
#include "sim/flight.h"

namespace asip {
namespace sim_internal {

void Route::Insert(size_t at, const Viewpoint& vp, int stands_for) {
  viewpoints.insert(viewpoints.begin() + static_cast<std::ptrdiff_t>(at), vp);
  legs.insert(legs.begin() + static_cast<std::ptrdiff_t>(at), std::vector<Vec3>{vp.p});
  plan_index.insert(plan_index.begin() + static_cast<std::ptrdiff_t>(at), stands_for);
  // The plan path to the next viewpoint started at the one before the replacement.
  if (at + 1 < viewpoints.size()) legs[at + 1] = {viewpoints[at + 1].p};
}

void Flight::ExpectRoute(const Route& route, size_t from, size_t end) {
  if (!repair_) return;
  for (size_t i = from; i < end && i < route.viewpoints.size(); ++i) {
    repair_->Expect(route.viewpoints[i]);
  }
}

size_t Flight::AfterViewpoint(Route* route, const Viewpoint& vp, bool visited, size_t from,
                              size_t end) {
  if (!repair_) return 0;
  if (visited) repair_->Track(CameraPose{p_, yaw_, 0.0}, maps_.unexplained());
  repair_->Done(vp.id);
  // Replacements are not replaced in turn; nothing is planned once the mission ends.
  if (vp.id >= route->first_replacement_id || !TimeLimit().empty()) return 0;
  std::vector<uint32_t> lost = repair_->LostCells(vp, maps_.unexplained(), visited);
  if (static_cast<int>(lost.size()) < o_.repair.min_cells) return 0;
  const LiveView live{&maps_.unexplained(), &maps_.hits(), &field_, o_.uav.radius_m, wall_height_};
  std::vector<Replacement> found = repair_->Propose(
      vp, std::move(lost), live, [this](const Vec3& q) { return legs_.Connected(p_, q); });
  int stands_for = -1;
  for (size_t k = 0; k < route->viewpoints.size(); ++k) {
    if (route->viewpoints[k].id == vp.id) stands_for = route->plan_index[k];
  }
  size_t added = 0;
  for (Replacement& r : found) {
    r.viewpoint.id = route->next_id++;
    r.replaces = vp.id;
    r.skipped = !visited;
    std::vector<Vec3> ahead;
    for (size_t k = from; k < end + added; ++k) ahead.push_back(route->viewpoints[k].p);
    const size_t at = from + CheapestInsertion(p_, ahead, r.viewpoint.p, repair_->walls());
    // In the cluster of the viewpoint it goes before (or after, at the end).
    const size_t neighbour = at < route->viewpoints.size() ? at : at - 1;
    if (neighbour < route->viewpoints.size()) {
      r.viewpoint.cluster = route->viewpoints[neighbour].cluster;
      r.viewpoint.segment = -1;
    }
    route->Insert(at, r.viewpoint, stands_for);
    repair_->Expect(r.viewpoint);
    result_.replacements.push_back(r);
    ++added;
  }
  progress_total_ += added;
  return added;
}

}  // namespace sim_internal
}  // namespace asip
