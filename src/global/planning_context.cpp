// Shared planning context and plan assembly (see planning_context.h).
#include "global/planning_context.h"

#include <fmt/format.h>

#include <chrono>
#include <cmath>

#include "world/flight_time.h"

namespace asip {

PlanningContext::PlanningContext(const Scene& scene, const CommonPlanOptions& options)
    : scene_(scene),
      options_(options),
      surface_(BuildTargetSurface(scene, options.cell_size_m)),
      solids_(scene),
      occlusion_(BuildOcclusion(scene, WorldKind::kReference)),
      travel_(scene, options.uav.radius_m, options.travel),
      start_(StartOf(scene)) {
  visibility_ = std::make_unique<VisibilityEvaluator>(surface_, occlusion_, options.camera,
                                                      options.gsd.gsd_mm);
  start_region_ = travel_.grid().ComponentOf(Xy(start_));
}

bool PlanningContext::Usable(const Vec2& xy, double clearance) const {
  if (solids_.InsideSolid(xy) || solids_.Clearance(xy) < clearance) return false;
  const int region = travel_.grid().ComponentOf(xy);
  return region >= 0 && region == start_region_;
}

std::string PlanningContext::WhyUnusable(const Vec2& xy, double clearance) const {
  if (solids_.InsideSolid(xy)) return "inside a wall";
  if (solids_.Clearance(xy) < clearance) {
    return fmt::format("closer than {:g} m to a wall", clearance);
  }
  const int region = travel_.grid().ComponentOf(xy);
  if (region < 0) return "not in the free space of the travel grid";
  if (start_region_ < 0) {
    return "no collision-free path from the start (the start has no free space around it)";
  }
  if (region != start_region_) {
    return "no collision-free path from the start (free space closed off from it)";
  }
  return "";
}

std::vector<std::vector<uint32_t>> PlanningContext::SeenSets(
    const std::vector<CameraPose>& poses) const {
  std::vector<std::vector<uint32_t>> out(poses.size());
  for (size_t i = 0; i < poses.size(); ++i) visibility_->SeenCells(poses[i], &out[i]);
  return out;
}

double SteadySeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

nlohmann::ordered_json CommonOptionsToJson(const CommonPlanOptions& o) {
  nlohmann::ordered_json j = {
      {"camera", CameraToJson(o.camera)},
      {"cell_size_m", o.cell_size_m},
      {"uav", {{"radius_m", o.uav.radius_m}, {"margin_m", o.travel.margin_m}}},
      {"travel", {{"grid_m", o.travel.grid_m}, {"merge_nodes_m", o.travel.merge_nodes_m}}}};
  if (o.gsd.gsd_mm > 0) j["gsd"] = {{"target_mm", o.gsd.gsd_mm}, {"overlap", o.gsd.overlap}};
  if (o.sorties.max_flight_s > 0) j["sorties"] = SortieOptionsToJson(o.sorties);
  return j;
}

Plan AssemblePlan(const PlanningContext& ctx, PlanDraft draft, double t0_s) {
  Plan plan;
  plan.method = draft.method;
  plan.settings = CommonOptionsToJson(ctx.options());
  for (auto it = draft.settings.begin(); it != draft.settings.end(); ++it) {
    plan.settings[it.key()] = it.value();
  }
  plan.segments = std::move(draft.segments);
  plan.viewpoints = std::move(draft.viewpoints);
  for (size_t i = 0; i < plan.viewpoints.size(); ++i) plan.viewpoints[i].id = static_cast<int>(i);
  // Clusters: runs of equal cluster id in visiting order.
  for (const Viewpoint& v : plan.viewpoints) {
    if (plan.clusters.empty() || plan.clusters.back().id != v.cluster) {
      plan.clusters.push_back({v.cluster, v.segment, {}});
    }
    plan.clusters.back().viewpoints.push_back(v.id);
  }
  // Path from the start through every viewpoint.
  plan.path.push_back(ctx.start());
  Vec3 at = ctx.start();
  for (const Viewpoint& v : plan.viewpoints) {
    std::vector<Vec3> leg = ctx.travel().Path(at, v.p);
    if (leg.empty()) leg = {at, v.p};  // planners only order reachable viewpoints
    plan.path.insert(plan.path.end(), leg.begin() + 1, leg.end());
    at = v.p;
  }
  // Metrics, computed as the evaluator does.
  std::vector<uint8_t> seen(ctx.surface().cell_count(), 0);
  std::vector<double> yaws;
  for (const Viewpoint& v : plan.viewpoints) {
    ctx.visibility().MarkSeen({v.p, v.yaw, v.pitch}, &seen);
    yaws.push_back(v.yaw);
  }
  double dyaw = 0.0;
  for (size_t i = 1; i < yaws.size(); ++i) dyaw += std::abs(WrapAngle(yaws[i] - yaws[i - 1]));
  if (yaws.size() > 1) dyaw /= static_cast<double>(yaws.size() - 1);
  const double total = ctx.surface().TotalArea();
  plan.metrics["coverage"] = total > 0 ? ctx.surface().FlaggedArea(seen) / total : 0.0;
  plan.metrics["length_m"] = PathLength(plan.path);
  plan.metrics["mean_abs_dyaw_rad"] = dyaw;
  plan.metrics["flight_time_s"] = EstimateFlightTime(plan, ctx.options().uav).total_s;
  plan.metrics["n_viewpoints"] = static_cast<int>(plan.viewpoints.size());
  plan.metrics["plan_time_s"] = 0.0;  // set last, below
  nlohmann::ordered_json unreachable = nlohmann::ordered_json::array();
  for (const auto& u : draft.unreachable) {
    unreachable.push_back(
        {{"p", {u.p.x(), u.p.y(), u.p.z()}}, {"yaw", u.yaw}, {"reason", u.reason}});
  }
  plan.metrics["unreachable_viewpoints"] = static_cast<int>(draft.unreachable.size());
  for (auto it = draft.extra_metrics.begin(); it != draft.extra_metrics.end(); ++it) {
    plan.metrics[it.key()] = it.value();
  }
  plan.metrics["unreachable"] = unreachable;
  plan.metrics["plan_time_s"] = SteadySeconds() - t0_s;
  return plan;
}

}  // namespace asip
