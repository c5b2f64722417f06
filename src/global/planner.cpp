// Dispatch over the global planning methods (see planner.h).
#include "global/planner.h"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

#include "global/gsd_target.h"

namespace asip {

std::vector<std::string> PlannerMethods() {
  return {"asip", "asip-paper", "flat", "fc-style", "hcpp-style"};
}

AsipOptions PaperAlgorithmOne(const AsipOptions& options) {
  AsipOptions o = options;
  o.clustering = true;
  o.fill_gaps = false;
  o.prune_redundant = false;
  o.yaw_weight_m_per_rad = 0.0;
  return o;
}

void RequirePlannerMethod(const std::string& method) {
  const std::vector<std::string> methods = PlannerMethods();
  if (std::find(methods.begin(), methods.end(), method) != methods.end()) return;
  std::string names;
  for (const auto& m : methods) names += (names.empty() ? "" : ", ") + m;
  throw std::invalid_argument(fmt::format("unknown method '{}' (one of: {})", method, names));
}

namespace {

// The plan's tour split into sorties from the start and the scene's landing points, travel in
// the reference map; the record in metrics.sorties.
void SplitPlanIntoSorties(const PlanningContext& ctx, const SortieOptions& o, Plan* plan) {
  std::vector<Vec3> homes = {ctx.start()};
  homes.insert(homes.end(), ctx.scene().landing_points.begin(), ctx.scene().landing_points.end());
  const LegPath leg = [&ctx](const Vec3& a, const Vec3& b) { return ctx.travel().Path(a, b); };
  SortieSplit split = SplitIntoSorties(*plan, homes, leg, ctx.options().uav, o);
  plan->metrics["sorties"] = SortieMetrics(split, o);
  plan->sorties = std::move(split.sorties);
}

}  // namespace

Plan PlanScene(const Scene& scene, const std::string& method, const GlobalPlanOptions& given) {
  const double t0 = SteadySeconds();
  RequirePlannerMethod(method);
  // The reference map only: a copy without the hidden obstacles.
  Scene reference = scene;
  reference.obstacles.clear();
  const GlobalPlanOptions options = GsdPlanning(given, reference.wall_height);
  const PlanningContext ctx(reference, options.common);
  Plan plan;
  if (method == "asip" || method == "flat") {
    AsipOptions o = options.asip;
    o.clustering = method == "asip";
    plan = PlanAsip(ctx, o, t0);
  } else if (method == "asip-paper") {
    plan = PlanAsip(ctx, PaperAlgorithmOne(options.asip), t0);
    plan.method = method;
    plan.settings[method] = plan.settings["asip"];
    plan.settings.erase("asip");
  } else if (method == "fc-style") {
    plan = PlanFcStyle(ctx, options.fc, t0);
  } else {
    plan = PlanHcppStyle(ctx, options.hcpp, t0);
  }
  if (options.common.gsd.gsd_mm > 0) {
    plan.metrics["gsd"] =
        GsdReport(ctx, options, GsdGeometryOf(options.common.camera, options.common.gsd), plan);
    plan.metrics["plan_time_s"] = SteadySeconds() - t0;
  }
  if (options.common.sorties.max_flight_s > 0) {
    SplitPlanIntoSorties(ctx, options.common.sorties, &plan);
    plan.metrics["plan_time_s"] = SteadySeconds() - t0;
  }
  return plan;
}

}  // namespace asip
