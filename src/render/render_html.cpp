// The 3D viewer page (see render_html.h).
#include "render/render_html.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "common/error.h"
#include "common/markup.h"
#include "render/figure.h"
#include "render/figure_layout.h"
#include "render/viewer_assets.h"
#include "render/viewer_mesh.h"
#include "world/solids.h"

namespace asip {
namespace {

using Json = nlohmann::ordered_json;

// Metres rounded to 1 mm (short JSON numbers), radians to 1e-4.
double Mm(double v) { return std::round(v * 1000.0) / 1000.0; }
double Rad(double v) { return std::round(v * 10000.0) / 10000.0; }

Json Points(const Polyline2& pts) {
  Json a = Json::array();
  for (const Vec2& p : pts) a.push_back({Mm(p.x()), Mm(p.y())});
  return a;
}

// Flat, 7 numbers per rectangle; the last is the state, or the band when `bands`.
Json Quads(const std::vector<WallQuad>& quads, bool bands = false) {
  Json a = Json::array();
  for (const WallQuad& q : quads) {
    for (double v : {q.a.x(), q.a.y(), q.b.x(), q.b.y(), q.z0, q.z1}) a.push_back(Mm(v));
    a.push_back(bands ? q.band : static_cast<int>(q.state));
  }
  return a;
}

// The GSD layer: bands of the cells against the reference, their colours and labels.
void AddGsdLayer(const CoverageMap& map, double reference_mm, bool shown, const WallQuadOptions& qo,
                 Json& d) {
  const std::vector<WallQuad> quads = GsdQuads(map, reference_mm, qo);
  d["gsd_quads"] = Quads(quads, true);
  Json colours = Json::array();
  for (const char* c : figure_colours::kGsdBands) colours.push_back(c);
  d["gsd"] = {{"reference_mm", reference_mm},
              {"shown", shown},
              {"colours", colours},
              {"labels", GsdBandLabels(reference_mm)}};
  d["counts"]["gsd_quads"] = quads.size();
}

void AppendXyz(Json& a, const Vec3& p) {
  a.push_back(Mm(p.x()));
  a.push_back(Mm(p.y()));
  a.push_back(Mm(p.z()));
}

Json Colours() {
  using namespace figure_colours;
  return {{"seen", kSeen},
          {"over_half", kOverHalf},
          {"under_half", kUnderHalf},
          {"unseen", kUnseen},
          {"target", kTarget},
          {"wall", kWall},
          {"obstacle", kObstacle},
          {"obstacle_edge", kObstacleEdge},
          {"viewpoint", kViewpoint},
          {"trajectory", kTrajectory},
          {"planned_flown", kPlannedFlown}};
}

// Scene layers of the viewer data: wall height, bounds, boundary, solids, obstacles (none
// when hidden), start and the colour table.
void AddScene(const Scene& scene, const Solids& solids, bool show_obstacles, Json& d) {
  d["wall_height"] = scene.wall_height;
  const auto [lo, hi] = Bounds(solids.boundary());
  d["bounds"] = {Mm(lo.x()), Mm(lo.y()), Mm(hi.x()), Mm(hi.y())};
  d["boundary"] = Points(solids.boundary());
  Json outlines = Json::array();
  for (const SolidOutline& o : solids.outlines()) outlines.push_back(Points(o.polygon));
  d["solids"] = outlines;
  Json boxes = Json::array();
  if (show_obstacles) {
    for (const Box& b : scene.obstacles) {
      boxes.push_back({Mm(b.min.x()), Mm(b.min.y()), Mm(b.min.z()), Mm(b.max.x()), Mm(b.max.y()),
                       Mm(b.max.z())});
    }
  }
  d["obstacles"] = boxes;
  const Vec3 start = StartOf(scene);
  d["start"] = {Mm(start.x()), Mm(start.y()), Mm(start.z())};
  d["colours"] = Colours();
}

// Flat coordinate arrays of the flight layers, rounded to 1 mm.
struct FlightArrays {
  Json path = Json::array();  ///< planned path (the viewpoints when it has none): x, y, z
  Json traj = Json::array();  ///< flown trajectory, evenly thinned: x, y, z
  Json vps = Json::array();   ///< viewpoints: x, y, z, yaw, pitch
  size_t traj_points = 0;     ///< points in traj
};

// The planned path and viewpoints of `plan` and the trajectory of `run` (either may be null),
// the trajectory thinned evenly to at most max_points, first and last kept.
FlightArrays FlightOf(const Plan* plan, const Run* run, int max_points) {
  FlightArrays f;
  if (plan != nullptr) {
    if (!plan->path.empty()) {
      for (const Vec3& p : plan->path) AppendXyz(f.path, p);
    } else {
      for (const Viewpoint& v : plan->viewpoints) AppendXyz(f.path, v.p);
    }
    for (const Viewpoint& v : plan->viewpoints) {
      AppendXyz(f.vps, v.p);
      f.vps.push_back(Rad(v.yaw));
      f.vps.push_back(Rad(v.pitch));
    }
  }
  if (run != nullptr && !run->trajectory.empty()) {
    const size_t n = run->trajectory.size();
    const size_t keep = std::clamp<size_t>(max_points, 2, n);
    for (size_t k = 0; k < keep; ++k) {
      const size_t i = keep == 1 ? 0 : k * (n - 1) / (keep - 1);
      AppendXyz(f.traj, run->trajectory[i].p);
    }
    f.traj_points = keep;
  }
  return f;
}

}  // namespace

std::string JsonForScript(const nlohmann::ordered_json& j) {
  const std::string text = j.dump();
  std::string out;
  out.reserve(text.size() + text.size() / 64);
  for (char c : text) {
    if (c == '<') {
      out += "\\u003c";
    } else {
      out += c;
    }
  }
  return out;
}

nlohmann::ordered_json ViewerData(const Scene& scene, const PlanOrRun* input,
                                  const EvalOptions& eval, const HtmlViewerOptions& options) {
  const FigureCoverage fc = EvaluateForFigure(scene, input, eval);
  const Plan* plan = nullptr;
  const Run* run = nullptr;
  if (input != nullptr) {
    plan = std::get_if<Plan>(input);
    run = std::get_if<Run>(input);
    if (run != nullptr && run->plan) plan = &*run->plan;
  }
  const Solids solids(scene);
  Json d;
  d["format"] = "asip-viewer/1";
  d["title"] = options.title;
  d["input"] = run != nullptr ? "run" : plan != nullptr ? "plan" : "scene";
  d["three"] = std::string(viewer_assets::ThreeVersion());
  AddScene(scene, solids, options.show_obstacles, d);
  WallQuadOptions qo;
  qo.offset_m = options.face_offset_m;
  qo.targets_only = fc.targets_only;
  const std::vector<WallQuad> cells = CellQuads(fc.map, qo);
  const std::vector<WallQuad> columns = ColumnQuads(fc.map, qo);
  d["cell_quads"] = Quads(cells);
  d["column_quads"] = Quads(columns);
  const FlightArrays flight = FlightOf(plan, run, options.max_trajectory_points);
  d["path"] = flight.path;
  d["trajectory"] = flight.traj;
  d["viewpoints"] = flight.vps;
  d["camera"] = {{"hfov_deg", eval.camera.hfov_deg}, {"vfov_deg", eval.camera.vfov_deg}};
  d["frustum_depth_m"] = options.frustum_depth_m;
  d["metrics"] = fc.notes;
  d["counts"] = {{"target_faces", fc.map.surface.faces.size()},
                 {"target_cells", fc.map.surface.cell_count()},
                 {"cell_quads", cells.size()},
                 {"column_quads", columns.size()},
                 {"solids", solids.outlines().size()},
                 {"obstacles", d.at("obstacles").size()},
                 {"path_points", flight.path.size() / 3},
                 {"trajectory_points", flight.traj_points},
                 {"viewpoints", flight.vps.size() / 5}};
  if (!fc.targets_only) {
    const bool shown = fc.gsd_reference_mm > 0;
    AddGsdLayer(fc.map, shown ? fc.gsd_reference_mm : options.gsd_reference_mm, shown, qo, d);
  }
  return d;
}

std::string RenderHtmlViewer(const Scene& scene, const PlanOrRun* input, const EvalOptions& eval,
                             const HtmlViewerOptions& options) {
  const std::string title = options.title.empty() ? "asip: 3D view" : options.title;
  HtmlViewerOptions o = options;
  o.title = title;
  return HtmlViewerPage(ViewerData(scene, input, eval, o), title);
}

std::string HtmlViewerPage(const nlohmann::ordered_json& data, const std::string& title) {
  if (!viewer_assets::Embedded()) {
    throw InputError(
        "this asip is built without the 3D viewer (ASIP_BUILD_VIEWER=OFF): render .svg or .png");
  }
  Json modules = Json::object();
  for (const viewer_assets::Module& m : viewer_assets::Modules()) {
    modules[std::string(m.specifier)] = std::string(m.text);
  }
  // The template's placeholders, filled in one pass (no inserted text is searched again).
  const std::pair<std::string, std::string> fills[] = {
      {"@ASIP_TITLE@", EscapeMarkup(title)},
      {"@ASIP_MODULES@", JsonForScript(modules)},
      {"@ASIP_DATA@", JsonForScript(data)},
      {"@ASIP_SCRIPT@", std::string(viewer_assets::ViewerScript())},
  };
  const std::string_view page = viewer_assets::PageTemplate();
  std::string out;
  out.reserve(page.size() + fills[1].second.size() + fills[2].second.size() +
              fills[3].second.size() + 256);
  size_t at = 0;
  int filled[std::size(fills)] = {};
  while (at < page.size()) {
    size_t next = page.size();
    int which = -1;
    for (size_t k = 0; k < std::size(fills); ++k) {
      const size_t p = page.find(fills[k].first, at);
      if (p < next) {
        next = p;
        which = static_cast<int>(k);
      }
    }
    out.append(page.substr(at, next - at));
    if (which < 0) break;
    out += fills[which].second;
    at = next + fills[which].first.size();
    ++filled[which];
  }
  for (size_t k = 0; k < std::size(fills); ++k) {
    if (filled[k] == 0) throw std::logic_error("viewer.html: no placeholder " + fills[k].first);
  }
  return out;
}

}  // namespace asip
