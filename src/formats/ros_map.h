// Import of ROS map_server occupancy maps (map.yaml + PGM/PNG image) as asip scenes: the free
// region holding the start is the space, its outline the boundary, solid blobs the footprints.
#pragma once

#include <optional>
#include <string>

#include "world/scene.h"

namespace asip {

struct RosMapImportOptions {
  double wall_height = 3.0;            ///< m, height every outline is extruded to
  std::optional<Vec2> start_xy;        ///< m, map frame; picks the free region (none: largest)
  std::optional<double> start_z;       ///< m, take-off height (none: min(1, wall_height / 2))
  double simplify_tolerance_m = 0.05;  ///< m, largest deviation of a simplified outline from
                                       ///< the traced pixel contour (Douglas-Peucker)
  double min_blob_area_m2 = 0.005;     ///< m^2, solid specks smaller than this (a 7 cm
                                       ///< square) are noise and become free
  double min_passage_m = 0.6;          ///< m, free passages narrower than this become solid
                                       ///< (the default UAV's diameter: no one flies there)
};

/// The map_server YAML fields (ROS map_server / Nav2 map_io conventions).
struct RosMapInfo {
  std::string image;              ///< image path, resolved against the YAML's folder
  double resolution = 0.05;       ///< m per pixel
  Vec3 origin = Vec3::Zero();     ///< x, y (m) of the lower-left pixel's corner, yaw (rad)
  bool negate = false;            ///< true: white is occupied
  double occupied_thresh = 0.65;  ///< occupancy above this is occupied
  double free_thresh = 0.196;     ///< occupancy below this is free
  std::string mode = "trinary";   ///< trinary | scale | raw
};

/// What the import found, for the user.
struct RosMapImportReport {
  int width_px = 0, height_px = 0;
  int free_pixels = 0;     ///< of the chosen free region
  int footprints = 0;      ///< solid blobs kept as closed walls
  int dropped_specks = 0;  ///< solid blobs below min_blob_area_m2, made free
  int dropped_holes = 0;   ///< blobs whose outline could not be kept simple
};

/// Parses a map_server YAML text; `file` names it in errors ("FILE: line L: key: what").
RosMapInfo ParseRosMapYaml(const std::string& text, const std::string& file);

/// Reads map.yaml and its image and builds a validated scene (coordinates rounded to 1 mm).
/// Occupied and unknown cells are solid. Throws InputError "FILE: PLACE: what is wrong".
Scene ImportRosMap(const std::string& yaml_path, const RosMapImportOptions& options = {},
                   RosMapImportReport* report = nullptr);

}  // namespace asip
