// Simulated LiDAR and the shared ray tracing of range sensors (see lidar.h).
#include "sensing/lidar.h"

#include <fmt/format.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace asip {

LidarModel LidarFromJson(const nlohmann::json& j, const LidarModel& base) {
  if (!j.is_object()) throw std::runtime_error("lidar: not an object");
  LidarModel m = base;
  sensing_internal::ReadJsonNumber(j, "hfov_deg", 1e-3, 360.0, &m.hfov_deg);
  sensing_internal::ReadJsonNumber(j, "elevation_min_deg", -90.0, 90.0, &m.elevation_min_deg);
  sensing_internal::ReadJsonNumber(j, "elevation_max_deg", -90.0, 90.0, &m.elevation_max_deg);
  sensing_internal::ReadJsonNumber(j, "range_min_m", 0.0, 1e4, &m.range_min_m);
  sensing_internal::ReadJsonNumber(j, "range_max_m", 1e-3, 1e4, &m.range_max_m);
  sensing_internal::ReadJsonNumber(j, "rate_hz", 1e-3, 1e4, &m.rate_hz);
  sensing_internal::ReadJsonInt(j, "horizontal_beams", 1, 100000, &m.horizontal_beams);
  sensing_internal::ReadJsonInt(j, "vertical_beams", 1, 10000, &m.vertical_beams);
  sensing_internal::ReadJsonNumber(j, "noise_std_m", 0.0, 10.0, &m.noise_std_m);
  if (m.elevation_min_deg > m.elevation_max_deg) {
    throw std::runtime_error(fmt::format("elevation_min_deg: {} is above elevation_max_deg = {}",
                                         m.elevation_min_deg, m.elevation_max_deg));
  }
  if (m.range_min_m >= m.range_max_m) {
    throw std::runtime_error(
        fmt::format("range_min_m: {} is not below range_max_m = {}", m.range_min_m, m.range_max_m));
  }
  return m;
}

nlohmann::json LidarToJson(const LidarModel& m) {
  return {{"hfov_deg", m.hfov_deg},
          {"elevation_min_deg", m.elevation_min_deg},
          {"elevation_max_deg", m.elevation_max_deg},
          {"range_min_m", m.range_min_m},
          {"range_max_m", m.range_max_m},
          {"rate_hz", m.rate_hz},
          {"horizontal_beams", m.horizontal_beams},
          {"vertical_beams", m.vertical_beams},
          {"noise_std_m", m.noise_std_m}};
}

std::vector<Vec3> LidarBeamDirections(const LidarModel& m) {
  if (m.horizontal_beams < 1 || m.vertical_beams < 1) {
    throw std::invalid_argument(fmt::format("lidar: beam counts must be positive (got {} x {})",
                                            m.horizontal_beams, m.vertical_beams));
  }
  if (!(m.elevation_min_deg <= m.elevation_max_deg) || !(m.hfov_deg > 0.0) || m.hfov_deg > 360.0) {
    throw std::invalid_argument(
        fmt::format("lidar: need 0 < hfov_deg <= 360 and elevation_min_deg <= elevation_max_deg "
                    "(got {}, {}..{})",
                    m.hfov_deg, m.elevation_min_deg, m.elevation_max_deg));
  }
  const bool full = m.hfov_deg >= 360.0;
  const double hfov = DegToRad(m.hfov_deg);
  const double az0 = full ? 0.0 : -0.5 * hfov;
  const double daz = full ? hfov / m.horizontal_beams
                          : (m.horizontal_beams > 1 ? hfov / (m.horizontal_beams - 1) : 0.0);
  const double el0 = DegToRad(m.elevation_min_deg), el1 = DegToRad(m.elevation_max_deg);
  std::vector<Vec3> dirs;
  dirs.reserve(static_cast<size_t>(m.horizontal_beams) * m.vertical_beams);
  for (int i = 0; i < m.vertical_beams; ++i) {
    const double el =
        m.vertical_beams > 1 ? el0 + (el1 - el0) * i / (m.vertical_beams - 1) : 0.5 * (el0 + el1);
    const double ce = std::cos(el), se = std::sin(el);
    for (int j = 0; j < m.horizontal_beams; ++j) {
      const double az = (!full && m.horizontal_beams == 1) ? 0.0 : az0 + j * daz;
      dirs.emplace_back(ce * std::cos(az), ce * std::sin(az), se);
    }
  }
  return dirs;
}

RayCaster BuildSensorWorld(const Scene& scene, WorldKind kind) {
  RayCasterOptions o;
  o.floor_z = 0.0;
  o.ceiling_z = scene.wall_height;
  return RayCaster(BuildOcclusion(scene, kind), o);
}

Vec3 BodyToWorld(const CameraPose& pose, const Vec3& v) {
  const double cy = std::cos(pose.yaw), sy = std::sin(pose.yaw);
  const double cp = std::cos(pose.pitch), sp = std::sin(pose.pitch);
  const double fwd_h = cp * v.x() - sp * v.z();
  const double up = sp * v.x() + cp * v.z();
  return {cy * fwd_h - sy * v.y(), sy * fwd_h + cy * v.y(), up};
}

Scan CastRays(const RayCaster& world, const CameraPose& pose, const std::vector<Vec3>& dirs_body,
              double range_min, double range_max, double noise_std, std::mt19937_64* rng) {
  Scan scan;
  scan.origin = pose.p;
  scan.max_range = range_max;
  scan.rays_cast = static_cast<int>(dirs_body.size());
  scan.points.reserve(dirs_body.size());
  scan.hit.reserve(dirs_body.size());
  const bool noisy = rng != nullptr && noise_std > 0.0;
  std::normal_distribution<double> noise(0.0, noisy ? noise_std : 1.0);
  const double floor_z = world.options().floor_z, ceiling_z = world.options().ceiling_z;
  for (const Vec3& db : dirs_body) {
    const Vec3 d = BodyToWorld(pose, db);
    const RayHit h = world.Cast(pose.p, d, range_max);
    if (!h.hit()) {
      scan.points.push_back(pose.p + range_max * d);
      scan.hit.push_back(0);
      continue;
    }
    if (h.range < range_min) continue;
    double r = h.range;
    if (noisy) r = std::max(r + noise(*rng), 1e-3);
    Vec3 p = pose.p + r * d;
    // Exact plane heights keep floor and ceiling returns in one voxel layer.
    if (!noisy && h.kind == HitKind::kFloor) p.z() = floor_z;
    if (!noisy && h.kind == HitKind::kCeiling) p.z() = ceiling_z;
    scan.points.push_back(p);
    scan.hit.push_back(1);
  }
  return scan;
}

Scan SimulateLidar(const RayCaster& world, const CameraPose& pose, const LidarModel& model,
                   std::mt19937_64* rng) {
  if (!(model.range_min_m >= 0.0 && model.range_min_m < model.range_max_m)) {
    throw std::invalid_argument(
        fmt::format("lidar: need 0 <= range_min_m < range_max_m (got {}, {})", model.range_min_m,
                    model.range_max_m));
  }
  return CastRays(world, pose, LidarBeamDirections(model), model.range_min_m, model.range_max_m,
                  model.noise_std_m, rng);
}

}  // namespace asip
