// The inspection camera (SPEC section 4 and 6 defaults: an Intel RealSense D435i depth
// stream) and the test of whether one surface point is in its view.
#pragma once

#include <nlohmann/json_fwd.hpp>

#include "geometry/types.h"

namespace asip {

struct CameraModel {
  double hfov_deg = 87.0;           ///< horizontal field of view, degrees
  double vfov_deg = 58.0;           ///< vertical field of view, degrees
  double range_min_m = 0.3;         ///< nearest useful depth, m
  double range_max_m = 4.0;         ///< farthest useful depth, m
  double max_incidence_deg = 75.0;  ///< largest angle between viewing ray and surface normal
  int image_width_px = 1280;        ///< image width, pixels (ground sampling distance, frames)
  int image_height_px = 720;        ///< image height, pixels
};

/// Reads the fields present in j (others keep their defaults); throws std::runtime_error
/// naming the field for a wrong type, a non-finite number or a value out of range.
CameraModel CameraFromJson(const nlohmann::json& j, const CameraModel& base = {});
nlohmann::json CameraToJson(const CameraModel& c);

/// A camera pose: position (m, world frame), yaw (rad, from +x toward +y), pitch (rad, up).
struct CameraPose {
  Vec3 p = Vec3::Zero();
  double yaw = 0.0;
  double pitch = 0.0;
};

/// Precomputed trigonometry of a camera model for the frustum tests.
struct CameraFrustum {
  explicit CameraFrustum(const CameraModel& c);
  double tan_h = 0.0, tan_v = 0.0;  ///< tangents of the half fields of view
  double cos_max_incidence = 0.0;
  double range_min = 0.0, range_max = 0.0;
};

/// Whether the point q on a face with unit horizontal normal n is seen from pose, apart from
/// occlusion: inside the frustum (pinhole model), within range, and within max incidence.
bool InView(const CameraFrustum& f, const CameraPose& pose, const Vec3& q, const Vec2& n);

namespace sensing_internal {
/// Sets *out from j[key] when present; throws std::runtime_error "key: what is wrong" for a
/// non-number, a non-finite number or a value outside [lo, hi]. Shared by the sensing options.
void ReadJsonNumber(const nlohmann::json& j, const char* key, double lo, double hi, double* out);
void ReadJsonInt(const nlohmann::json& j, const char* key, int lo, int hi, int* out);
}  // namespace sensing_internal

}  // namespace asip
