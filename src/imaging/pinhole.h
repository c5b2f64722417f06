// The pinhole model of the inspection camera: intrinsics derived from the camera's fields of
// view and image size, projection of world points into a frame and the ray of a pixel.
// Optical frame: x right, y down, z forward (along the camera's yaw and pitch); pixel (i, j)
// covers [i, i + 1) x [j, j + 1), its centre at (i + 0.5, j + 0.5).
#pragma once

#include <nlohmann/json_fwd.hpp>
#include <optional>

#include "geometry/types.h"
#include "sensing/camera.h"

namespace asip {

/// Pinhole intrinsics in pixels.
struct Intrinsics {
  int width = 1280;  ///< image width, px
  int height = 720;  ///< image height, px
  double fx = 0.0;   ///< focal length along x, px
  double fy = 0.0;   ///< focal length along y, px
  double cx = 0.0;   ///< principal point x, px
  double cy = 0.0;   ///< principal point y, px
};

/// fx = (w / 2) / tan(hfov / 2), fy = (h / 2) / tan(vfov / 2), principal point at the centre.
Intrinsics IntrinsicsOf(const CameraModel& camera);

nlohmann::ordered_json IntrinsicsToJson(const Intrinsics& k);

/// A world direction or offset in the camera's optical frame.
Vec3 WorldToOptical(const CameraPose& pose, const Vec3& v_world);
/// An optical-frame direction or offset in the world frame.
Vec3 OpticalToWorld(const CameraPose& pose, const Vec3& v_optical);

/// The rotation taking optical-frame vectors to the world frame (columns: the optical axes).
Eigen::Matrix3d OpticalToWorldRotation(const CameraPose& pose);

/// Pixel coordinates (u, v) and depth (m, along the optical axis) of a world point; nothing
/// when it lies behind the camera (depth <= 1e-9).
std::optional<Vec3> ProjectPoint(const Intrinsics& k, const CameraPose& pose, const Vec3& q);

/// The world point at pixel coordinates (u, v) and depth (m, along the optical axis).
Vec3 LiftPixel(const Intrinsics& k, const CameraPose& pose, double u, double v, double depth);

/// Ground sampling distance of a surface at `depth` m seen head-on: metres per pixel.
inline double GroundSampling(const Intrinsics& k, double depth) { return depth / k.fx; }

}  // namespace asip
