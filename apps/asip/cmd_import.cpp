// asip import: a ROS map_server map (map.yaml + PGM/PNG) or a DXF floor plan as a scene.
#include <fmt/format.h>

#include <iostream>
#include <memory>
#include <sstream>

#include "commands.h"
#include "flag_checks.h"
#include "formats/import.h"
#include "formats/json_util.h"
#include "formats/scene_json.h"

namespace asip::cli {
namespace {

// "X,Y" or "X,Y,Z" in metres.
std::vector<double> ParseNumbers(const std::string& text, const char* flag) {
  std::vector<double> v;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    try {
      size_t used = 0;
      v.push_back(std::stod(item, &used));
      if (used != item.size() || !std::isfinite(v.back())) throw std::invalid_argument(item);
    } catch (const std::exception&) {
      throw InputError(fmt::format("{}: '{}' is not a number", flag, item));
    }
  }
  if (v.size() < 2 || v.size() > 3) {
    throw InputError(fmt::format("{}: expected X,Y or X,Y,Z in metres, got '{}'", flag, text));
  }
  return v;
}

std::vector<std::string> SplitList(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    if (!item.empty()) out.push_back(item);
  }
  return out;
}

}  // namespace

void AddImport(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "import", "Make a scene from a ROS map_server map (map.yaml + PGM/PNG) or a DXF plan");
  struct Args {
    std::string file, out, start, layers;
    ImportOptions o;
  };
  auto a = std::make_shared<Args>();
  ImportOptions& o = a->o;
  cmd->add_option("FILE", a->file, "map.yaml (ROS map_server) or plan.dxf (ASCII DXF)")->required();
  cmd->add_option("--out", a->out, "Output scene (asip-scene/1)")->required();
  cmd->add_option("--wall-height", o.wall_height, "Height walls are extruded to, m")
      ->capture_default_str();
  cmd->add_option("--start", a->start,
                  "Take-off X,Y[,Z] in the map frame, m; for a ROS map it also picks the free "
                  "region (default: the largest)");
  cmd->add_option("--simplify", o.ros_map.simplify_tolerance_m,
                  "ROS map: largest deviation of a simplified outline from the pixel contour, m")
      ->capture_default_str();
  cmd->add_option("--min-area", o.ros_map.min_blob_area_m2,
                  "ROS map: solid specks smaller than this are noise and dropped, m^2")
      ->capture_default_str();
  cmd->add_option("--min-passage", o.ros_map.min_passage_m,
                  "ROS map: free passages narrower than this become solid, m")
      ->capture_default_str();
  cmd->add_option("--layers", a->layers, "DXF: only these layers, comma-separated");
  cmd->add_option("--units", o.dxf.units, "DXF: drawing units m|mm|cm|in|ft (default: $INSUNITS)");
  cmd->add_option("--join", o.dxf.join_tolerance_m,
                  "DXF: end points closer than this are joined, m")
      ->capture_default_str();
  cmd->add_option("--thickness", o.dxf.wall_thickness, "DXF: thickness of open walls, m")
      ->capture_default_str();
  cmd->callback([a] {
    ImportOptions& o = a->o;
    RequirePositive("--wall-height", o.wall_height);
    RequireNonNegative("--simplify", o.ros_map.simplify_tolerance_m);
    RequireNonNegative("--min-area", o.ros_map.min_blob_area_m2);
    RequireNonNegative("--min-passage", o.ros_map.min_passage_m);
    RequireNonNegative("--join", o.dxf.join_tolerance_m);
    RequireNonNegative("--thickness", o.dxf.wall_thickness);
    if (!a->start.empty()) {
      const std::vector<double> start = ParseNumbers(a->start, "--start");
      o.start_xy = Vec2(start[0], start[1]);
      if (start.size() == 3) o.start_z = start[2];
    }
    o.dxf.layers = SplitList(a->layers);
    ImportReport report;
    const Scene scene = NameFlags({"units"}, [&] { return ImportScene(a->file, o, &report); });
    if (report.kind == ImportKind::kRosMap) {
      const RosMapImportReport& r = report.ros_map;
      std::cout << fmt::format(
          "{}: {} x {} px, free region {} px, {} footprints ({} specks dropped as noise{})\n",
          a->file, r.width_px, r.height_px, r.free_pixels, r.footprints, r.dropped_specks,
          r.dropped_holes ? fmt::format(", {} outlines left out", r.dropped_holes) : "");
    } else {
      const DxfImportReport& r = report.dxf;
      std::cout << fmt::format(
          "{}: units {} m ({}), {} entities, {} footprints, {} open walls; dropped: {} "
          "outside the boundary, {} crossing themselves, {} not drawable; {} ignored\n",
          a->file, r.unit_m, o.dxf.units.empty() ? r.unit_source : "--units " + o.dxf.units,
          r.entities, r.footprints, r.open_walls, r.outside, r.self_crossing, r.skipped, r.ignored);
    }
    SaveScene(scene, a->out);
    std::cout << "wrote " << a->out << "\n";
  });
}

}  // namespace asip::cli
