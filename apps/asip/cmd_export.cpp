// asip export: a plan or run as CSV, a QGroundControl mission, a coverage mesh (PLY) or JSON.
#include <fmt/format.h>

#include <iostream>
#include <memory>

#include "commands.h"
#include "eval/metrics_report.h"
#include "flag_checks.h"
#include "formats/export_csv.h"
#include "formats/export_qgc.h"
#include "formats/json_util.h"
#include "formats/plan_json.h"
#include "formats/scene_json.h"
#include "render/export_ply.h"

namespace asip::cli {

void AddExport(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "export", "Write a plan or run as CSV, QGroundControl .plan, coverage mesh PLY or JSON");
  struct Args {
    std::string input, format, origin, scene, out, config;
    QgcExportOptions qgc;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("PLAN_OR_RUN", a->input, "Plan (asip-plan/1) or run (asip-run/1) file")
      ->required();
  cmd->add_option("--format", a->format,
                  "csv: one row per viewpoint / trajectory sample (t,x,y,z,yaw); qgc: "
                  "QGroundControl mission (.plan, needs --origin; a plan with sorties gives one "
                  "per sortie, NAME-sortie-K.plan for --out NAME.plan); ply: target cells coloured "
                  "seen / unseen plus the path (needs --scene); json: the plan or run itself")
      ->required()
      ->check(CLI::IsMember({"csv", "qgc", "ply", "json"}));
  cmd->add_option("--origin", a->origin,
                  "LAT,LON,ALT (deg, deg, m AMSL) of the local origin (x east, y north, z up); "
                  "csv then adds lat,lon,alt_rel,heading_deg columns");
  cmd->add_option("--scene", a->scene, "Scene file (asip-scene/1), for --format ply");
  cmd->add_option("--config", a->config, "ply: evaluation settings where the file has none");
  cmd->add_option("--hold", a->qgc.hold_s, "qgc: hold time at each viewpoint, s")
      ->capture_default_str();
  cmd->add_option("--acceptance-radius", a->qgc.acceptance_radius_m,
                  "qgc: waypoint acceptance radius, m")
      ->capture_default_str();
  cmd->add_option("--out", a->out, "Output file")->required();
  cmd->callback([a] {
    RequireNonNegative("--hold", a->qgc.hold_s);
    RequirePositive("--acceptance-radius", a->qgc.acceptance_radius_m);
    std::optional<GeoOrigin> origin;
    if (!a->origin.empty()) origin = ParseGeoOrigin(a->origin, "--origin");
    if (a->format == "qgc" && !origin) {
      throw InputError("--origin: required for --format qgc (LAT,LON,ALT of the local origin)");
    }
    if (a->format == "ply" && a->scene.empty()) {
      throw InputError("--scene: required for --format ply (the target surfaces come from it)");
    }
    const PlanOrRun input = LoadPlanOrRun(a->input);
    const Plan* plan = std::get_if<Plan>(&input);
    const Run* run = std::get_if<Run>(&input);
    if (a->format == "qgc" && plan && !plan->sorties.empty()) {
      // One mission per sortie, every text made before any file is written.
      const std::vector<std::string> missions = SortiesToQgc(*plan, *origin, a->qgc);
      for (size_t k = 0; k < missions.size(); ++k) {
        WriteFileAtomic(SortieFileName(a->out, static_cast<int>(k)), missions[k]);
      }
      std::cout << fmt::format("wrote {} ... {} ({} sorties)\n", SortieFileName(a->out, 0),
                               SortieFileName(a->out, static_cast<int>(missions.size()) - 1),
                               missions.size());
      return;
    }
    std::string text;
    if (a->format == "csv") {
      text = plan ? PlanToCsv(*plan, origin) : RunToCsv(*run, origin);
    } else if (a->format == "qgc") {
      text = plan ? PlanToQgc(*plan, *origin, a->qgc) : RunToQgc(*run, *origin, a->qgc);
    } else if (a->format == "ply") {
      const Scene scene = LoadScene(a->scene);
      const EvalOptions eval = EvalOptionsFromFile(plan ? plan->settings : run->settings,
                                                   LoadEvalConfig(a->config), a->input);
      text = ExportPly(scene, input, eval);
    } else {
      text = DumpPretty(plan ? PlanToJson(*plan) : RunToJson(*run));
    }
    WriteFileAtomic(a->out, text);
    std::cout << "wrote " << a->out << "\n";
  });
}

}  // namespace asip::cli
