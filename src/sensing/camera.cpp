// Camera model and frustum test (see camera.h).
#include "sensing/camera.h"

#include <fmt/format.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace asip {
namespace sensing_internal {

void ReadJsonNumber(const nlohmann::json& j, const char* key, double lo, double hi, double* out) {
  if (!j.contains(key)) return;
  const auto& v = j.at(key);
  if (!v.is_number()) throw std::runtime_error(fmt::format("{}: not a number", key));
  const double x = v.get<double>();
  if (!std::isfinite(x)) throw std::runtime_error(fmt::format("{}: not a finite number", key));
  if (x < lo || x > hi) {
    throw std::runtime_error(fmt::format("{}: {} is outside [{}, {}]", key, x, lo, hi));
  }
  *out = x;
}

void ReadJsonInt(const nlohmann::json& j, const char* key, int lo, int hi, int* out) {
  if (!j.contains(key)) return;
  const auto& v = j.at(key);
  if (!v.is_number_integer()) throw std::runtime_error(fmt::format("{}: not an integer", key));
  const int64_t x = v.get<int64_t>();
  if (x < lo || x > hi) {
    throw std::runtime_error(fmt::format("{}: {} is outside [{}, {}]", key, x, lo, hi));
  }
  *out = static_cast<int>(x);
}

}  // namespace sensing_internal

CameraModel CameraFromJson(const nlohmann::json& j, const CameraModel& base) {
  if (!j.is_object()) throw std::runtime_error("not an object");
  CameraModel c = base;
  // Physically meaningful cameras only: a field of view up to 170 degrees (a pinhole image
  // wider than that is mostly edge), a useful depth up to 50 m (indoor inspection), and an
  // incidence limit below 90 degrees (a ray along the face sees nothing of it).
  sensing_internal::ReadJsonNumber(j, "hfov_deg", 1e-3, 170.0, &c.hfov_deg);
  sensing_internal::ReadJsonNumber(j, "vfov_deg", 1e-3, 170.0, &c.vfov_deg);
  sensing_internal::ReadJsonNumber(j, "range_min_m", 0.0, 50.0, &c.range_min_m);
  sensing_internal::ReadJsonNumber(j, "range_max_m", 1e-3, 50.0, &c.range_max_m);
  sensing_internal::ReadJsonNumber(j, "max_incidence_deg", 0.0, 90.0, &c.max_incidence_deg);
  if (c.max_incidence_deg >= 90.0) {
    throw std::runtime_error(
        fmt::format("max_incidence_deg: {} is not below 90 (a ray along the face sees nothing)",
                    c.max_incidence_deg));
  }
  sensing_internal::ReadJsonInt(j, "image_width_px", 1, 100000, &c.image_width_px);
  sensing_internal::ReadJsonInt(j, "image_height_px", 1, 100000, &c.image_height_px);
  if (c.range_min_m >= c.range_max_m) {
    throw std::runtime_error(
        fmt::format("range_min_m: {} is not below range_max_m = {}", c.range_min_m, c.range_max_m));
  }
  return c;
}

nlohmann::json CameraToJson(const CameraModel& c) {
  return {{"hfov_deg", c.hfov_deg},
          {"vfov_deg", c.vfov_deg},
          {"range_min_m", c.range_min_m},
          {"range_max_m", c.range_max_m},
          {"max_incidence_deg", c.max_incidence_deg},
          {"image_width_px", c.image_width_px},
          {"image_height_px", c.image_height_px}};
}

CameraFrustum::CameraFrustum(const CameraModel& c)
    : tan_h(std::tan(DegToRad(0.5 * c.hfov_deg))),
      tan_v(std::tan(DegToRad(0.5 * c.vfov_deg))),
      cos_max_incidence(std::cos(DegToRad(c.max_incidence_deg))),
      range_min(c.range_min_m),
      range_max(c.range_max_m) {}

bool InView(const CameraFrustum& f, const CameraPose& pose, const Vec3& q, const Vec2& n) {
  const Vec3 d = q - pose.p;
  const double dist = d.norm();
  if (dist < f.range_min || dist > f.range_max) return false;
  // Incidence: angle between the ray back to the camera and the face normal.
  const double cos_inc = -(n.x() * d.x() + n.y() * d.y()) / dist;
  if (cos_inc < f.cos_max_incidence) return false;
  const double cy = std::cos(pose.yaw), sy = std::sin(pose.yaw);
  const double cp = std::cos(pose.pitch), sp = std::sin(pose.pitch);
  const double fwd_h = cy * d.x() + sy * d.y();  // horizontal forward component
  const double x = cp * fwd_h + sp * d.z();      // along the optical axis
  if (x <= 0) return false;
  const double y = -sy * d.x() + cy * d.y();  // left
  const double z = -sp * fwd_h + cp * d.z();  // up
  return std::abs(y) <= f.tan_h * x && std::abs(z) <= f.tan_v * x;
}

}  // namespace asip
