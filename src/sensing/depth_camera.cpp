// Simulated depth camera (see depth_camera.h).
#include "sensing/depth_camera.h"

#include <fmt/format.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace asip {

DepthCameraModel DepthFromCamera(const CameraModel& camera, int width, int height) {
  DepthCameraModel m;
  m.hfov_deg = camera.hfov_deg;
  m.vfov_deg = camera.vfov_deg;
  m.range_min_m = camera.range_min_m;
  m.range_max_m = camera.range_max_m;
  m.width = width;
  m.height = height;
  return m;
}

DepthCameraModel DepthFromJson(const nlohmann::json& j, const DepthCameraModel& base) {
  if (!j.is_object()) throw std::runtime_error("depth camera: not an object");
  DepthCameraModel m = base;
  sensing_internal::ReadJsonNumber(j, "hfov_deg", 1e-3, 179.0, &m.hfov_deg);
  sensing_internal::ReadJsonNumber(j, "vfov_deg", 1e-3, 179.0, &m.vfov_deg);
  sensing_internal::ReadJsonNumber(j, "range_min_m", 0.0, 1e4, &m.range_min_m);
  sensing_internal::ReadJsonNumber(j, "range_max_m", 1e-3, 1e4, &m.range_max_m);
  sensing_internal::ReadJsonInt(j, "width", 1, 10000, &m.width);
  sensing_internal::ReadJsonInt(j, "height", 1, 10000, &m.height);
  sensing_internal::ReadJsonNumber(j, "noise_std_m", 0.0, 10.0, &m.noise_std_m);
  sensing_internal::ReadJsonNumber(j, "rate_hz", 1e-3, 1e4, &m.rate_hz);
  if (m.range_min_m >= m.range_max_m) {
    throw std::runtime_error(
        fmt::format("range_min_m: {} is not below range_max_m = {}", m.range_min_m, m.range_max_m));
  }
  return m;
}

nlohmann::json DepthToJson(const DepthCameraModel& m) {
  return {{"hfov_deg", m.hfov_deg},       {"vfov_deg", m.vfov_deg}, {"range_min_m", m.range_min_m},
          {"range_max_m", m.range_max_m}, {"width", m.width},       {"height", m.height},
          {"noise_std_m", m.noise_std_m}, {"rate_hz", m.rate_hz}};
}

std::vector<Vec3> DepthPixelDirections(const DepthCameraModel& m) {
  if (m.width < 1 || m.height < 1) {
    throw std::invalid_argument(
        fmt::format("depth camera: resolution must be positive (got {} x {})", m.width, m.height));
  }
  if (!(m.hfov_deg > 0.0 && m.hfov_deg < 180.0 && m.vfov_deg > 0.0 && m.vfov_deg < 180.0)) {
    throw std::invalid_argument(
        fmt::format("depth camera: fields of view must lie in (0, 180) degrees (got {} x {})",
                    m.hfov_deg, m.vfov_deg));
  }
  const double th = std::tan(0.5 * DegToRad(m.hfov_deg));
  const double tv = std::tan(0.5 * DegToRad(m.vfov_deg));
  std::vector<Vec3> dirs;
  dirs.reserve(static_cast<size_t>(m.width) * m.height);
  for (int v = 0; v < m.height; ++v) {
    const double up = tv * (1.0 - 2.0 * (v + 0.5) / m.height);
    for (int u = 0; u < m.width; ++u) {
      const double left = th * (1.0 - 2.0 * (u + 0.5) / m.width);
      dirs.push_back(Vec3(1.0, left, up).normalized());
    }
  }
  return dirs;
}

Scan SimulateDepth(const RayCaster& world, const CameraPose& pose, const DepthCameraModel& model,
                   std::mt19937_64* rng) {
  if (!(model.range_min_m >= 0.0 && model.range_min_m < model.range_max_m)) {
    throw std::invalid_argument(
        fmt::format("depth camera: need 0 <= range_min_m < range_max_m (got {}, {})",
                    model.range_min_m, model.range_max_m));
  }
  return CastRays(world, pose, DepthPixelDirections(model), model.range_min_m, model.range_max_m,
                  model.noise_std_m, rng);
}

}  // namespace asip
