// The simulator's options: validation and the JSON record written into every run's settings.
#include "sim/sim_options.h"

#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace asip {

std::string ToString(ExecutionMode mode) {
  return mode == ExecutionMode::kStop ? "stop" : "clusters";
}

ExecutionMode ParseExecutionMode(const std::string& text) {
  if (text == "stop") return ExecutionMode::kStop;
  if (text == "clusters") return ExecutionMode::kClusters;
  throw std::invalid_argument("execution mode '" + text + "' is not one of stop, clusters");
}

void ValidateSimOptions(const SimOptions& o) {
  const SimSensorOptions& s = o.sensors;
  const SimControlOptions& c = o.control;
  const double positives[] = {c.physics_hz,
                              c.control_hz,
                              s.lidar_hz,
                              c.field_hz,
                              c.record_hz,
                              o.uav.v_max_m_s,
                              o.uav.a_max_m_s2,
                              o.uav.yaw_rate_max_rad_s,
                              c.reach_tolerance_m,
                              c.yaw_tolerance_rad,
                              o.limits.max_duration_s};
  for (double v : positives) {
    if (!(v > 0) || !std::isfinite(v)) {
      throw std::invalid_argument("simulate: rates, limits and tolerances must be positive");
    }
  }
  if (o.limits.first_viewpoint < 0 || o.limits.max_wall_time_s < 0 || !(s.lidar_noise_std_m >= 0) ||
      !(o.limits.abort_at_s >= 0)) {
    throw std::invalid_argument(
        "simulate: first viewpoint, wall-time limit, abort time and noise must not be negative");
  }
  if (!(s.depth_hz >= 0) || (s.depth_hz > 0 && (s.depth_width <= 0 || s.depth_height <= 0))) {
    throw std::invalid_argument(
        "simulate: depth camera rate must not be negative, its size positive");
  }
  if (!(s.down_hz >= 0) || (s.down_hz > 0 && (s.down_rays <= 0 || !(s.down_fov_deg > 0) ||
                                              s.down_fov_deg >= 180 || !(s.down_range_m > 0)))) {
    throw std::invalid_argument(
        "simulate: down sensor rate must not be negative, its rays and range positive, its "
        "field of view in (0, 180) deg");
  }
  const ClusterFlightOptions& k = c.clusters;
  if (!(k.visit_tolerance_m > 0) || !(k.visit_yaw_tolerance_deg > 0) ||
      !(k.capture_speed_max_m_s >= 0) || !(k.lateral_accel_m_s2 > 0) || !(k.blocked_check_m >= 0) ||
      !(k.miss_margin_m > 0) || !(c.legs.waypoint_tolerance_m >= 0) ||
      !(c.legs.cluster_sample_s > 0)) {
    throw std::invalid_argument(
        "simulate: visit tolerances, lateral acceleration, miss margin and cluster sampling must "
        "be positive, "
        "capture speed, blocked check and waypoint tolerance not negative");
  }
  if (s.lidar_horizontal_beams <= 0 || s.lidar_vertical_beams <= 0) {
    throw std::invalid_argument("simulate: LiDAR beam counts must be positive");
  }
  ValidateCoverageRepairOptions(o.repair);
  ValidateFaultOptions(o.faults);
  ValidateBatteryOptions(o.battery);
}

// The keys are flat (a run's settings.sim, and the --sim-config files made from one), in the
// order they have always been written.
nlohmann::ordered_json SimOptionsToJson(const SimOptions& o) {
  const SimSensorOptions& s = o.sensors;
  const SimControlOptions& c = o.control;
  const SimLimitOptions& l = o.limits;
  nlohmann::ordered_json j;
  j["physics_hz"] = c.physics_hz;
  j["control_hz"] = c.control_hz;
  j["lidar_hz"] = s.lidar_hz;
  j["field_hz"] = c.field_hz;
  j["record_hz"] = c.record_hz;
  j["lidar_horizontal_beams"] = s.lidar_horizontal_beams;
  j["lidar_vertical_beams"] = s.lidar_vertical_beams;
  j["depth_hz"] = s.depth_hz;
  j["depth_width"] = s.depth_width;
  j["depth_height"] = s.depth_height;
  j["down_hz"] = s.down_hz;
  j["down_rays"] = s.down_rays;
  j["down_fov_deg"] = s.down_fov_deg;
  j["down_range_m"] = s.down_range_m;
  j["lidar_insert_range_m"] = s.lidar_insert_range_m;
  j["uav_radius_m"] = o.uav.radius_m;
  j["v_max"] = o.uav.v_max_m_s;
  j["a_max"] = o.uav.a_max_m_s2;
  j["yaw_rate_max"] = o.uav.yaw_rate_max_rad_s;
  j["reach_tolerance_m"] = c.reach_tolerance_m;
  j["yaw_tolerance_rad"] = c.yaw_tolerance_rad;
  j["replan_after_s"] = l.replan_after_s;
  j["give_up_after_s"] = l.give_up_after_s;
  j["max_duration_s"] = l.max_duration_s;
  j["first_viewpoint"] = l.first_viewpoint;
  j["max_viewpoints"] = l.max_viewpoints;
  j["max_wall_time_s"] = l.max_wall_time_s;
  // Only when set, as the faults and the battery below.
  if (l.abort_at_s > 0) j["abort_at_s"] = l.abort_at_s;
  j["lidar_noise_std_m"] = s.lidar_noise_std_m;
  j["noise_seed"] = s.noise_seed;
  j["adapt"] = o.view.adaptation != ViewAdaptation::kNominal;
  j["view_adaptation"] = ToString(o.view.adaptation);
  j["view"] = ViewAdaptationOptionsToJson(o.view);
  j["cell_size_m"] = o.cell_size_m;
  j["guide_margin_m"] = c.legs.guide_margin_m;
  j["static_planner"] = c.legs.static_planner;
  j["static_sample_s"] = c.legs.static_sample_s;
  j["execution"] = ToString(c.execution);
  j["waypoint_tolerance_m"] = c.legs.waypoint_tolerance_m;
  j["cluster_sample_s"] = c.legs.cluster_sample_s;
  j["visit_tolerance_m"] = c.clusters.visit_tolerance_m;
  j["visit_yaw_tolerance_deg"] = c.clusters.visit_yaw_tolerance_deg;
  j["capture_speed_max_m_s"] = c.clusters.capture_speed_max_m_s;
  j["lateral_accel_m_s2"] = c.clusters.lateral_accel_m_s2;
  j["blocked_check_m"] = c.clusters.blocked_check_m;
  j["miss_margin_m"] = c.clusters.miss_margin_m;
  j["mpc"] = {{"horizon", c.mpc.horizon},
              {"safety_margin", c.mpc.safety_margin},
              {"obstacle_radius", c.mpc.obstacle_radius},
              {"position_weight", c.mpc.position_weight},
              {"velocity_weight", c.mpc.velocity_weight},
              {"input_weight", c.mpc.input_weight}};
  j["follow"] = {{"v_ref", c.follow.v_ref}, {"a_ref", c.follow.a_ref}};
  j["map"] = VoxelMapOptionsToJson(o.map);
  j["repair"] = CoverageRepairOptionsToJson(o.repair);
  // Only when set: the runs without faults keep the keys they have always had.
  nlohmann::ordered_json faults = FaultOptionsToJson(o.faults);
  if (faults != FaultOptionsToJson(FaultOptions{})) j["faults"] = std::move(faults);
  // Likewise the battery: the runs without one keep their keys.
  nlohmann::ordered_json battery = BatteryOptionsToJson(o.battery);
  if (battery != BatteryOptionsToJson(BatteryOptions{})) j["battery"] = std::move(battery);
  return j;
}

}  // namespace asip
