// The inspection camera (SPEC section 4 and 6 defaults: an Intel RealSense D435i depth
// stream) and the test of whether one surface point is in its view.
#pragma once

#include <nlohmann/json_fwd.hpp>

#include "geometry/types.h"

namespace asip {

/// A pinhole calibration in pixels (as ROS CameraInfo's K); all 0: not given.
struct CameraIntrinsics {
  double fx = 0.0;  ///< focal length along the image width, px
  double fy = 0.0;  ///< focal length along the image height, px
  double cx = 0.0;  ///< principal point, px from the left edge
  double cy = 0.0;  ///< principal point, px from the top edge
  bool given() const { return fx > 0.0; }
};

/// Largest difference between a given field of view and the one the intrinsics imply, deg.
inline constexpr double kIntrinsicsFovToleranceDeg = 0.1;

struct CameraModel {
  double hfov_deg = 87.0;           ///< horizontal field of view, degrees
  double vfov_deg = 58.0;           ///< vertical field of view, degrees
  double range_min_m = 0.3;         ///< nearest useful depth, m
  double range_max_m = 4.0;         ///< farthest useful depth, m
  double max_incidence_deg = 75.0;  ///< largest angle between viewing ray and surface normal
  int image_width_px = 1280;        ///< image width, pixels (ground sampling distance, frames)
  int image_height_px = 720;        ///< image height, pixels
  /// When given, the fields of view follow from them: hfov = 2 atan(width / (2 fx)),
  /// vfov = 2 atan(height / (2 fy)) (the frustum is symmetric about the optical axis).
  CameraIntrinsics intrinsics;
};

/// Reads the fields present in j (others keep their defaults); throws std::runtime_error
/// naming the field for a wrong type, a non-finite number or a value out of range.
/// "intrinsics" {"fx", "fy", "cx", "cy"} (px, all four) sets the fields of view; a field of
/// view given beside them must agree within kIntrinsicsFovToleranceDeg. A field of view given
/// without intrinsics drops the base's intrinsics.
CameraModel CameraFromJson(const nlohmann::json& j, const CameraModel& base = {});
/// The fields of CameraModel; "intrinsics" only when given.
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

/// The trigonometry of a pose's yaw and pitch, computed once for many InView tests.
struct PoseTrig {
  explicit PoseTrig(const CameraPose& pose);
  double cy = 1.0, sy = 0.0, cp = 1.0, sp = 0.0;
};

/// Whether the point q on a face with unit horizontal normal n is seen from pose, apart from
/// occlusion: inside the frustum (pinhole model), within range, and within max incidence.
bool InView(const CameraFrustum& f, const CameraPose& pose, const Vec3& q, const Vec2& n);
/// The same with the pose's trigonometry given (PoseTrig(pose)).
bool InView(const CameraFrustum& f, const CameraPose& pose, const PoseTrig& trig, const Vec3& q,
            const Vec2& n);

namespace sensing_internal {
/// Sets *out from j[key] when present; throws std::runtime_error "key: what is wrong" for a
/// non-number, a non-finite number or a value outside [lo, hi]. Shared by the sensing options.
void ReadJsonNumber(const nlohmann::json& j, const char* key, double lo, double hi, double* out);
void ReadJsonInt(const nlohmann::json& j, const char* key, int lo, int hi, int* out);
}  // namespace sensing_internal

}  // namespace asip
