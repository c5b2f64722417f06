// Plan and run values (see plan.h).
#include "world/plan.h"

namespace asip {

double PathLength(const std::vector<Vec3>& path) {
  double len = 0.0;
  for (size_t i = 1; i < path.size(); ++i) len += (path[i] - path[i - 1]).norm();
  return len;
}

namespace {
void ZeroTimes(nlohmann::ordered_json* metrics) {
  for (const char* key : {"plan_time_s", "wall_time_s"}) {
    if (metrics->contains(key)) (*metrics)[key] = 0.0;
  }
  if (metrics->contains("timing_s") && (*metrics)["timing_s"].is_object()) {
    for (auto& [key, value] : (*metrics)["timing_s"].items()) value = 0.0;
  }
  if (metrics->contains("sim") && (*metrics)["sim"].is_object() &&
      (*metrics)["sim"].contains("view_decision_time_s")) {
    (*metrics)["sim"]["view_decision_time_s"] = 0.0;
  }
}
}  // namespace

void OmitTimings(Plan* plan) {
  ZeroTimes(&plan->metrics);
  plan->settings["timing"] = "omitted";
}

void OmitTimings(Run* run) {
  ZeroTimes(&run->metrics);
  run->settings["timing"] = "omitted";
  if (run->plan) OmitTimings(&*run->plan);
}

}  // namespace asip
