// Dispatch over the global planning methods (see planner.h).
#include "global/planner.h"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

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

Plan PlanScene(const Scene& scene, const std::string& method, const GlobalPlanOptions& options) {
  const double t0 = SteadySeconds();
  // The reference map only: a copy without the hidden obstacles.
  Scene reference = scene;
  reference.obstacles.clear();
  if (method == "asip" || method == "flat") {
    const PlanningContext ctx(reference, options.common);
    AsipOptions o = options.asip;
    o.clustering = method == "asip";
    return PlanAsip(ctx, o, t0);
  }
  if (method == "asip-paper") {
    const PlanningContext ctx(reference, options.common);
    Plan plan = PlanAsip(ctx, PaperAlgorithmOne(options.asip), t0);
    plan.method = method;
    plan.settings[method] = plan.settings["asip"];
    plan.settings.erase("asip");
    return plan;
  }
  if (method == "fc-style") {
    const PlanningContext ctx(reference, options.common);
    return PlanFcStyle(ctx, options.fc, t0);
  }
  if (method == "hcpp-style") {
    const PlanningContext ctx(reference, options.common);
    return PlanHcppStyle(ctx, options.hcpp, t0);
  }
  RequirePlannerMethod(method);
  return {};  // not reached: RequirePlannerMethod throws for every other name
}

}  // namespace asip
