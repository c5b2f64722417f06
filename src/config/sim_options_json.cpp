// Simulator options from JSON (see sim_options_json.h).
#include "config/sim_options_json.h"

#include <fmt/format.h>

#include <stdexcept>

#include "config/options_json_internal.h"
#include "formats/json_util.h"

namespace asip {
namespace {

using Json = nlohmann::ordered_json;
using io_internal::Read;
using io_internal::Section;

constexpr double kMaxUint64 = 18446744073709551615.0;

void ReadViewAngle(const Json& j, const std::string& p, ViewAngleOptions* o) {
  Read(j, p, "score_initial", 0.0, 1e6, &o->score_initial);
  Read(j, p, "score_occluded", 0.0, 1e6, &o->score_occluded);
  Read(j, p, "score_scanned", 0.0, 1e6, &o->score_scanned);
  Read(j, p, "candidates", 4, 36000, &o->candidates);
  Read(j, p, "update_hz", 1e-3, 1e3, &o->update_hz);
  Read(j, p, "yaw_rate_max", 1e-3, 100.0, &o->yaw_rate_max);
  Read(j, p, "min_score", 0.0, 1e9, &o->min_score);
  Read(j, p, "min_gain", 1.0, 1e6, &o->min_gain);
  Read(j, p, "cell_stride", 1, 1000, &o->cell_stride);
  Read(j, p, "ray_end_margin_m", 0.0, 10.0, &o->ray_end_margin_m);
  Read(j, p, "lookahead_viewpoints", 1, 1000, &o->lookahead_viewpoints);
  Read(j, p, "blocked_fraction", 0.0, 1.0, &o->blocked_fraction);
  Read(j, p, "scanned_needs_observed", 0, 1, &o->scanned_needs_observed);
  if (o->score_occluded < o->score_initial) {  // ViewAnglePlanner requires occluded >= initial
    const char* key = j.contains("score_occluded") ? "score_occluded" : "score_initial";
    throw JsonPathError(JoinPath(p, key),
                        fmt::format("score_occluded {} must not be below score_initial {}",
                                    o->score_occluded, o->score_initial));
  }
}

void ReadView(const Json& j, ViewAdaptationOptions* o) {
  const Json& v = Section(j, "", "view");
  ReadViewAngle(Section(v, "view", "planner"), "view.planner", &o->planner);
  Read(v, "view", "max_dwell_s", 0.0, 1e4, &o->max_dwell_s);
  Read(v, "view", "max_offset_m", 0.0, 100.0, &o->max_offset_m);
  Read(v, "view", "offset_step_m", 1e-3, 100.0, &o->offset_step_m);
  Read(v, "view", "offset_clearance_m", 0.0, 10.0, &o->offset_clearance_m);
  Read(v, "view", "min_open_cells", 0, 1e9, &o->min_open_cells);
  Read(v, "view", "look_speed_m_s", 1e-3, 100.0, &o->look_speed_m_s);
}

// The mode from the flat `adapt` key and `view_adaptation` (SimOptionsToJson records both):
// adapt = false is kNominal and contradicts any other view_adaptation; adapt = true alone asks
// for the base's mode, or the default one when the base holds the nominal yaw.
void ReadAdaptation(const Json& j, ViewAdaptation* mode) {
  bool adapt = *mode != ViewAdaptation::kNominal;
  Read(j, "", "adapt", 0, 1, &adapt);
  if (!j.contains("view_adaptation")) {
    if (!adapt) {
      *mode = ViewAdaptation::kNominal;
    } else if (*mode == ViewAdaptation::kNominal) {
      *mode = ViewAdaptationOptions{}.adaptation;
    }
    return;
  }
  const std::string text = ReadString(j.at("view_adaptation"), "view_adaptation");
  try {
    *mode = ParseViewAdaptation(text);
  } catch (const std::invalid_argument&) {
    const std::string what = "'" + Printable(text) + "' is not one of nominal, yaw, yaw+position";
    throw JsonPathError("view_adaptation", what);
  }
  if (*mode != ViewAdaptation::kNominal && j.contains("adapt") && !adapt) {
    throw JsonPathError("view_adaptation",
                        fmt::format("'{}' contradicts adapt = false (no adaptation)", text));
  }
}

// The live map through VoxelMapOptionsFromJson, whose messages "KEY: what" become paths below
// `map`; then the conditions VoxelMap's constructor would refuse later.
void ReadMap(const Json& j, VoxelMapOptions* m) {
  if (!j.contains("map")) return;
  const Json& s = Section(j, "", "map");
  try {
    *m = VoxelMapOptionsFromJson(nlohmann::json(s), *m);
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    const size_t colon = what.find(": ");
    if (colon == std::string::npos) throw JsonPathError("map", what);
    throw JsonPathError("map." + what.substr(0, colon), what.substr(colon + 2));
  }
  const auto open = [](const char* key, double x, double lo, double hi) {
    if (!(x > lo && x < hi)) {
      throw JsonPathError(JoinPath("map", key), fmt::format("{} is not in ({}, {})", x, lo, hi));
    }
  };
  open("prob_hit", m->prob_hit, 0.5, 1.0);
  open("prob_miss", m->prob_miss, 0.0, 0.5);
  open("clamp_min", m->clamp_min, 0.0, 1.0);
  open("clamp_max", m->clamp_max, 0.0, 1.0);
  open("occupancy_threshold", m->occupancy_threshold, 0.0, 1.0);
  if (!(m->clamp_min < m->clamp_max)) {
    throw JsonPathError("map.clamp_max",
                        fmt::format("{} is not above clamp_min {}", m->clamp_max, m->clamp_min));
  }
}

// The `faults` section: the estimate's errors, the faults and the stale-data thresholds.
void ReadFaults(const Json& j, FaultOptions* f) {
  if (!j.contains("faults")) return;
  const Json& s = Section(j, "", "faults");
  const std::string p = "faults";
  EstimateOptions& e = f->estimate;
  Read(s, p, "position_noise_m", 0.0, 10.0, &e.position_noise_m);
  Read(s, p, "velocity_noise_m_s", 0.0, 10.0, &e.velocity_noise_m_s);
  Read(s, p, "yaw_noise_rad", 0.0, 3.15, &e.yaw_noise_rad);
  Read(s, p, "drift_m_per_sqrt_s", 0.0, 10.0, &e.drift_m_per_sqrt_s);
  Read(s, p, "jump_rate_hz", 0.0, 100.0, &e.jump_rate_hz);
  Read(s, p, "jump_std_m", 0.0, 10.0, &e.jump_std_m);
  Read(s, p, "imu_bias_m_s2", 0.0, 10.0, &e.imu_bias_m_s2);
  Read(s, p, "seed", 0, kMaxUint64, &f->seed);
  Read(s, p, "lidar_dropout_at_s", 0.0, 1e7, &f->lidar_dropout_at_s);
  Read(s, p, "lidar_dropout_s", 0.0, 1e7, &f->lidar_dropout_s);
  Read(s, p, "depth_dropout_at_s", 0.0, 1e7, &f->depth_dropout_at_s);
  Read(s, p, "depth_dropout_s", 0.0, 1e7, &f->depth_dropout_s);
  Read(s, p, "odom_lost_at_s", 0.0, 1e7, &f->odom_lost_at_s);
  Read(s, p, "odom_lost_s", 0.0, 1e7, &f->odom_lost_s);
  Read(s, p, "scan_stale_after_s", 1e-3, 1e4, &f->scan_stale_after_s);
  Read(s, p, "odom_stale_after_s", 1e-3, 1e4, &f->odom_stale_after_s);
  Read(s, p, "land_after_s", 1e-3, 1e4, &f->land_after_s);
  Read(s, p, "land_speed_m_s", 1e-3, 10.0, &f->land_speed_m_s);
  Read(s, p, "gust_accel_m_s2", 0.0, 100.0, &f->gust_accel_m_s2);
  Read(s, p, "gust_rate_hz", 0.0, 100.0, &f->gust_rate_hz);
  Read(s, p, "gust_duration_s", 1e-3, 1e4, &f->gust_duration_s);
  Read(s, p, "actuator_lag_s", 0.0, 10.0, &f->actuator_lag_s);
  Read(s, p, "person_speed_m_s", 0.0, 10.0, &f->person_speed_m_s);
  if (s.contains("person_size_m")) {
    std::vector<double> size;
    io_internal::ReadList(s, p, "person_size_m", 0.01, 10.0, &size);
    if (size.size() != 3) {
      throw JsonPathError("faults.person_size_m",
                          fmt::format("{} numbers, expected 3 (x, y, height)", size.size()));
    }
    f->person_size_m = Vec3(size[0], size[1], size[2]);
  }
  if (s.contains("person_path")) {
    const Json& path = s.at("person_path");
    if (!path.is_array()) throw JsonPathError("faults.person_path", "not an array");
    f->person_path.clear();
    for (size_t i = 0; i < path.size(); ++i) {
      const std::string at = fmt::format("faults.person_path[{}]", i);
      if (!path[i].is_array() || path[i].size() != 2) {
        throw JsonPathError(at, "not a point [x, y]");
      }
      f->person_path.emplace_back(ReadNumber(path[i][0], at + "[0]"),
                                  ReadNumber(path[i][1], at + "[1]"));
    }
  }
  Read(s, p, "person_yield_m", 0.0, 100.0, &f->person_yield_m);
}

// The `battery` section (docs/spec.md section 13.7).
void ReadBattery(const Json& j, BatteryOptions* b) {
  if (!j.contains("battery")) return;
  const Json& s = Section(j, "", "battery");
  const std::string p = "battery";
  Read(s, p, "capacity_s", 0.0, 1e6, &b->capacity_s);
  Read(s, p, "reserve", -1.0, 0.9, &b->reserve);
  Read(s, p, "climb_factor", 0.0, 10.0, &b->climb_factor);
  Read(s, p, "home_margin", 1.0, 10.0, &b->home_margin);
  Read(s, p, "check_hz", 1e-3, 1e3, &b->check_hz);
  Read(s, p, "swap_s", 0.0, 1e5, &b->swap_s);
}

// The keys a config may hold: those SimOptionsToJson writes, the faults section included.
Json KnownKeys() {
  Json known = SimOptionsToJson(SimOptions{});
  known["faults"] = FaultOptionsToJson(FaultOptions{});
  known["battery"] = BatteryOptionsToJson(BatteryOptions{});
  known["abort_at_s"] = 0.0;
  return known;
}

}  // namespace

SimOptions SimOptionsFromJson(const Json& j, const std::string& file, SimOptions o) {
  try {
    RequireObject(j, "(top level)");
    // Exactly the keys SimOptionsToJson writes: a typo must not silently do nothing.
    static const Json kKnown = KnownKeys();
    io_internal::RejectUnknownKeys(j, "", kKnown);
    SimSensorOptions& so = o.sensors;
    SimControlOptions& c = o.control;
    SimLimitOptions& l = o.limits;
    Read(j, "", "physics_hz", 1.0, 1e4, &c.physics_hz);
    Read(j, "", "control_hz", 1e-3, 1e4, &c.control_hz);
    Read(j, "", "lidar_hz", 1e-3, 1e4, &so.lidar_hz);
    Read(j, "", "field_hz", 1e-3, 1e4, &c.field_hz);
    Read(j, "", "record_hz", 1e-3, 1e4, &c.record_hz);
    Read(j, "", "lidar_horizontal_beams", 1, 1e5, &so.lidar_horizontal_beams);
    Read(j, "", "lidar_vertical_beams", 1, 1e4, &so.lidar_vertical_beams);
    Read(j, "", "depth_hz", 0.0, 1e4, &so.depth_hz);
    Read(j, "", "depth_width", 1, 1e4, &so.depth_width);
    Read(j, "", "depth_height", 1, 1e4, &so.depth_height);
    Read(j, "", "down_hz", 0.0, 1e4, &so.down_hz);
    Read(j, "", "down_rays", 1, 1e3, &so.down_rays);
    Read(j, "", "down_fov_deg", 0.1, 179.0, &so.down_fov_deg);
    Read(j, "", "down_range_m", 0.01, 1e3, &so.down_range_m);
    Read(j, "", "lidar_insert_range_m", -1.0, 1e4, &so.lidar_insert_range_m);
    Read(j, "", "uav_radius_m", 0.01, 5.0, &o.uav.radius_m);
    Read(j, "", "v_max", 1e-3, 100.0, &o.uav.v_max_m_s);
    Read(j, "", "a_max", 1e-3, 100.0, &o.uav.a_max_m_s2);
    Read(j, "", "yaw_rate_max", 1e-3, 100.0, &o.uav.yaw_rate_max_rad_s);
    Read(j, "", "reach_tolerance_m", 1e-3, 100.0, &c.reach_tolerance_m);
    Read(j, "", "yaw_tolerance_rad", 1e-3, 3.15, &c.yaw_tolerance_rad);
    Read(j, "", "replan_after_s", 1e-3, 1e6, &l.replan_after_s);
    Read(j, "", "give_up_after_s", 1e-3, 1e6, &l.give_up_after_s);
    Read(j, "", "max_duration_s", 1e-3, 1e7, &l.max_duration_s);
    Read(j, "", "first_viewpoint", 0, 2e9, &l.first_viewpoint);
    Read(j, "", "max_viewpoints", -2e9, 2e9, &l.max_viewpoints);  // < 0: all
    Read(j, "", "max_wall_time_s", 0.0, 1e7, &l.max_wall_time_s);
    Read(j, "", "abort_at_s", 0.0, 1e7, &l.abort_at_s);
    Read(j, "", "lidar_noise_std_m", 0.0, 1.0, &so.lidar_noise_std_m);
    Read(j, "", "noise_seed", 0, kMaxUint64, &so.noise_seed);
    ReadAdaptation(j, &o.view.adaptation);
    ReadView(j, &o.view);
    Read(j, "", "cell_size_m", 0.01, 1.0, &o.cell_size_m);
    Read(j, "", "guide_margin_m", 0.0, 5.0, &c.legs.guide_margin_m);
    Read(j, "", "static_planner", 0, 1, &c.legs.static_planner);
    Read(j, "", "static_sample_s", 1e-3, 10.0, &c.legs.static_sample_s);
    if (j.contains("execution")) {
      const std::string text = ReadString(j.at("execution"), "execution");
      try {
        c.execution = ParseExecutionMode(text);
      } catch (const std::invalid_argument&) {
        throw JsonPathError("execution", "'" + Printable(text) + "' is not one of stop, clusters");
      }
    }
    Read(j, "", "waypoint_tolerance_m", 0.0, 10.0, &c.legs.waypoint_tolerance_m);
    Read(j, "", "cluster_sample_s", 1e-3, 10.0, &c.legs.cluster_sample_s);
    Read(j, "", "visit_tolerance_m", 1e-3, 10.0, &c.clusters.visit_tolerance_m);
    Read(j, "", "visit_yaw_tolerance_deg", 1e-3, 180.0, &c.clusters.visit_yaw_tolerance_deg);
    Read(j, "", "capture_speed_max_m_s", 0.0, 100.0, &c.clusters.capture_speed_max_m_s);
    Read(j, "", "lateral_accel_m_s2", 1e-3, 100.0, &c.clusters.lateral_accel_m_s2);
    Read(j, "", "blocked_check_m", 0.0, 100.0, &c.clusters.blocked_check_m);
    Read(j, "", "miss_margin_m", 1e-3, 100.0, &c.clusters.miss_margin_m);
    const Json& mpc = Section(j, "", "mpc");
    Read(mpc, "mpc", "horizon", 1, 1000, &c.mpc.horizon);
    Read(mpc, "mpc", "safety_margin", 0.0, 5.0, &c.mpc.safety_margin);
    Read(mpc, "mpc", "obstacle_radius", 0.01, 100.0, &c.mpc.obstacle_radius);
    Read(mpc, "mpc", "position_weight", 0.0, 1e6, &c.mpc.position_weight);
    Read(mpc, "mpc", "velocity_weight", 0.0, 1e6, &c.mpc.velocity_weight);
    Read(mpc, "mpc", "input_weight", 1e-6, 1e6, &c.mpc.input_weight);
    const Json& follow = Section(j, "", "follow");
    Read(follow, "follow", "v_ref", 1e-3, 100.0, &c.follow.v_ref);
    Read(follow, "follow", "a_ref", 1e-3, 100.0, &c.follow.a_ref);
    ReadMap(j, &o.map);
    const Json& repair = Section(j, "", "repair");
    Read(repair, "repair", "enabled", 0, 1, &o.repair.enabled);
    Read(repair, "repair", "max_per_viewpoint", 0, 100, &o.repair.max_per_viewpoint);
    Read(repair, "repair", "min_cells", 1, 1e6, &o.repair.min_cells);
    Read(repair, "repair", "track_hz", 1e-3, 1e3, &o.repair.track_hz);
    Read(repair, "repair", "search_m", 1e-3, 100.0, &o.repair.search_m);
    Read(repair, "repair", "step_m", 0.01, 10.0, &o.repair.step_m);
    Read(repair, "repair", "clearance_m", 0.0, 10.0, &o.repair.clearance_m);
    Read(repair, "repair", "ray_margin_m", 0.0, 10.0, &o.repair.ray_margin_m);
    ReadFaults(j, &o.faults);
    ReadBattery(j, &o.battery);
  } catch (const JsonPathError& e) {
    throw InputError(fmt::format("{}: {}", file, e.what()));
  }
  try {
    ValidateSimOptions(o);
  } catch (const std::invalid_argument& e) {
    throw InputError(fmt::format("{}: {}", file, e.what()));
  }
  return o;
}

SimOptions LoadSimOptions(const std::string& path, const SimOptions& base) {
  if (path.empty()) return base;
  return SimOptionsFromJson(ParseJson(ReadFileText(path), path), path, base);
}

SimOptions ResumeOptionsOf(const Run& run, const std::string& run_file) {
  SimOptions o;
  if (run.settings.contains("sim")) {
    o = SimOptionsFromJson(run.settings.at("sim"), run_file + ": settings.sim");
  }
  o.limits.abort_at_s = 0.0;
  return o;
}

}  // namespace asip
