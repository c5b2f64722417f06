// One call from a scene and an optional plan or run to a finished figure (top view, or the 3D
// viewer): coverage is evaluated (reference map for a plan, true world for a run) and shown
// with the metrics.
#pragma once

#include <string>
#include <vector>

#include "formats/plan_json.h"
#include "render/figure_layout.h"

namespace asip {

/// What a figure shows of its input, evaluated once: the target cells and which were seen
/// (reference map for a plan, true world for a run, none for a scene alone) and the caption
/// lines with the metrics.
struct FigureCoverage {
  CoverageMap map;
  bool targets_only = false;       ///< no input: faces drawn as targets, not seen / unseen
  std::vector<std::string> notes;  ///< e.g. "coverage 99.12 % (reference map)"
  /// eval.gsd_max_mm: > 0 colours the faces by GSD band against it (RenderLayers) [mm/px]
  double gsd_reference_mm = 0.0;
};
FigureCoverage EvaluateForFigure(const Scene& scene, const PlanOrRun* input,
                                 const EvalOptions& eval);

/// SVG text of the figure. `input` may be null (scene only). With eval.gsd_max_mm > 0 the
/// coverage counts cells at that GSD and the faces are coloured by GSD band against it.
std::string RenderFigureSvg(const Scene& scene, const PlanOrRun* input, const EvalOptions& eval,
                            const std::string& title);

/// PNG bytes of the same figure (cairo).
std::string RenderFigurePng(const Scene& scene, const PlanOrRun* input, const EvalOptions& eval,
                            const std::string& title);

/// Writes the figure to path; the format follows the extension (any case): .svg, .png, or
/// .html for the self-contained 3D viewer (render_html.h). Throws InputError for another one.
void WriteFigure(const std::string& path, const Scene& scene, const PlanOrRun* input,
                 const EvalOptions& eval, const std::string& title);

}  // namespace asip
