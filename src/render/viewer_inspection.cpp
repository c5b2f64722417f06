// The 3D viewer of an inspection (see viewer_inspection.h).
#include "render/viewer_inspection.h"

#include <cmath>
#include <filesystem>

#include "common/files.h"
#include "eval/evaluate.h"
#include "render/viewer_assets.h"

namespace asip {
namespace {

using Json = nlohmann::ordered_json;

double Mm(double v) { return std::round(v * 1000.0) / 1000.0; }

void AppendXyz(Json& a, const Vec3& p) {
  for (int k = 0; k < 3; ++k) a.push_back(Mm(p[k]));
}

}  // namespace

void AddInspectionLayers(const ColouredGeometry& mesh, const std::vector<Defect>& defects,
                         double wall_height, Json* data, double ceiling_margin_m) {
  Json& d = *data;
  Json positions = Json::array(), red = Json::array(), triangles = Json::array();
  for (size_t i = 0; i < mesh.points.size(); ++i) {
    AppendXyz(positions, mesh.points[i]);
    red.push_back(!mesh.rgb.empty() && mesh.rgb[i][1] < 100 ? 1 : 0);
  }
  const double ceiling = wall_height - ceiling_margin_m;
  size_t kept = 0;
  for (const auto& t : mesh.triangles) {
    if (mesh.points[t[0]].z() > ceiling && mesh.points[t[1]].z() > ceiling &&
        mesh.points[t[2]].z() > ceiling) {
      continue;
    }
    for (int v : t) triangles.push_back(v);
    ++kept;
  }
  if (kept > 0) {
    d["reconstruction"] = {{"positions", positions}, {"red", red}, {"triangles", triangles}};
  }
  Json list = Json::array();
  for (const Defect& x : defects) {
    Json pts = Json::array();
    for (const Vec3& p : x.points) AppendXyz(pts, p);
    list.push_back({{"id", x.id},
                    {"points", pts},
                    {"length_m", Mm(x.length_m)},
                    {"width_mm", std::round(x.width_mm * 100.0) / 100.0},
                    {"frames", x.frames},
                    {"confidence", std::round(x.confidence * 1000.0) / 1000.0}});
  }
  d["defects"] = list;
  d["counts"]["reconstruction_vertices"] = kept > 0 ? mesh.points.size() : 0;
  d["counts"]["reconstruction_triangles"] = kept;
  d["counts"]["defects"] = defects.size();
}

std::string RenderInspectionViewer(const Scene& scene, const Run& run, const InspectionResult& r,
                                   const HtmlViewerOptions& options) {
  const std::string title = options.title.empty() ? "asip: inspection" : options.title;
  HtmlViewerOptions o = options;
  o.title = title;
  const PlanOrRun input = run;
  Json data = ViewerData(scene, &input, EvalOptionsFromSettings(run.settings), o);
  AddInspectionLayers(r.reconstruction.viewer_mesh, r.defects, scene.wall_height, &data);
  return HtmlViewerPage(data, title);
}

std::string WriteInspectionViewer(const Scene& scene, const Run& run, const InspectionResult& r,
                                  const std::string& dir, const HtmlViewerOptions& options) {
  if (!viewer_assets::Embedded()) return "";
  const std::string path = (std::filesystem::path(dir) / "viewer.html").string();
  WriteFileAtomic(path, RenderInspectionViewer(scene, run, r, options));
  return path;
}

}  // namespace asip
