// The simulator's options: validation and the JSON record written into every run's settings.
#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "sim/mission.h"

namespace asip {

void ValidateSimOptions(const SimOptions& o) {
  const double positives[] = {
      o.physics_hz,    o.control_hz, o.lidar_hz,     o.field_hz,          o.record_hz,
      o.v_max,         o.a_max,      o.yaw_rate_max, o.reach_tolerance_m, o.yaw_tolerance_rad,
      o.max_duration_s};
  for (double v : positives) {
    if (!(v > 0) || !std::isfinite(v)) {
      throw std::invalid_argument("simulate: rates, limits and tolerances must be positive");
    }
  }
  if (o.first_viewpoint < 0 || o.max_wall_time_s < 0 || !(o.lidar_noise_std_m >= 0)) {
    throw std::invalid_argument(
        "simulate: first viewpoint, wall-time limit and noise must not be negative");
  }
  if (!(o.depth_hz >= 0) || (o.depth_hz > 0 && (o.depth_width <= 0 || o.depth_height <= 0))) {
    throw std::invalid_argument(
        "simulate: depth camera rate must not be negative, its size positive");
  }
  if (!(o.down_hz >= 0) || (o.down_hz > 0 && (o.down_rays <= 0 || !(o.down_fov_deg > 0) ||
                                              o.down_fov_deg >= 180 || !(o.down_range_m > 0)))) {
    throw std::invalid_argument(
        "simulate: down sensor rate must not be negative, its rays and range positive, its "
        "field of view in (0, 180) deg");
  }
  if (o.lidar_horizontal_beams <= 0 || o.lidar_vertical_beams <= 0) {
    throw std::invalid_argument("simulate: LiDAR beam counts must be positive");
  }
}

nlohmann::ordered_json SimOptionsToJson(const SimOptions& o) {
  nlohmann::ordered_json j;
  j["physics_hz"] = o.physics_hz;
  j["control_hz"] = o.control_hz;
  j["lidar_hz"] = o.lidar_hz;
  j["field_hz"] = o.field_hz;
  j["record_hz"] = o.record_hz;
  j["lidar_horizontal_beams"] = o.lidar_horizontal_beams;
  j["lidar_vertical_beams"] = o.lidar_vertical_beams;
  j["depth_hz"] = o.depth_hz;
  j["depth_width"] = o.depth_width;
  j["depth_height"] = o.depth_height;
  j["down_hz"] = o.down_hz;
  j["down_rays"] = o.down_rays;
  j["down_fov_deg"] = o.down_fov_deg;
  j["down_range_m"] = o.down_range_m;
  j["lidar_insert_range_m"] = o.lidar_insert_range_m;
  j["uav_radius_m"] = o.uav_radius_m;
  j["v_max"] = o.v_max;
  j["a_max"] = o.a_max;
  j["yaw_rate_max"] = o.yaw_rate_max;
  j["reach_tolerance_m"] = o.reach_tolerance_m;
  j["yaw_tolerance_rad"] = o.yaw_tolerance_rad;
  j["replan_after_s"] = o.replan_after_s;
  j["give_up_after_s"] = o.give_up_after_s;
  j["max_duration_s"] = o.max_duration_s;
  j["first_viewpoint"] = o.first_viewpoint;
  j["max_viewpoints"] = o.max_viewpoints;
  j["max_wall_time_s"] = o.max_wall_time_s;
  j["lidar_noise_std_m"] = o.lidar_noise_std_m;
  j["noise_seed"] = o.noise_seed;
  j["adapt"] = o.adapt;
  j["view_adaptation"] = ToString(EffectiveAdaptation(o));
  j["view"] = ViewAdaptationOptionsToJson(o.view);
  j["cell_size_m"] = o.cell_size_m;
  j["guide_margin_m"] = o.guide_margin_m;
  j["static_planner"] = o.static_planner;
  j["static_sample_s"] = o.static_sample_s;
  j["mpc"] = {{"horizon", o.mpc.horizon},
              {"safety_margin", o.mpc.safety_margin},
              {"obstacle_radius", o.mpc.obstacle_radius},
              {"position_weight", o.mpc.position_weight},
              {"velocity_weight", o.mpc.velocity_weight},
              {"input_weight", o.mpc.input_weight}};
  j["follow"] = {{"v_ref", o.follow.v_ref}, {"a_ref", o.follow.a_ref}};
  j["map"] = VoxelMapOptionsToJson(o.map);
  return j;
}

ViewAdaptation EffectiveAdaptation(const SimOptions& o) {
  return o.adapt ? o.view_adaptation : ViewAdaptation::kNominal;
}

}  // namespace asip
