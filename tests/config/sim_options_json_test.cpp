// The simulator's config file: SimOptionsToJson's record reads back to the same record (so a
// run's settings.sim can be fed back), absent keys keep the base, and bad files give one-line
// errors naming the file and the JSON path.
#include "config/sim_options_json.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "config/plan_options_json.h"
#include "formats/json_util.h"
#include "testing/errors.h"

namespace asip {
namespace {

using Json = nlohmann::ordered_json;

std::string ErrorOf(const std::string& text, const SimOptions& base = {}) {
  return test::OneLineErrorText<InputError>(
      [&] { SimOptionsFromJson(Json::parse(text), "cfg.json", base); });
}

Json RoundTrip(const SimOptions& o) {
  const Json text = Json::parse(SimOptionsToJson(o).dump());  // through the file's text
  return SimOptionsToJson(SimOptionsFromJson(text, "cfg.json"));
}

// Every field that SimOptionsToJson records, changed from its default.
SimOptions Modified() {
  SimOptions o;
  o.control.physics_hz = 40, o.control.control_hz = 8, o.sensors.lidar_hz = 12,
  o.control.field_hz = 4, o.control.record_hz = 20;
  o.sensors.lidar_horizontal_beams = 120, o.sensors.lidar_vertical_beams = 8;
  o.sensors.depth_hz = 2.5, o.sensors.depth_width = 16, o.sensors.depth_height = 12;
  o.sensors.down_hz = 5, o.sensors.down_rays = 6, o.sensors.down_fov_deg = 45,
  o.sensors.down_range_m = 6;
  o.sensors.lidar_insert_range_m = 12, o.uav.radius_m = 0.25;
  o.uav.v_max_m_s = 1.5, o.uav.a_max_m_s2 = 2, o.uav.yaw_rate_max_rad_s = 1.2;
  o.control.reach_tolerance_m = 0.25, o.control.yaw_tolerance_rad = 0.15;
  o.limits.replan_after_s = 4, o.limits.give_up_after_s = 12, o.limits.max_duration_s = 3600;
  o.limits.first_viewpoint = 3, o.limits.max_viewpoints = 7, o.limits.max_wall_time_s = 60;
  o.sensors.lidar_noise_std_m = 0.02,
  o.sensors.noise_seed = 18446744073709551615ull;  // the largest seed
  o.view.adaptation = ViewAdaptation::kNominal;    // recorded as adapt false, "nominal"
  ViewAngleOptions& p = o.view.planner;
  p.score_initial = 2, p.score_occluded = 40, p.score_scanned = 0.1, p.candidates = 180;
  p.update_hz = 4, p.yaw_rate_max = 0.9, p.min_score = 10, p.min_gain = 1.1, p.cell_stride = 3;
  p.ray_end_margin_m = 0.1, p.lookahead_viewpoints = 2, p.blocked_fraction = 0.05;
  p.scanned_needs_observed = false;
  o.view.max_dwell_s = 3, o.view.max_offset_m = 0.8, o.view.offset_step_m = 0.4;
  o.view.offset_clearance_m = 0.3, o.view.min_open_cells = 4, o.view.look_speed_m_s = 0.4;
  o.cell_size_m = 0.05, o.control.legs.guide_margin_m = 0.2, o.control.legs.static_planner = false;
  o.control.legs.static_sample_s = 0.05;
  o.control.mpc.horizon = 15, o.control.mpc.safety_margin = 0.15, o.control.mpc.obstacle_radius = 2;
  o.control.mpc.position_weight = 2, o.control.mpc.velocity_weight = 0.5,
  o.control.mpc.input_weight = 0.2;
  o.control.follow.v_ref = 0.8, o.control.follow.a_ref = 0.5;
  o.control.execution = ExecutionMode::kStop, o.control.legs.waypoint_tolerance_m = 0.15;
  o.control.legs.cluster_sample_s = 0.04;
  ClusterFlightOptions& k = o.control.clusters;
  k.visit_tolerance_m = 0.25, k.visit_yaw_tolerance_deg = 4, k.capture_speed_max_m_s = 0.5;
  k.lateral_accel_m_s2 = 0.7, k.blocked_check_m = 2.5, k.miss_margin_m = 0.6;
  o.map.resolution_m = 0.2, o.map.prob_hit = 0.8, o.map.prob_miss = 0.3;
  o.map.clamp_min = 0.1, o.map.clamp_max = 0.95, o.map.occupancy_threshold = 0.6;
  o.map.insert_max_range_m = 5, o.map.max_voxels = 1'000'000;
  o.repair.enabled = false, o.repair.max_per_viewpoint = 2, o.repair.min_cells = 12;
  o.repair.track_hz = 4, o.repair.search_m = 1.5, o.repair.step_m = 0.3;
  o.repair.clearance_m = 0.1, o.repair.ray_margin_m = 0.2;
  return o;
}

// The JSON paths of the leaves of a that equal b's.
void SameLeaves(const Json& a, const Json& b, const std::string& path,
                std::vector<std::string>* same) {
  if (a.is_object()) {
    for (const auto& [key, value] : a.items()) {
      SameLeaves(value, b.at(key), JoinPath(path, key), same);
    }
  } else if (a == b) {
    same->push_back(path);
  }
}

TEST(SimOptionsJson, DefaultsRoundTrip) {
  EXPECT_EQ(RoundTrip(SimOptions{}), SimOptionsToJson(SimOptions{}));
  EXPECT_EQ(SimOptionsToJson(LoadSimOptions("")), SimOptionsToJson(SimOptions{}));
  EXPECT_EQ(SimOptionsToJson(SimOptionsFromJson(Json::object(), "cfg.json")),
            SimOptionsToJson(SimOptions{}));
}

TEST(SimOptionsJson, ModifiedRoundTripCoversEveryKey) {
  const SimOptions o = Modified();
  // The test changes every recorded key, so a key the reader skips cannot pass unnoticed.
  std::vector<std::string> same;
  SameLeaves(SimOptionsToJson(o), SimOptionsToJson(SimOptions{}), "", &same);
  EXPECT_TRUE(same.empty()) << "not changed by Modified(): " << same.front();
  EXPECT_EQ(RoundTrip(o), SimOptionsToJson(o));
  const SimOptions back = SimOptionsFromJson(SimOptionsToJson(o), "cfg.json");
  EXPECT_EQ(back.sensors.noise_seed, 18446744073709551615ull);
  EXPECT_FALSE(back.view.adaptation != ViewAdaptation::kNominal);
  EXPECT_EQ(back.view.adaptation, ViewAdaptation::kNominal);
}

TEST(SimOptionsJson, EveryAdaptationRoundTrips) {
  for (bool adapt : {true, false}) {
    for (ViewAdaptation mode :
         {ViewAdaptation::kNominal, ViewAdaptation::kYaw, ViewAdaptation::kYawAndPosition}) {
      SimOptions o;
      o.view.adaptation = adapt ? mode : ViewAdaptation::kNominal;
      EXPECT_EQ(RoundTrip(o), SimOptionsToJson(o)) << adapt << " " << ToString(mode);
      const SimOptions back = SimOptionsFromJson(SimOptionsToJson(o), "cfg.json");
      EXPECT_EQ(back.view.adaptation, o.view.adaptation);
    }
  }
}

TEST(SimOptionsJson, NestedKeyOverridesOnlyItself) {
  const SimOptions o =
      SimOptionsFromJson(Json::parse(R"({"view": {"planner": {"min_score": 5}}})"), "cfg.json");
  EXPECT_EQ(o.view.planner.min_score, 5.0);
  Json expected = SimOptionsToJson(SimOptions{});
  expected["view"]["planner"]["min_score"] = 5.0;
  EXPECT_EQ(SimOptionsToJson(o), expected);
}

TEST(SimOptionsJson, AbsentKeysKeepTheBase) {
  SimOptions base;
  base.uav.a_max_m_s2 = 3.0;
  base.view.adaptation = ViewAdaptation::kNominal;
  const SimOptions o = SimOptionsFromJson(
      Json::parse(R"({"v_max": 2, "view_adaptation": "yaw+position"})"), "cfg.json", base);
  EXPECT_EQ(o.uav.v_max_m_s, 2.0);
  EXPECT_EQ(o.uav.a_max_m_s2, 3.0);
  EXPECT_EQ(o.view.adaptation, ViewAdaptation::kYawAndPosition);  // the mode sets adapt
}

TEST(SimOptionsJson, ErrorsNameTheFileAndPath) {
  // wrong types
  EXPECT_EQ(ErrorOf(R"({"v_max": "fast"})"), "cfg.json: v_max: expected a number, got a string");
  EXPECT_EQ(ErrorOf(R"({"view": {"planner": {"scanned_needs_observed": 1}}})"),
            "cfg.json: view.planner.scanned_needs_observed: expected true or false, got a number");
  EXPECT_EQ(ErrorOf(R"({"mpc": {"horizon": 2.5}})"), "cfg.json: mpc.horizon: expected an integer");
  EXPECT_EQ(ErrorOf(R"({"noise_seed": 1.5})"), "cfg.json: noise_seed: expected an integer");
  EXPECT_EQ(ErrorOf(R"({"map": {"prob_hit": "high"}})"), "cfg.json: map.prob_hit: not a number");
  // out of range
  EXPECT_EQ(ErrorOf(R"({"mpc": {"horizon": 0}})"), "cfg.json: mpc.horizon: 0 is outside [1, 1000]");
  EXPECT_EQ(ErrorOf(R"({"physics_hz": -50})"), "cfg.json: physics_hz: -50 is outside [1, 10000]");
  EXPECT_EQ(ErrorOf(R"({"view": {"planner": {"candidates": 2}}})"),
            "cfg.json: view.planner.candidates: 2 is outside [4, 36000]");
  EXPECT_EQ(ErrorOf(R"({"map": {"prob_hit": 2}})"),
            "cfg.json: map.prob_hit: 2 is outside [0.5, 1]");
  EXPECT_EQ(ErrorOf(R"({"map": {"prob_hit": 0.5}})"),
            "cfg.json: map.prob_hit: 0.5 is not in (0.5, 1)");
  EXPECT_EQ(ErrorOf(R"({"map": {"clamp_min": 0.9, "clamp_max": 0.8}})"),
            "cfg.json: map.clamp_max: 0.8 is not above clamp_min 0.9");
  EXPECT_EQ(ErrorOf(R"({"view": {"planner": {"score_initial": 50}}})"),
            "cfg.json: view.planner.score_initial: score_occluded 30 must not be below "
            "score_initial 50");
  EXPECT_EQ(ErrorOf(R"({"noise_seed": -1})"),
            "cfg.json: noise_seed: -1 is outside [0, 1.8446744073709552e+19]");
  // unknown keys, at any depth
  EXPECT_EQ(ErrorOf(R"({"view": {"planner": {"min_scor": 5}}})"),
            "cfg.json: view.planner.min_scor: unknown key (did you mean 'min_score'?)");
  EXPECT_EQ(ErrorOf(R"({"map": {"resolution": 0.2}})"),
            "cfg.json: map.resolution: unknown key (did you mean 'resolution_m'?)");
  EXPECT_EQ(ErrorOf(R"({"follow": {"speed": 1}})"),
            "cfg.json: follow.speed: unknown key (expected one of: v_ref, a_ref)");
  EXPECT_EQ(ErrorOf(R"({"sim": {}})")
                .rfind("cfg.json: sim: unknown key (expected one of: "
                       "physics_hz, control_hz, ",
                       0),
            0u);
  // the view adaptation
  EXPECT_EQ(ErrorOf(R"({"view_adaptation": "yaw+pos"})"),
            "cfg.json: view_adaptation: 'yaw+pos' is not one of nominal, yaw, yaw+position");
  EXPECT_EQ(ErrorOf(R"({"view_adaptation": 1})"),
            "cfg.json: view_adaptation: expected a string, got a number");
  EXPECT_EQ(ErrorOf(R"({"adapt": false, "view_adaptation": "yaw"})"),
            "cfg.json: view_adaptation: 'yaw' contradicts adapt = false (no adaptation)");
  // the execution mode and the cluster flight's tolerances
  EXPECT_EQ(ErrorOf(R"({"execution": "fly"})"),
            "cfg.json: execution: 'fly' is not one of stop, clusters");
  EXPECT_EQ(ErrorOf(R"({"execution": true})"),
            "cfg.json: execution: expected a string, got a boolean");
  EXPECT_EQ(
      ErrorOf(R"({"visit_yaw_tolerance_deg": 0})").rfind("cfg.json: visit_yaw_tolerance_deg: ", 0),
      0u);
  // sections that are not objects
  EXPECT_EQ(ErrorOf(R"({"mpc": [1]})"), "cfg.json: mpc: expected an object, got an array");
  EXPECT_EQ(ErrorOf(R"({"view": {"planner": 3}})"),
            "cfg.json: view.planner: expected an object, got a number");
  EXPECT_EQ(ErrorOf(R"({"map": null})"), "cfg.json: map: expected an object, got null");
  EXPECT_EQ(ErrorOf("[]"), "cfg.json: (top level): expected an object, got an array");
}

// Every key of the faults section changed from its default.
FaultOptions ModifiedFaults() {
  FaultOptions f;
  EstimateOptions& e = f.estimate;
  e.position_noise_m = 0.01, e.velocity_noise_m_s = 0.02, e.yaw_noise_rad = 0.005;
  e.drift_m_per_sqrt_s = 0.004, e.jump_rate_hz = 0.05, e.jump_std_m = 0.03;
  e.imu_bias_m_s2 = 0.01;
  f.seed = 18446744073709551615ull;
  f.lidar_dropout_at_s = 3, f.lidar_dropout_s = 1.5, f.depth_dropout_at_s = 4;
  f.depth_dropout_s = 2, f.odom_lost_at_s = 7, f.odom_lost_s = 0.8;
  f.scan_stale_after_s = 0.4, f.odom_stale_after_s = 0.25, f.land_after_s = 4;
  f.land_speed_m_s = 0.2, f.gust_accel_m_s2 = 0.5, f.gust_rate_hz = 0.3, f.gust_duration_s = 1.5;
  f.actuator_lag_s = 0.08, f.person_speed_m_s = 1.2, f.person_size_m = Vec3(0.4, 0.6, 1.7);
  f.person_path = {Vec2(1, 2), Vec2(5, 2.5)}, f.person_yield_m = 0.8;
  return f;
}

TEST(SimOptionsJson, FaultsRoundTripAndAreRecordedOnlyWhenSet) {
  EXPECT_FALSE(SimOptionsToJson(SimOptions{}).contains("faults"));
  SimOptions o;
  o.faults = ModifiedFaults();
  const Json j = SimOptionsToJson(o);
  ASSERT_TRUE(j.contains("faults"));
  std::vector<std::string> same;
  SameLeaves(j.at("faults"), FaultOptionsToJson(FaultOptions{}), "faults", &same);
  EXPECT_TRUE(same.empty()) << "not changed by ModifiedFaults(): " << same.front();
  EXPECT_EQ(RoundTrip(o), j);
  const SimOptions back = SimOptionsFromJson(
      Json::parse(R"({"faults": {"lidar_dropout_s": 2, "person_path": [[1, 2], [3, 4]]}})"),
      "cfg.json");
  EXPECT_EQ(back.faults.lidar_dropout_s, 2.0);
  ASSERT_EQ(back.faults.person_path.size(), 2u);
  EXPECT_EQ(back.faults.person_path[1], Vec2(3, 4));
  EXPECT_EQ(back.faults.scan_stale_after_s, 0.3);  // absent keys keep their defaults
}

TEST(SimOptionsJson, FaultErrorsNameTheFileAndPath) {
  EXPECT_EQ(ErrorOf(R"({"faults": {"lidar_dropout_s": -1}})"),
            "cfg.json: faults.lidar_dropout_s: -1 is outside [0, 10000000]");
  EXPECT_EQ(ErrorOf(R"({"faults": {"scan_stale_after_s": 0}})"),
            "cfg.json: faults.scan_stale_after_s: 0 is outside [0.001, 10000]");
  EXPECT_EQ(ErrorOf(R"({"faults": {"person_size_m": [1, 2]}})"),
            "cfg.json: faults.person_size_m: 2 numbers, expected 3 (x, y, height)");
  EXPECT_EQ(ErrorOf(R"({"faults": {"person_path": 3}})"),
            "cfg.json: faults.person_path: not an array");
  EXPECT_EQ(ErrorOf(R"({"faults": {"person_path": [[1, 2], [3]]}})"),
            "cfg.json: faults.person_path[1]: not a point [x, y]");
  EXPECT_EQ(ErrorOf(R"({"faults": {"gust": 1}})")
                .rfind("cfg.json: faults.gust: unknown key (expected one of: ", 0),
            0u);
  EXPECT_EQ(ErrorOf(R"({"faults": {"wind_accel": 1}})").rfind("cfg.json: faults.wind_accel: ", 0),
            0u);
  EXPECT_EQ(ErrorOf(R"({"faults": []})"), "cfg.json: faults: expected an object, got an array");
}

TEST(SimOptionsJson, BatteryRoundTripsAndIsRecordedOnlyWhenSet) {
  EXPECT_FALSE(SimOptionsToJson(SimOptions{}).contains("battery"));
  SimOptions o;
  o.battery.capacity_s = 300, o.battery.reserve = 0.25, o.battery.climb_factor = 0.08;
  o.battery.home_margin = 1.5, o.battery.check_hz = 2, o.battery.swap_s = 90;
  const Json j = SimOptionsToJson(o);
  ASSERT_TRUE(j.contains("battery"));
  std::vector<std::string> same;
  SameLeaves(j.at("battery"), BatteryOptionsToJson(BatteryOptions{}), "battery", &same);
  EXPECT_TRUE(same.empty()) << "not changed: " << same.front();
  EXPECT_EQ(RoundTrip(o), j);
  const SimOptions back =
      SimOptionsFromJson(Json::parse(R"({"battery": {"capacity_s": 240}})"), "cfg.json");
  EXPECT_EQ(back.battery.capacity_s, 240.0);
  EXPECT_EQ(back.battery.reserve, -1.0);  // absent keys keep their defaults
  EXPECT_EQ(back.battery.swap_s, 120.0);
}

TEST(SimOptionsJson, BatteryErrorsNameTheFileAndPath) {
  EXPECT_EQ(ErrorOf(R"({"battery": {"capacity_s": -1}})"),
            "cfg.json: battery.capacity_s: -1 is outside [0, 1000000]");
  EXPECT_EQ(ErrorOf(R"({"battery": {"reserve": 0.95}})"),
            "cfg.json: battery.reserve: 0.95 is outside [-1, 0.9]");
  EXPECT_EQ(ErrorOf(R"({"battery": {"home_margin": 0.9}})"),
            "cfg.json: battery.home_margin: 0.9 is outside [1, 10]");
  EXPECT_EQ(ErrorOf(R"({"battery": {"check_hz": 0}})"),
            "cfg.json: battery.check_hz: 0 is outside [0.001, 1000]");
  EXPECT_EQ(ErrorOf(R"({"battery": {"capacity": 300}})"),
            "cfg.json: battery.capacity: unknown key (did you mean 'capacity_s'?)");
  EXPECT_EQ(ErrorOf(R"({"battery": 300})"), "cfg.json: battery: expected an object, got a number");
}

TEST(SimOptionsJson, TheAbortIsRecordedOnlyWhenSetAndDroppedForAResume) {
  EXPECT_FALSE(SimOptionsToJson(SimOptions{}).contains("abort_at_s"));
  SimOptions o;
  o.limits.abort_at_s = 42.5;
  const Json j = SimOptionsToJson(o);
  EXPECT_EQ(j.at("abort_at_s"), 42.5);
  EXPECT_EQ(RoundTrip(o), j);
  EXPECT_EQ(ErrorOf(R"({"abort_at_s": -1})"), "cfg.json: abort_at_s: -1 is outside [0, 10000000]");
  // A resumed run flies with the interrupted one's options, without its abort.
  o.uav.v_max_m_s = 0.7;
  asip::Run run;
  run.settings["sim"] = j;
  run.settings["sim"]["v_max"] = 0.7;
  const SimOptions resumed = ResumeOptionsOf(run, "cut.json");
  EXPECT_EQ(resumed.limits.abort_at_s, 0.0);
  EXPECT_EQ(resumed.uav.v_max_m_s, 0.7);
  EXPECT_EQ(SimOptionsToJson(ResumeOptionsOf(asip::Run{}, "cut.json")),
            SimOptionsToJson(SimOptions{}));
  run.settings["sim"]["v_mx"] = 1;
  EXPECT_EQ(test::OneLineErrorText<InputError>([&] { ResumeOptionsOf(run, "cut.json"); }),
            "cut.json: settings.sim: v_mx: unknown key (did you mean 'v_max'?)");
  // A config file over the resumed run's options keeps what it does not set.
  EXPECT_EQ(LoadSimOptions("", resumed).uav.v_max_m_s, 0.7);
}

TEST(SimOptionsJson, ValidateSimOptionsBecomesAnInputError) {
  SimOptions base;
  base.uav.v_max_m_s = -1;  // beyond what a file can set
  EXPECT_EQ(ErrorOf("{}", base),
            "cfg.json: simulate: rates, limits and tolerances must be positive");
}

TEST(SimOptionsJson, LoadNamesTheMissingFile) {
  EXPECT_EQ(test::ErrorText<InputError>([] { LoadSimOptions("/nonexistent/sim.json"); }),
            "/nonexistent/sim.json: no such file");
}

// The readers' shared helpers take 64-bit integers exactly (the plan's seeds too).
TEST(OptionsJsonHelpers, SixtyFourBitIntegers) {
  const GlobalPlanOptions o =
      PlanOptionsFromJson(Json::parse(R"({"asip": {"seed": 3000000000}})"), "p.json");
  EXPECT_EQ(o.asip.seed, 3000000000u);
  EXPECT_EQ(test::ErrorText<InputError>([] {
              PlanOptionsFromJson(Json::parse(R"({"asip": {"tsp_iterations": -2}})"), "p.json");
            }),
            "p.json: asip.tsp_iterations: -2 is outside [-1, 1000000000000]");
}

}  // namespace
}  // namespace asip
