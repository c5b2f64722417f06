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
#include "global/sorties.h"

namespace asip::cli {

void AddPlan(CLI::App& app) {
  auto* cmd =
      app.add_subcommand("plan", "Global inspection plan of a scene (ignores its obstacles)");
  struct Args {
    std::string scene, out, config, method = "asip";
    bool no_timing = false;
    double gsd_mm = -1.0, overlap = -1.0;        // < 0: not given
    double max_flight_s = -1.0, reserve = -1.0;  // < 0: not given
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
  cmd->add_option("--max-flight-s", a->max_flight_s,
                  "Split the tour into sorties of at most this flight time, s, the reserve "
                  "included, each from the take-off point or a landing point of the scene back "
                  "to one (config key sorties.max_flight_s; 0: one flight)")
      ->check(CLI::Range(0.0, 1e6));
  cmd->add_option("--reserve", a->reserve,
                  "With --max-flight-s: share of it kept in reserve at landing (config key "
                  "sorties.reserve, default 0.2)")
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
    if (a->max_flight_s >= 0) options.common.sorties.max_flight_s = a->max_flight_s;
    if (a->reserve >= 0) options.common.sorties.reserve = a->reserve;
    if (a->reserve >= 0 && options.common.sorties.max_flight_s <= 0) {
      throw InputError(
          "--reserve: needs a flight time (--max-flight-s or sorties.max_flight_s in "
          "--config)");
    }
    Plan plan;
    try {
      plan = PlanScene(scene, a->method, options);
    } catch (const SortieError& e) {
      const std::string where =
          a->max_flight_s >= 0 ? "--max-flight-s" : a->config + ": sorties.max_flight_s";
      throw InputError(fmt::format("{}: {}", where, e.what()));
    }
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
    if (m.contains("sorties")) std::cout << FormatSortieRecord(m["sorties"]);
  });
}

}  // namespace asip::cli
