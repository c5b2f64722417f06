// The 3D viewer of an inspection (DIR/viewer.html of `asip inspect`): the run in its scene as
// `asip render --out .html` draws it, with two more layers: the reconstruction (the decimated
// Poisson mesh, grey, red on the defects, its ceiling left out so that the room is seen from
// above) and the fused defects (polylines; a click shows a defect's id, length, width, frames
// and confidence).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "inspect/inspection.h"
#include "render/render_html.h"

namespace asip {

/// The viewer data's extra keys: "reconstruction" {"positions" (flat x, y, z, m to 1 mm),
/// "red" (flat 0 / 1 per vertex), "triangles" (flat vertex indices)} when the mesh has
/// triangles, and "defects" [{"id", "points" (flat x, y, z), "length_m", "width_mm", "frames",
/// "confidence"}]; with their counts (reconstruction_vertices, reconstruction_triangles,
/// defects) in data["counts"]. Triangles with every vertex within ceiling_margin_m of
/// wall_height are left out.
void AddInspectionLayers(const ColouredGeometry& mesh, const std::vector<Defect>& defects,
                         double wall_height, nlohmann::ordered_json* data,
                         double ceiling_margin_m = 0.1);

/// The whole page for a run's inspection (throws InputError when the build has no viewer).
std::string RenderInspectionViewer(const Scene& scene, const Run& run, const InspectionResult& r,
                                   const HtmlViewerOptions& options = {});

/// Writes DIR/viewer.html (atomically) and returns its path; "" when the build has no viewer.
std::string WriteInspectionViewer(const Scene& scene, const Run& run, const InspectionResult& r,
                                  const std::string& dir, const HtmlViewerOptions& options = {});

}  // namespace asip
