// One call from a scene and an optional plan or run to a finished top-view figure: coverage
// is evaluated (reference map for a plan, true world for a run) and shown with the metrics.
#pragma once

#include <string>

#include "io/figure_layout.h"
#include "io/plan_json.h"

namespace asip {

/// SVG text of the figure. `input` may be null (scene only).
std::string RenderFigureSvg(const Scene& scene, const PlanOrRun* input, const EvalOptions& eval,
                            const std::string& title);

/// PNG bytes of the same figure (cairo).
std::string RenderFigurePng(const Scene& scene, const PlanOrRun* input, const EvalOptions& eval,
                            const std::string& title);

/// Writes the figure to path; the format follows the extension (.svg or .png, any case).
/// Throws InputError for an unsupported extension.
void WriteFigure(const std::string& path, const Scene& scene, const PlanOrRun* input,
                 const EvalOptions& eval, const std::string& title);

}  // namespace asip
