// Pinhole projection (see pinhole.h).
#include "imaging/pinhole.h"

#include <cmath>
#include <nlohmann/json.hpp>

#include "sensing/lidar.h"

namespace asip {

Intrinsics IntrinsicsOf(const CameraModel& camera) {
  Intrinsics k;
  k.width = camera.image_width_px;
  k.height = camera.image_height_px;
  k.fx = 0.5 * k.width / std::tan(0.5 * DegToRad(camera.hfov_deg));
  k.fy = 0.5 * k.height / std::tan(0.5 * DegToRad(camera.vfov_deg));
  k.cx = 0.5 * k.width;
  k.cy = 0.5 * k.height;
  return k;
}

nlohmann::ordered_json IntrinsicsToJson(const Intrinsics& k) {
  return {{"width", k.width}, {"height", k.height}, {"fx", k.fx},
          {"fy", k.fy},       {"cx", k.cx},         {"cy", k.cy}};
}

Vec3 WorldToOptical(const CameraPose& pose, const Vec3& v) {
  // Inverse of BodyToWorld: undo the yaw, then the pitch; body x forward, y left, z up.
  const double cy = std::cos(pose.yaw), sy = std::sin(pose.yaw);
  const double cp = std::cos(pose.pitch), sp = std::sin(pose.pitch);
  const double fwd_h = cy * v.x() + sy * v.y();
  const double left = -sy * v.x() + cy * v.y();
  const double fwd = cp * fwd_h + sp * v.z();
  const double up = -sp * fwd_h + cp * v.z();
  return {-left, -up, fwd};
}

Vec3 OpticalToWorld(const CameraPose& pose, const Vec3& v) {
  return BodyToWorld(pose, Vec3(v.z(), -v.x(), -v.y()));
}

Eigen::Matrix3d OpticalToWorldRotation(const CameraPose& pose) {
  Eigen::Matrix3d r;
  r.col(0) = OpticalToWorld(pose, Vec3::UnitX());
  r.col(1) = OpticalToWorld(pose, Vec3::UnitY());
  r.col(2) = OpticalToWorld(pose, Vec3::UnitZ());
  return r;
}

std::optional<Vec3> ProjectPoint(const Intrinsics& k, const CameraPose& pose, const Vec3& q) {
  const Vec3 c = WorldToOptical(pose, q - pose.p);
  if (c.z() <= 1e-9) return std::nullopt;
  return Vec3(k.fx * c.x() / c.z() + k.cx, k.fy * c.y() / c.z() + k.cy, c.z());
}

Vec3 LiftPixel(const Intrinsics& k, const CameraPose& pose, double u, double v, double depth) {
  const Vec3 c((u - k.cx) / k.fx * depth, (v - k.cy) / k.fy * depth, depth);
  return pose.p + OpticalToWorld(pose, c);
}

}  // namespace asip
