// Finished figures (see figure.h).
#include "io/figure.h"

#include <fmt/format.h>

#include <filesystem>

#include "io/json_util.h"

namespace asip {

std::string RenderFigureSvg(const Scene& scene, const PlanOrRun* input, const EvalOptions& eval,
                            const std::string& title) {
  RenderOptions ro;
  ro.title = title;
  RenderLayers layers;
  CoverageMap map;
  if (input == nullptr) {
    map = ComputeCoverage(scene, {}, false, eval);
    layers.coverage = &map;
    layers.targets_only = true;
    ro.notes.push_back(fmt::format("target area {:.1f} m^2", map.target_area_m2));
    ro.notes.push_back(fmt::format("{} walls, {} obstacles", scene.walls.size(),
                                   scene.obstacles.size()));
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
  return RenderSvg(scene, layers, ro);
}

void WriteFigure(const std::string& path, const Scene& scene, const PlanOrRun* input,
                 const EvalOptions& eval, const std::string& title) {
  const std::string ext = std::filesystem::path(path).extension().string();
  if (ext != ".svg") {
    throw InputError(fmt::format("{}: unsupported figure format '{}' (supported: .svg)", path,
                                 ext.empty() ? "(none)" : ext));
  }
  WriteFileAtomic(path, RenderFigureSvg(scene, input, eval, title));
}

}  // namespace asip
