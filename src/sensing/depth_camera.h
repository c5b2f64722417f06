// Simulated depth camera (SPEC section 6 defaults: the Intel RealSense D435i depth stream)
// ray-cast against the true world, one ray per pixel of a configurable image.
#pragma once

#include <random>
#include <vector>

#include "sensing/lidar.h"

namespace asip {

struct DepthCameraModel {
  double hfov_deg = 87.0;    ///< horizontal field of view, degrees
  double vfov_deg = 58.0;    ///< vertical field of view, degrees
  double range_min_m = 0.3;  ///< nearest return along a ray, m (nearer ones are dropped)
  double range_max_m = 4.0;  ///< farthest return along a ray, m (beyond: a miss)
  int width = 64;            ///< pixels per row (rays across the HFOV)
  int height = 48;           ///< rows (rays across the VFOV)
  double noise_std_m = 0.0;  ///< std of Gaussian range noise on returns, m
  double rate_hz = 10.0;     ///< frames per second, Hz (SPEC camera_rate_hz)
};

/// The depth model that matches an inspection camera's field of view and range.
DepthCameraModel DepthFromCamera(const CameraModel& camera, int width = 64, int height = 48);

/// Reads the fields present in j (others keep base's values); throws std::runtime_error naming
/// the field for a wrong type, a non-finite number or a value out of range.
DepthCameraModel DepthFromJson(const nlohmann::json& j, const DepthCameraModel& base = {});
nlohmann::json DepthToJson(const DepthCameraModel& m);

/// Unit pixel-ray directions in the camera frame (x along the optical axis, y left, z up) of
/// a pinhole camera, row by row from the top, each row from the left; pixel centres sample
/// the image plane evenly. Throws std::invalid_argument for a non-positive resolution or a
/// field of view outside (0, 180) degrees.
std::vector<Vec3> DepthPixelDirections(const DepthCameraModel& model);

/// One depth frame from pose (yaw, and pitch up positive); ranges are measured along each
/// pixel's ray, as the coverage metric measures a cell's distance. rng draws the noise.
Scan SimulateDepth(const RayCaster& world, const CameraPose& pose, const DepthCameraModel& model,
                   std::mt19937_64* rng = nullptr);

}  // namespace asip
