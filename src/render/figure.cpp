// Finished figures (see figure.h).
#include "render/figure.h"

#include <fmt/format.h>

#include <filesystem>

#include "common/error.h"
#include "common/files.h"
#include "render/render_html.h"
#include "render/render_png.h"
#include "render/render_svg.h"

namespace asip {

namespace {

// ", <= G mm/px" when the coverage counts a GSD limit.
std::string GsdNote(const EvalOptions& eval) {
  return eval.gsd_max_mm > 0 ? fmt::format(", <= {:g} mm/px", eval.gsd_max_mm) : "";
}

}  // namespace

FigureCoverage EvaluateForFigure(const Scene& scene, const PlanOrRun* input,
                                 const EvalOptions& eval) {
  FigureCoverage fc;
  CoverageMap& map = fc.map;
  std::vector<std::string>& notes = fc.notes;
  if (input == nullptr) {
    map = ComputeCoverage(scene, {}, false, eval);
    fc.targets_only = true;
    notes.push_back(fmt::format("target area {:.1f} m^2", map.target_area_m2));
    notes.push_back(
        fmt::format("{} walls, {} obstacles", scene.walls.size(), scene.obstacles.size()));
  } else if (const Plan* plan = std::get_if<Plan>(input)) {
    const PlanMetrics m = EvaluatePlan(scene, *plan, eval, &map);
    notes.push_back(
        fmt::format("coverage {:.2f} % (reference map{})", 100 * m.coverage, GsdNote(eval)));
    notes.push_back(fmt::format("length {:.1f} m", m.length_m));
    notes.push_back(fmt::format("mean |dyaw| {:.3f} rad", m.mean_abs_dyaw_rad));
    notes.push_back(fmt::format("{} viewpoints", m.n_viewpoints));
  } else {
    const Run& run = std::get<Run>(*input);
    const RunMetrics m = EvaluateRun(scene, run, eval, &map);
    notes.push_back(
        fmt::format("coverage {:.2f} % (true world{})", 100 * m.coverage, GsdNote(eval)));
    notes.push_back(fmt::format("length {:.1f} m, {:.0f} s", m.length_m, m.duration_s));
    notes.push_back(fmt::format("min clearance {:.2f} m", m.min_clearance_m));
    notes.push_back(fmt::format("collisions {}", m.collisions));
  }
  if (input != nullptr && eval.gsd_max_mm > 0) {
    fc.gsd_reference_mm = eval.gsd_max_mm;
    GsdSummary g = SummariseGsd(map.surface, map.gsd_mm, map.incidence_deg, eval.gsd_max_mm);
    notes.push_back(
        fmt::format("GSD median {:.2f}, 95th percentile {:.2f} mm/px", g.median_mm, g.p95_mm));
  }
  return fc;
}

namespace {

// The layers and caption of the top-view figure; `fc` and `input` must outlive them.
struct Prepared {
  RenderOptions ro;
  RenderLayers layers;
};

Prepared Prepare(const FigureCoverage& fc, const PlanOrRun* input, const std::string& title) {
  Prepared p;
  p.ro.title = title;
  p.ro.notes = fc.notes;
  p.layers.coverage = &fc.map;
  p.layers.targets_only = fc.targets_only;
  p.layers.gsd_reference_mm = fc.gsd_reference_mm;
  if (input == nullptr) return p;
  if (const Plan* plan = std::get_if<Plan>(input)) {
    p.layers.plan = plan;
  } else {
    const Run& run = std::get<Run>(*input);
    p.layers.trajectory = &run.trajectory;
    if (run.plan) p.layers.plan = &*run.plan;
  }
  return p;
}

}  // namespace

std::string RenderFigureSvg(const Scene& scene, const PlanOrRun* input, const EvalOptions& eval,
                            const std::string& title) {
  const FigureCoverage fc = EvaluateForFigure(scene, input, eval);
  const Prepared p = Prepare(fc, input, title);
  return RenderSvg(scene, p.layers, p.ro);
}

std::string RenderFigurePng(const Scene& scene, const PlanOrRun* input, const EvalOptions& eval,
                            const std::string& title) {
  const FigureCoverage fc = EvaluateForFigure(scene, input, eval);
  const Prepared p = Prepare(fc, input, title);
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
  } else if (ext == ".html") {
    HtmlViewerOptions o;
    o.title = title;
    WriteFileAtomic(path, RenderHtmlViewer(scene, input, eval, o));
  } else {
    throw InputError(
        fmt::format("{}: unsupported figure format '{}' (supported: .svg, .png, .html)", path,
                    ext.empty() ? "(none)" : ext));
  }
}

}  // namespace asip
