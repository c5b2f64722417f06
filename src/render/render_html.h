// The self-contained 3D viewer: one HTML page (three.js and the data inlined, works offline)
// with the walls extruded to wall height, the target faces coloured by coverage, hidden
// obstacles, the path or flown trajectory, viewpoints with camera frustums, a legend, metrics.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "eval/evaluate.h"
#include "formats/plan_json.h"
#include "world/scene.h"

namespace asip {

struct HtmlViewerOptions {
  std::string title;                  ///< heading of the legend and title of the page
  double frustum_depth_m = 0.35;      ///< drawn depth of a viewpoint's camera frustum, m
  double face_offset_m = 0.02;        ///< coverage drawn this far in front of its face, m
  bool show_obstacles = true;         ///< draw the scene's hidden obstacles
  int max_trajectory_points = 20000;  ///< a longer trajectory is thinned evenly to this many
  /// Reference GSD of the GSD layer when the evaluation sets no limit (eval.gsd_max_mm = 0;
  /// the layer is then hidden at start), mm/px.
  double gsd_reference_mm = 2.0;
};

/// The data the page draws, as it is embedded (JSON, lengths in m rounded to 1 mm):
/// "input" ("scene", "plan" or "run"), "wall_height", "bounds" [x0, y0, x1, y1], "boundary"
/// and "solids" (counter-clockwise outlines), "obstacles" [[x0, y0, z0, x1, y1, z1]], "start",
/// "colours", "cell_quads" and "column_quads" (flat, 7 numbers per rectangle: a.x, a.y, b.x,
/// b.y, z0, z1, state as viewer_mesh.h), "path" and "trajectory" (flat x, y, z), "viewpoints"
/// (flat x, y, z, yaw, pitch), "camera", "frustum_depth_m", "metrics" (caption lines) and
/// "counts"; with a plan or run also "gsd_quads" (as cell_quads, the last number the GsdBand)
/// and "gsd" {"reference_mm", "shown", "colours", "labels"} (per band). `input` may be null
/// (scene only); coverage is evaluated as for the figures.
nlohmann::ordered_json ViewerData(const Scene& scene, const PlanOrRun* input,
                                  const EvalOptions& eval, const HtmlViewerOptions& options = {});

/// The whole page: the template of viewer/ with three.js, the viewer script and ViewerData
/// inlined. It loads nothing from elsewhere and sets window.ASIP_READY = true once drawn.
std::string RenderHtmlViewer(const Scene& scene, const PlanOrRun* input, const EvalOptions& eval,
                             const HtmlViewerOptions& options = {});

/// The page of RenderHtmlViewer around any viewer data (ViewerData with more layers added);
/// throws InputError when the build has no viewer.
std::string HtmlViewerPage(const nlohmann::ordered_json& data, const std::string& title);

/// JSON text safe inside an HTML <script> element: every '<' written as \u003c.
std::string JsonForScript(const nlohmann::ordered_json& j);

}  // namespace asip
