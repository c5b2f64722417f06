// Run metrics: EvaluateRun on the flown trajectory plus the simulator's own counts.
#include "eval/run_metrics.h"

#include <algorithm>

namespace asip {

RunMetrics FillRunMetrics(const Scene& truth, SimResult* result) {
  Run& run = result->run;
  const EvalOptions eo = EvalOptionsFromSettings(run.settings);
  RunMetrics m = EvaluateRun(truth, run, eo);
  m.collisions = std::max(m.collisions, result->collisions);
  m.min_clearance_m = std::min(m.min_clearance_m, result->min_clearance_m);
  m.unreachable_viewpoints = static_cast<int>(result->unreachable.size());
  m.wall_time_s = result->wall_time_s;
  m.replacement_viewpoints = static_cast<int>(result->replacements.size());
  const nlohmann::ordered_json unreachable = run.metrics.contains("unreachable_viewpoints")
                                                 ? run.metrics["unreachable_viewpoints"]
                                                 : nlohmann::ordered_json::array();
  nlohmann::ordered_json j;
  j["coverage"] = m.coverage;
  j["length_m"] = m.length_m;
  j["duration_s"] = m.duration_s;
  j["mean_abs_dyaw_rad"] = m.mean_abs_dyaw_rad;
  j["min_clearance_m"] = m.min_clearance_m;
  j["collisions"] = m.collisions;
  j["unreachable_viewpoints"] = unreachable;
  j["occluded_region_coverage"] = m.occluded_region_coverage;
  j["wall_time_s"] = m.wall_time_s;
  j["n_visits"] = m.n_visits;
  j["replacement_viewpoints"] = result->replacements.size();
  j["replacements"] = run.metrics.contains("replacements") ? run.metrics["replacements"]
                                                           : nlohmann::ordered_json::array();
  j["sim"] = {{"mpc_solves", result->mpc_solves},
              {"mpc_braking", result->mpc_braking},
              {"replans", result->replans},
              {"guard_brakes", result->guard_brakes},
              {"static_plans", result->static_plans},
              {"static_fallbacks", result->static_fallbacks},
              {"view_decisions", result->view_decisions},
              {"view_adapted", result->view_adapted},
              {"view_decision_time_s", result->view_decision_time_s},
              {"position_shifts", result->position_shifts},
              {"direct_tracking", result->direct_tracking},
              {"timed_out", result->timed_out},
              {"cluster_plans", result->cluster_plans},
              {"motion_replans", result->motion_replans},
              {"handovers", result->handovers}};
  // What the simulator records beyond these: why it stopped early, the battery's sorties, the
  // resumptions.
  for (const char* key : {"stop_reason", "sorties_flown", "early_returns", "battery_deaths",
                          "battery", "sorties", "resumes"}) {
    if (run.metrics.contains(key)) j[key] = run.metrics[key];
  }
  run.metrics = std::move(j);
  return m;
}

}  // namespace asip
