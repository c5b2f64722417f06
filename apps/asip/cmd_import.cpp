// asip import: a ROS map_server map (map.yaml + PGM/PNG) or a DXF floor plan as a scene.
#include <fmt/format.h>

#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>

#include "commands.h"
#include "flag_checks.h"
#include "formats/dxf_import.h"
#include "formats/json_util.h"
#include "formats/ros_map.h"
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
    std::string file, out, start, layers, units;
    double wall_height = 3.0, simplify_m = 0.05, min_area_m2 = 0.005, min_passage_m = 0.6;
    double join_m = 0.01, thickness = 0.2;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("FILE", a->file, "map.yaml (ROS map_server) or plan.dxf (ASCII DXF)")->required();
  cmd->add_option("--out", a->out, "Output scene (asip-scene/1)")->required();
  cmd->add_option("--wall-height", a->wall_height, "Height walls are extruded to, m")
      ->capture_default_str();
  cmd->add_option("--start", a->start,
                  "Take-off X,Y[,Z] in the map frame, m; for a ROS map it also picks the free "
                  "region (default: the largest)");
  cmd->add_option("--simplify", a->simplify_m,
                  "ROS map: largest deviation of a simplified outline from the pixel contour, m")
      ->capture_default_str();
  cmd->add_option("--min-area", a->min_area_m2,
                  "ROS map: solid specks smaller than this are noise and dropped, m^2")
      ->capture_default_str();
  cmd->add_option("--min-passage", a->min_passage_m,
                  "ROS map: free passages narrower than this become solid, m")
      ->capture_default_str();
  cmd->add_option("--layers", a->layers, "DXF: only these layers, comma-separated");
  cmd->add_option("--units", a->units, "DXF: drawing units m|mm|cm|in|ft (default: $INSUNITS)");
  cmd->add_option("--join", a->join_m, "DXF: end points closer than this are joined, m")
      ->capture_default_str();
  cmd->add_option("--thickness", a->thickness, "DXF: thickness of open walls, m")
      ->capture_default_str();
  cmd->callback([a] {
    RequirePositive("--wall-height", a->wall_height);
    RequireNonNegative("--simplify", a->simplify_m);
    RequireNonNegative("--min-area", a->min_area_m2);
    RequireNonNegative("--min-passage", a->min_passage_m);
    RequireNonNegative("--join", a->join_m);
    RequireNonNegative("--thickness", a->thickness);
    std::optional<std::vector<double>> start;
    if (!a->start.empty()) start = ParseNumbers(a->start, "--start");
    const std::string ext = [&] {
      std::string e = std::filesystem::path(a->file).extension().string();
      for (char& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
      return e;
    }();
    Scene scene;
    if (ext == ".yaml" || ext == ".yml") {
      RosMapImportOptions o;
      o.wall_height = a->wall_height;
      o.simplify_tolerance_m = a->simplify_m;
      o.min_blob_area_m2 = a->min_area_m2;
      o.min_passage_m = a->min_passage_m;
      if (start) o.start_xy = Vec2((*start)[0], (*start)[1]);
      if (start && start->size() == 3) o.start_z = (*start)[2];
      RosMapImportReport r;
      scene = ImportRosMap(a->file, o, &r);
      std::cout << fmt::format(
          "{}: {} x {} px, free region {} px, {} footprints ({} specks dropped as noise{})\n",
          a->file, r.width_px, r.height_px, r.free_pixels, r.footprints, r.dropped_specks,
          r.dropped_holes ? fmt::format(", {} outlines left out", r.dropped_holes) : "");
    } else if (ext == ".dxf") {
      DxfImportOptions o;
      o.layers = SplitList(a->layers);
      o.units = a->units;
      o.wall_height = a->wall_height;
      o.join_tolerance_m = a->join_m;
      o.wall_thickness = a->thickness;
      if (start) {
        o.start = Vec3((*start)[0], (*start)[1],
                       start->size() == 3 ? (*start)[2] : std::min(1.0, 0.5 * a->wall_height));
      }
      DxfImportReport r;
      scene = ImportDxf(a->file, o, &r);
      std::cout << fmt::format(
          "{}: units {} m ({}), {} entities, {} footprints, {} open walls; dropped: {} "
          "outside the boundary, {} crossing themselves, {} not drawable; {} ignored\n",
          a->file, r.unit_m, r.unit_source, r.entities, r.footprints, r.open_walls, r.outside,
          r.self_crossing, r.skipped, r.ignored);
    } else {
      throw InputError(fmt::format("{}: unknown input type '{}' (expected .yaml ROS map or .dxf)",
                                   a->file, ext.empty() ? "(none)" : ext));
    }
    SaveScene(scene, a->out);
    std::cout << "wrote " << a->out << "\n";
  });
}

}  // namespace asip::cli
