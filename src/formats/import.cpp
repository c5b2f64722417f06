// Importer dispatch (see import.h).
#include "formats/import.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "common/error.h"

namespace asip {

ImportKind ImportKindOf(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext == ".yaml" || ext == ".yml") return ImportKind::kRosMap;
  if (ext == ".dxf") return ImportKind::kDxf;
  throw InputError(fmt::format("{}: unknown input type '{}' (expected .yaml ROS map or .dxf)", path,
                               ext.empty() ? "(none)" : ext));
}

Scene ImportScene(const std::string& path, const ImportOptions& options, ImportReport* report) {
  ImportReport r;
  r.kind = ImportKindOf(path);
  Scene scene;
  if (r.kind == ImportKind::kRosMap) {
    RosMapImportOptions o = options.ros_map;
    o.wall_height = options.wall_height;
    o.start_xy = options.start_xy;
    o.start_z = options.start_z;
    scene = ImportRosMap(path, o, &r.ros_map);
  } else {
    DxfImportOptions o = options.dxf;
    o.wall_height = options.wall_height;
    o.start.reset();
    if (options.start_xy) {
      // The take-off height the ROS map import uses too.
      const double z = options.start_z.value_or(std::min(1.0, 0.5 * options.wall_height));
      o.start = Vec3(options.start_xy->x(), options.start_xy->y(), z);
    }
    scene = ImportDxf(path, o, &r.dxf);
  }
  if (report) *report = r;
  return scene;
}

}  // namespace asip
