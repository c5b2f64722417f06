// One entry point for the scene importers: a ROS map_server map (map.yaml + PGM/PNG) or a DXF
// floor plan, chosen by the file's extension, with the options both importers share.
#pragma once

#include <optional>
#include <string>

#include "formats/dxf_import.h"
#include "formats/ros_map.h"

namespace asip {

enum class ImportKind {
  kRosMap,  ///< .yaml / .yml: ROS map_server map
  kDxf,     ///< .dxf: ASCII DXF floor plan
};

struct ImportOptions {
  /// m, height every wall is extruded to (the importers' own default).
  double wall_height = RosMapImportOptions{}.wall_height;
  /// m, take-off position in the map frame; for a ROS map it also picks the free region
  /// (none: the largest region's deepest point, or the DXF scene's default start).
  std::optional<Vec2> start_xy;
  /// m, take-off height (none: min(1, wall_height / 2)); a DXF plan uses it with start_xy only.
  std::optional<double> start_z;
  RosMapImportOptions ros_map;  ///< ROS map settings; wall_height and start_* are taken from above
  DxfImportOptions dxf;         ///< DXF settings; wall_height and start are taken from above
};

/// What the importer found: `ros_map` or `dxf`, as `kind` says.
struct ImportReport {
  ImportKind kind = ImportKind::kRosMap;
  RosMapImportReport ros_map;
  DxfImportReport dxf;
};

/// The importer of `path` by its extension (case-insensitive). Throws InputError "FILE: unknown
/// input type '.txt' (expected .yaml ROS map or .dxf)" for any other.
ImportKind ImportKindOf(const std::string& path);

/// Imports a ROS map (ImportRosMap) or a DXF plan (ImportDxf) as a validated scene, by
/// ImportKindOf(path). Throws InputError "FILE: PLACE: what is wrong".
Scene ImportScene(const std::string& path, const ImportOptions& options = {},
                  ImportReport* report = nullptr);

}  // namespace asip
