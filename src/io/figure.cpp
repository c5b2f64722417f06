// Finished figures (see figure.h).
#include "io/figure.h"

#include <fmt/format.h>

#include <filesystem>

#include "io/json_util.h"
#include "io/render_png.h"
#include "io/render_svg.h"

namespace asip {

namespace {

// Coverage evaluated once, then the layers and caption of the figure; `map` must outlive them.
struct Prepared {
  RenderOptions ro;
  RenderLayers layers;
};

Prepared Prepare(const Scene& scene, const PlanOrRun* input, const EvalOptions& eval,
                 const std::string& title, CoverageMap& map) {
  Prepared p;
  RenderOptions& ro = p.ro;
  RenderLayers& layers = p.layers;
  ro.title = title;
  if (input == nullptr) {
    map = ComputeCoverage(scene, {}, false, eval);
    layers.coverage = &map;
    layers.targets_only = true;
    ro.notes.push_back(fmt::format("target area {:.1f} m^2", map.target_area_m2));
    ro.notes.push_back(
        fmt::format("{} walls, {} obstacles", scene.walls.size(), scene.obstacles.size()));
  } else if (const Plan* plan = std::get_if<Plan>(input)) {
    const PlanMetrics m = EvaluatePlan(scene, *plan, eval, &map);
    layers.coverage = &map;
    layers.plan = plan;
    ro.notes.push_back(fmt::format("coverage {:.2f} % (reference map)", 100 * m.coverage));
    ro.notes.push_back(fmt::format("length {:.1f} m", m.length_m));
    ro.notes.push_back(fmt::format("mean |dyaw| {:.3f} rad", m.mean_abs_dyaw_rad));
    ro.notes.push_back(fmt::format("{} viewpoints", m.n_viewpoints));
  } else {
    const Run& run = std::get<Run>(*input);
    const RunMetrics m = EvaluateRun(scene, run, eval, &map);
    layers.coverage = &map;
    layers.trajectory = &run.trajectory;
    if (run.plan) layers.plan = &*run.plan;
    ro.notes.push_back(fmt::format("coverage {:.2f} % (true world)", 100 * m.coverage));
    ro.notes.push_back(fmt::format("length {:.1f} m, {:.0f} s", m.length_m, m.duration_s));
    ro.notes.push_back(fmt::format("min clearance {:.2f} m", m.min_clearance_m));
    ro.notes.push_back(fmt::format("collisions {}", m.collisions));
  }
  return p;
}

}  // namespace

std::string RenderFigureSvg(const Scene& scene, const PlanOrRun* input, const EvalOptions& eval,
                            const std::string& title) {
  CoverageMap map;
  const Prepared p = Prepare(scene, input, eval, title, map);
  return RenderSvg(scene, p.layers, p.ro);
}

std::string RenderFigurePng(const Scene& scene, const PlanOrRun* input, const EvalOptions& eval,
                            const std::string& title) {
  CoverageMap map;
  const Prepared p = Prepare(scene, input, eval, title, map);
  return RenderPng(scene, p.layers, p.ro);
}

void WriteFigure(const std::string& path, const Scene& scene, const PlanOrRun* input,
                 const EvalOptions& eval, const std::string& title) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& ch : ext) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  if (ext == ".svg") {
    WriteFileAtomic(path, RenderFigureSvg(scene, input, eval, title));
  } else if (ext == ".png") {
    WriteFileAtomic(path, RenderFigurePng(scene, input, eval, title));
  } else {
    throw InputError(fmt::format("{}: unsupported figure format '{}' (supported: .svg, .png)", path,
                                 ext.empty() ? "(none)" : ext));
  }
}

}  // namespace asip
