// Coverage mesh export as ASCII PLY (see export_ply.h).
#include "render/export_ply.h"

#include <fmt/format.h>

#include <iterator>

namespace asip {

std::string CoveragePly(const CoverageMap& map, const std::vector<Vec3>& path,
                        const std::string& comment) {
  const TargetSurface& ts = map.surface;
  const size_t cells = ts.cell_count();
  const size_t edges = path.size() >= 2 ? path.size() - 1 : 0;
  fmt::memory_buffer b;
  auto out = std::back_inserter(b);
  fmt::format_to(out,
                 "ply\nformat ascii 1.0\ncomment asip coverage mesh: target cells green "
                 "(seen) / red (unseen), path as edges; metres, z up\n");
  if (!comment.empty()) fmt::format_to(out, "comment {}\n", comment);
  fmt::format_to(out,
                 "element vertex {}\nproperty float x\nproperty float y\nproperty float z\n"
                 "property uchar red\nproperty uchar green\nproperty uchar blue\n"
                 "element face {}\nproperty list uchar int vertex_indices\n"
                 "element edge {}\nproperty int vertex1\nproperty int vertex2\n"
                 "property uchar red\nproperty uchar green\nproperty uchar blue\nend_header\n",
                 4 * cells + path.size(), 2 * cells, edges);
  for (size_t c = 0; c < cells; ++c) {
    const CellColumn& col = ts.columns[ts.ColumnOf(c)];
    const Face& f = ts.faces[col.face];
    const Vec2 dir = (f.b - f.a).normalized();
    const Vec2 a = col.xy - 0.5 * col.width * dir, bb = col.xy + 0.5 * col.width * dir;
    const double z = ts.row_z[ts.RowOf(c)], h = 0.5 * ts.row_h[ts.RowOf(c)];
    const bool seen = c < map.seen.size() && map.seen[c];
    const int r = seen ? 26 : 215, g = seen ? 152 : 48, bl = seen ? 80 : 39;
    for (const auto& [p, zz] :
         {std::pair{a, z - h}, std::pair{bb, z - h}, std::pair{bb, z + h}, std::pair{a, z + h}}) {
      fmt::format_to(out, "{:.4f} {:.4f} {:.4f} {} {} {}\n", p.x(), p.y(), zz, r, g, bl);
    }
  }
  for (const Vec3& p : path) {
    fmt::format_to(out, "{:.4f} {:.4f} {:.4f} 31 78 156\n", p.x(), p.y(), p.z());
  }
  for (size_t c = 0; c < cells; ++c) {
    const size_t v = 4 * c;
    fmt::format_to(out, "3 {} {} {}\n3 {} {} {}\n", v, v + 1, v + 2, v, v + 2, v + 3);
  }
  const size_t base = 4 * cells;
  for (size_t i = 0; i < edges; ++i) {
    fmt::format_to(out, "{} {} 44 160 44\n", base + i, base + i + 1);
  }
  return fmt::to_string(b);
}

std::string ExportPly(const Scene& scene, const PlanOrRun& input, const EvalOptions& eval) {
  CoverageMap map;
  std::vector<Vec3> path;
  std::string comment;
  if (const Plan* plan = std::get_if<Plan>(&input)) {
    const PlanMetrics m = EvaluatePlan(scene, *plan, eval, &map);
    path = plan->path;
    if (path.empty()) {
      for (const Viewpoint& v : plan->viewpoints) path.push_back(v.p);
    }
    comment = fmt::format("plan coverage {:.4f} (reference map), {} viewpoints", m.coverage,
                          m.n_viewpoints);
  } else {
    const Run& run = std::get<Run>(input);
    const RunMetrics m = EvaluateRun(scene, run, eval, &map);
    for (const TrajectorySample& t : run.trajectory) path.push_back(t.p);
    comment = fmt::format("run coverage {:.4f} (true world), {:.1f} s", m.coverage, m.duration_s);
  }
  return CoveragePly(map, path, comment);
}

}  // namespace asip
