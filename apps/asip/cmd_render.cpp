// asip render: a top-view figure of a scene, or the self-contained 3D viewer (.html),
// optionally with a plan or run on it.
#include <filesystem>
#include <iostream>
#include <memory>

#include "commands.h"
#include "eval/metrics_report.h"
#include "formats/scene_json.h"
#include "render/figure.h"

namespace asip::cli {

void AddRender(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "render", "Draw a scene, with a plan or run on it: SVG or PNG top view, or HTML 3D viewer");
  struct Args {
    std::string scene, input, out, title;
    double gsd_mm = 0.0;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("SCENE", a->scene, "Scene file (asip-scene/1)")->required();
  cmd->add_option("PLAN_OR_RUN", a->input, "Plan or run file to draw on the scene");
  cmd->add_option("--out", a->out,
                  "Output: .svg (vector) or .png (cairo raster) top view, or .html (self-contained "
                  "3D viewer)")
      ->required();
  cmd->add_option("--title", a->title, "Caption (default: the input file names)");
  cmd->add_option("--gsd-mm", a->gsd_mm,
                  "Colour the target faces by the GSD of their best view against this, mm/px, "
                  "and count coverage at it (0: by coverage)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1000.0));
  cmd->callback([a] {
    const Scene scene = LoadScene(a->scene);
    std::string title = a->title;
    if (title.empty()) {
      title = std::filesystem::path(a->scene).filename().string();
      if (!a->input.empty()) title += " + " + std::filesystem::path(a->input).filename().string();
    }
    if (a->input.empty()) {
      WriteFigure(a->out, scene, nullptr, {}, title);
    } else {
      const PlanOrRun input = LoadPlanOrRun(a->input);
      const auto& settings = std::holds_alternative<Plan>(input) ? std::get<Plan>(input).settings
                                                                 : std::get<Run>(input).settings;
      EvalOptions eval = EvalOptionsFromFile(settings, {}, a->input);
      eval.gsd_max_mm = a->gsd_mm;
      WriteFigure(a->out, scene, &input, eval, title);
    }
    std::cout << "wrote " << a->out << "\n";
  });
}

}  // namespace asip::cli
