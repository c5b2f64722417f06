// Coverage as a coloured triangle mesh (ASCII PLY, for MeshLab / CloudCompare): every target
// cell a quad of two triangles, green seen / red unseen, and the flown path as PLY edges.
#pragma once

#include <string>
#include <vector>

#include "eval/evaluate.h"
#include "formats/plan_json.h"

namespace asip {

/// PLY text of the cells of `map` (4 vertices and 2 triangles each, per-vertex colour) and of
/// `path` as a polyline (its points as vertices, consecutive pairs as edge elements).
std::string CoveragePly(const CoverageMap& map, const std::vector<Vec3>& path,
                        const std::string& comment = "");

/// Evaluates the plan (reference map) or run (true world) on the scene and writes its
/// coverage mesh with the plan's path (viewpoints if it has none) or the run's trajectory.
std::string ExportPly(const Scene& scene, const PlanOrRun& input, const EvalOptions& eval);

}  // namespace asip
