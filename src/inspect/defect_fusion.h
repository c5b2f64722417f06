// From cracks in images to defects in the world: each detected polyline lifted with the
// frame's depth and pose onto the wall face of its region, then the detections of all frames
// fused (same face, within a distance) into one polyline per crack, with its length, width,
// the frames that saw it and a confidence.
#pragma once

#include <nlohmann/json.hpp>
#include <vector>

#include "inspect/crack_detector.h"
#include "inspect/face_regions.h"

namespace asip {

/// One detected crack in the world frame, from one image.
struct FrameCrack {
  int frame = 0;
  int face = -1;             ///< target face it was lifted onto
  std::vector<Vec3> points;  ///< on the face plane, m
  double width_mm = 0.0;     ///< estimated width, mm
  double contrast = 0.0;     ///< mean relative darkening in the image
};

/// A fused defect (the entries of defects.json).
struct Defect {
  int id = 0;
  int face = -1;
  std::vector<Vec3> points;  ///< m, on the face, the scene's point convention
  double length_m = 0.0;
  double width_mm = 0.0;
  std::vector<int> frames;  ///< frames whose detections it fuses
  double confidence = 0.0;  ///< 1 - prod(1 - e) over its detections, e = min(0.9, contrast / 0.2)
};

struct FusionOptions {
  double fuse_distance_m = 0.05;     ///< detections on one face nearer than this are one crack, m
  double raster_m = 0.005;           ///< cell of the face raster the fused polyline is traced on, m
  double min_length_m = 0.05;        ///< shortest fused polyline kept, m
  double region_tolerance_m = 0.05;  ///< a lifted pixel belongs to a face this near it, m
};

nlohmann::ordered_json FusionOptionsToJson(const FusionOptions& o);
/// Reads the keys present (others keep base's); throws std::runtime_error naming the key.
FusionOptions FusionOptionsFromJson(const nlohmann::json& j, const FusionOptions& base = {});

/// Lifts the cracks of one frame: each polyline vertex at its pixel's depth (the nearest valid
/// depth within 3 px), projected onto the face of the crack's region (regions from FaceRegions:
/// face + 1); cracks outside any face region are dropped. Width: width_px times the ground
/// sampling distance at the crack's median depth.
std::vector<FrameCrack> LiftCracks(const DetectionResult& detections,
                                   const std::vector<float>& depth, const Intrinsics& k,
                                   const CameraPose& pose, const FaceIndex& faces, int frame);

/// Fuses the detections of all frames into defects, numbered from 0 in a stable order.
std::vector<Defect> FuseCracks(const std::vector<FrameCrack>& cracks, const FaceIndex& faces,
                               const FusionOptions& options);

/// Points along a polyline every `step` m (its vertices' ends included).
std::vector<Vec3> SamplePolyline(const std::vector<Vec3>& points, double step);
/// Length of a 3D polyline, m.
double PolylineLength3(const std::vector<Vec3>& points);

/// defects.json: {"format": "asip-defects/1", "defects": [{"id", "points", "length_m",
/// "width_mm", "frames", "confidence"}]}.
nlohmann::ordered_json DefectsToJson(const std::vector<Defect>& defects);

}  // namespace asip
