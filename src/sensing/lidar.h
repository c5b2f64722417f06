// Simulated LiDAR (SPEC section 6 defaults: a Livox Mid-360) ray-cast against the true world,
// and the scan type that every simulated range sensor returns to the occupancy map.
#pragma once

#include <cstdint>
#include <nlohmann/json_fwd.hpp>
#include <random>
#include <vector>

#include "geometry/raycast.h"
#include "sensing/camera.h"
#include "world/occluders.h"
#include "world/scene.h"

namespace asip {

/// One sweep of a range sensor in the world frame. Per ray: the end point and whether it is a
/// return (hit: a surface at that point) or a miss (free space up to the end point, which lies
/// at the sensor's max range). Rays whose return is nearer than the min range carry no
/// information and are left out, so points.size() <= rays_cast.
struct Scan {
  Vec3 origin = Vec3::Zero();  ///< sensor position, m, world frame
  std::vector<Vec3> points;    ///< ray end points, m, world frame
  std::vector<uint8_t> hit;    ///< 1: return at the point; 0: free up to it (max range)
  int rays_cast = 0;           ///< rays traced, including those left out
  double max_range = 0.0;      ///< the sensor's max range, m
};

struct LidarModel {
  double hfov_deg = 360.0;          ///< horizontal field of view, degrees (360: full circle)
  double elevation_min_deg = -7.0;  ///< lowest beam above the horizontal, degrees
  double elevation_max_deg = 52.0;  ///< highest beam above the horizontal, degrees
  double range_min_m = 0.1;         ///< nearest return, m (nearer ones are dropped)
  double range_max_m = 40.0;        ///< farthest return, m (beyond: a miss)
  double rate_hz = 10.0;            ///< scans per second, Hz
  int horizontal_beams = 360;       ///< beams per ring (azimuth samples)
  int vertical_beams = 40;          ///< rings (elevation samples), evenly spread min..max
  double noise_std_m = 0.0;         ///< std of Gaussian range noise on returns, m
};

/// Reads the fields present in j (others keep base's values); throws std::runtime_error naming
/// the field for a wrong type, a non-finite number or a value out of range.
LidarModel LidarFromJson(const nlohmann::json& j, const LidarModel& base = {});
nlohmann::json LidarToJson(const LidarModel& m);

/// Unit beam directions in the sensor frame (x forward, y left, z up), ring by ring from the
/// lowest elevation, each ring from azimuth -hfov/2 counter-clockwise (a full circle starts at
/// 0 and leaves out 360). Throws std::invalid_argument for a non-positive beam count or an
/// inverted elevation range.
std::vector<Vec3> LidarBeamDirections(const LidarModel& model);

/// The true world as range sensors see it: every wall edge and (for kTrue) obstacle box, with
/// z = 0 as a floor and wall_height as a ceiling so that every ray ends.
RayCaster BuildSensorWorld(const Scene& scene, WorldKind kind = WorldKind::kTrue);

/// One LiDAR scan from pose (position, yaw; pitch tilts the sensor). rng draws the range noise
/// (nullptr or noise_std_m = 0: exact ranges).
Scan SimulateLidar(const RayCaster& world, const CameraPose& pose, const LidarModel& model,
                   std::mt19937_64* rng = nullptr);

/// Traces the sensor-frame unit directions from pose; shared by the LiDAR and the camera.
/// Returns within [range_min, range_max] are hits; none within range_max is a miss at
/// range_max; returns nearer than range_min are dropped.
Scan CastRays(const RayCaster& world, const CameraPose& pose, const std::vector<Vec3>& dirs_body,
              double range_min, double range_max, double noise_std, std::mt19937_64* rng);

/// Sensor frame to world frame: yaw about z after pitch (up positive) about the body y axis.
Vec3 BodyToWorld(const CameraPose& pose, const Vec3& v_body);

}  // namespace asip
