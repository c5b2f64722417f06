// asip plan: the global plan of a scene's reference map (SPEC section 3, asip-plan/1).
#include <fmt/format.h>

#include <iostream>
#include <memory>

#include "commands.h"
#include "config/plan_options_json.h"
#include "flag_checks.h"
#include "formats/plan_json.h"
#include "formats/scene_json.h"
#include "global/gsd_target.h"
#include "global/planner.h"

namespace asip::cli {

void AddPlan(CLI::App& app) {
  auto* cmd =
      app.add_subcommand("plan", "Global inspection plan of a scene (ignores its obstacles)");
  struct Args {
    std::string scene, out, config, method = "asip";
    bool no_timing = false;
    double gsd_mm = -1.0, overlap = -1.0;  // < 0: not given
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("SCENE", a->scene, "Scene file (asip-scene/1)")->required();
  cmd->add_option("--out", a->out, "Output plan file (asip-plan/1)")->required();
  cmd->add_option(
         "--method", a->method,
         "Planning method: asip, asip-paper (Algorithm 1 alone), flat (ablation), fc-style, "
         "hcpp-style (baselines)")
      ->capture_default_str();
  cmd->add_option("--config", a->config,
                  "JSON file of options (keys as in a plan's settings: camera, cell_size_m, uav, "
                  "asip.viewpoints.standoff_m, ...)");
  cmd->add_option("--gsd-mm", a->gsd_mm,
                  "Plan to this ground sampling distance, mm/px: standoff, spacing and rows follow "
                  "from it, the overlap and the camera (config key gsd.target_mm; 0: off)")
      ->check(CLI::Range(0.0, 1000.0));
  cmd->add_option("--overlap", a->overlap,
                  "With --gsd-mm: share of a footprint overlapping its neighbours', along the "
                  "wall and between rows (config key gsd.overlap, default 0.2)")
      ->check(CLI::Range(0.0, 0.9));
  cmd->add_flag("--no-timing", a->no_timing,
                "Write wall-clock figures as 0 so that the same inputs give a byte-identical file");
  cmd->callback([a] {
    const Scene scene = LoadScene(a->scene);
    GlobalPlanOptions options = LoadPlanOptions(a->config);
    CheckFlag("--method", [&] { RequirePlannerMethod(a->method); });
    if (a->gsd_mm >= 0) options.common.gsd.gsd_mm = a->gsd_mm;
    if (a->overlap >= 0) options.common.gsd.overlap = a->overlap;
    if (a->overlap >= 0 && options.common.gsd.gsd_mm <= 0) {
      throw InputError("--overlap: needs a GSD target (--gsd-mm or gsd.target_mm in --config)");
    }
    if (options.common.gsd.gsd_mm > 0) {
      const std::string where = a->gsd_mm >= 0 ? "--gsd-mm" : a->config + ": gsd.target_mm";
      CheckFlag(where.c_str(), [&] { GsdGeometryOf(options.common.camera, options.common.gsd); });
    }
    Plan plan = PlanScene(scene, a->method, options);
    const double plan_time_s = plan.metrics["plan_time_s"].get<double>();
    if (a->no_timing) OmitTimings(&plan);
    SavePlan(plan, a->out);
    const auto& m = plan.metrics;
    std::cout << fmt::format(
        "wrote {}: {} viewpoints in {} clusters, coverage {:.2f} %, length {:.1f} m, "
        "mean |dyaw| {:.3f} rad, {:.3f} s\n",
        a->out, m["n_viewpoints"].get<int>(), plan.clusters.size(),
        100 * m["coverage"].get<double>(), m["length_m"].get<double>(),
        m["mean_abs_dyaw_rad"].get<double>(), plan_time_s);
    if (m.contains("gsd")) std::cout << FormatGsdRecord(m["gsd"]);
  });
}

}  // namespace asip::cli
