// asip demo: the main job end to end on the bundled default scene (a config-5 benchmark
// scene with hidden obstacles), writing its files (figures and the 3D viewer included) to
// --out and printing a summary.
#include <fmt/format.h>

#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>

#include "commands.h"
#include "eval/evaluate.h"
#include "eval/run_metrics.h"
#include "formats/plan_json.h"
#include "formats/scene_json.h"
#include "global/planner.h"
#include "inspect/inspection.h"
#include "render/figure.h"
#include "render/viewer_assets.h"
#include "render/viewer_inspection.h"
#include "sim/mission.h"
#include "world/generator.h"

namespace asip::cli {

void AddDemo(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "demo", "Run the main job on the bundled default scene and write its files to --out");
  auto out = std::make_shared<std::string>("out/demo");
  cmd->add_option("--out", *out, "Output folder")->capture_default_str();
  cmd->callback([out] {
    const auto t0 = std::chrono::steady_clock::now();
    std::filesystem::create_directories(*out);
    GeneratorOptions g;  // the bundled default: config 5, seed 1, with hidden obstacles
    g.config = 5;
    g.seed = 1;
    g.obstacles = 5;
    g.defects = 10;  // cracks from their own random stream: walls and boxes are unchanged
    const Scene scene = GenerateScene(g);
    const std::string scene_path = *out + "/scene.json";
    SaveScene(scene, scene_path);
    const EvalOptions eval;
    const CoverageMap map = ComputeCoverage(scene, {}, false, eval);
    WriteFigure(*out + "/scene.svg", scene, nullptr, eval,
                "asip demo: default scene (config 5, seed 1)");
    // Global plan on the reference map (the hidden obstacles are not read).
    const Plan plan = PlanScene(scene, "asip", GlobalPlanOptions{});
    const std::string plan_path = *out + "/plan.json";
    SavePlan(plan, plan_path);
    const PlanOrRun drawn = plan;
    const std::string fig = *out + "/plan.svg";
    WriteFigure(fig, scene, &drawn, eval, "asip demo: global plan (asip method)");
    const PlanMetrics pm = EvaluatePlan(scene, plan, eval);
    // Closed-loop flight in the true world, hidden obstacles included.
    std::cerr << fmt::format(
        "asip demo: planned {} viewpoints; flying them in the simulator "
        "(about half a minute) ...\n",
        plan.viewpoints.size());
    SimResult sim = RunMission(scene, plan, SimOptions{});
    const RunMetrics rm = FillRunMetrics(scene, &sim);
    const std::string run_path = *out + "/run.json";
    SaveRun(sim.run, run_path);
    const PlanOrRun flown = sim.run;
    const std::string run_fig = *out + "/run.svg";
    WriteFigure(run_fig, scene, &flown, eval, "asip demo: flown trajectory (true world)");
    // The inspection product of the flight: defects and the report (no frame images).
    std::cerr << "asip demo: inspecting the flight's frames (about half a minute) ...\n";
    InspectOptions io;
    io.write_images = false;
    const std::string insp = *out + "/inspection";
    const InspectionResult ir = RunInspection(scene, sim.run, io, insp, {}, scene_path, run_path);
    const nlohmann::ordered_json score = ScoreToJson(ir.score, io.score);
    WriteInspectionViewer(scene, sim.run, ir, insp);  // "" without the viewer in the build
    // The 3D viewer, unless this build has none (-DASIP_BUILD_VIEWER=OFF).
    std::string view = "not in this build (ASIP_BUILD_VIEWER=OFF)";
    if (viewer_assets::Embedded()) {
      view = *out + "/view.html";
      WriteFigure(view, scene, &flown, eval, "asip demo: flown trajectory (true world)");
      view += " (open it in a browser)";
    }
    const double secs =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::cout << fmt::format(
        "asip demo\n"
        "  scene          {} (config 5, seed 1): {} components, {} hidden obstacles\n"
        "  targets        {} faces, {} cells of {:.2f} m, {:.1f} m^2\n"
        "  plan           {}: {} viewpoints in {} clusters, planned in {:.3f} s\n"
        "  coverage       {:.2f} % (reference map, recomputed by the evaluator)\n"
        "  length         {:.1f} m\n"
        "  mean |dyaw|    {:.3f} rad\n"
        "  flight         {}: coverage {:.2f} % (true world), {:.1f} m in {:.0f} s,\n"
        "                 {} collisions, min clearance {:.2f} m, {} viewpoints skipped\n"
        "  inspection     {}/report.html: {} frames, {} defects; precision {:.2f}, recall "
        "{:.2f} against the scene's {} cracks\n"
        "  figures        {}/scene.svg, {}, {}\n"
        "  3D viewer      {}\n"
        "  total time     {:.2f} s\n",
        scene_path, scene.walls.size(), scene.obstacles.size(), map.surface.faces.size(),
        map.surface.cell_count(), eval.cell_size_m, map.target_area_m2, plan_path, pm.n_viewpoints,
        plan.clusters.size(), plan.metrics["plan_time_s"].get<double>(), 100 * pm.coverage,
        pm.length_m, pm.mean_abs_dyaw_rad, run_path, 100 * rm.coverage, rm.length_m, rm.duration_s,
        rm.collisions, rm.min_clearance_m, rm.unreachable_viewpoints, insp, ir.captures.size(),
        ir.defects.size(), score["precision"].get<double>(),
        score["classes"][0]["recall"].get<double>(), scene.defects.size(), *out, fig, run_fig, view,
        secs);
  });
}

}  // namespace asip::cli
