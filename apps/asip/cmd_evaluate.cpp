// asip evaluate: the metrics of SPEC section 4 recomputed for a plan or a run.
#include <fmt/format.h>

#include <iostream>
#include <memory>

#include "commands.h"
#include "eval/evaluate.h"
#include "eval/metrics_report.h"
#include "formats/json_util.h"
#include "formats/plan_json.h"
#include "formats/scene_json.h"

namespace asip::cli {

void AddEvaluate(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "evaluate", "Recompute coverage, length and |dyaw| of a plan or run (SPEC section 4)");
  struct Args {
    std::string scene, input, config, camera;
    bool json = false, strict = false;
    double gsd_mm = 0.0;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("SCENE", a->scene, "Scene file (asip-scene/1)")->required();
  cmd->add_option("PLAN_OR_RUN", a->input, "Plan (asip-plan/1) or run (asip-run/1) file")
      ->required();
  cmd->add_option("--config", a->config,
                  "JSON file of settings (camera, cell_size_m, camera_rate_hz) used where the "
                  "plan or run does not record them");
  cmd->add_flag("--json", a->json, "Print the metrics as JSON");
  cmd->add_option("--camera", a->camera,
                  "JSON file of camera keys (hfov_deg, range_max_m, ...): score with this camera "
                  "instead of the one the file records");
  cmd->add_flag("--strict", a->strict,
                "Exit 1 when the file has any violation (path start, viewpoint order, "
                "collisions, teleports, infeasible acceleration)");
  cmd->add_option("--gsd-mm", a->gsd_mm,
                  "Count a cell only where seen at a ground sampling distance of at most this, "
                  "mm/px (0: off)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1000.0));
  cmd->callback([a] {
    const Scene scene = LoadScene(a->scene);
    const PlanOrRun input = LoadPlanOrRun(a->input);
    const EvalOptions base = LoadEvalConfig(a->config);
    EvalOverrides overrides;
    overrides.gsd_max_mm = a->gsd_mm;
    if (!a->camera.empty()) overrides.camera = LoadCameraFile(a->camera);
    const PlanOrRunMetrics m = EvaluatePlanOrRun(scene, input, base, a->input, overrides);
    const size_t violations = ViolationCount(m);
    const std::string text = a->json ? DumpPretty(MetricsToJson(m)) : FormatMetrics(m);
    std::cout << text << std::flush;
    if (a->strict && violations > 0) {
      throw CheckFailed(fmt::format("{}: {} violation{} (--strict)", a->input, violations,
                                    violations == 1 ? "" : "s"));
    }
  });
}

}  // namespace asip::cli
