// The plan a flight flies (see plan_source.h).
#include "config/plan_source.h"

#include "config/plan_options_json.h"
#include "formats/plan_json.h"
#include "global/planner.h"

namespace asip {

Plan LoadOrMakePlan(const Scene& scene, const std::string& plan_path, const std::string& method,
                    const std::string& plan_config_path) {
  if (!plan_path.empty()) return LoadPlan(plan_path);
  const GlobalPlanOptions options =
      plan_config_path.empty() ? GlobalPlanOptions{} : LoadPlanOptions(plan_config_path);
  return PlanScene(scene, method, options);
}

}  // namespace asip
