// The harness behind `asip bench occlusion`: scenarios with one unmapped box placed in front of
// an inspected wall, each flown three times over the same window of the plan (nominal view
// angle, adaptive view angle, adaptive angle and position), scored inside the occluded region
// (SPEC section 4: cells the window's nominal poses see in the reference map but not in the
// true world).
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "global/planner.h"
#include "sim/mission.h"

namespace asip {

struct OcclusionBenchOptions {
  int scenarios = 20;                          ///< valid scenarios to fly
  uint64_t seed = 1;                           ///< draws scenes, viewpoints and boxes
  std::vector<int> configs = {1, 2, 3, 4, 5};  ///< scene configurations drawn from
  int window = 3;  ///< viewpoints flown before and after the occluded one
  double box_side_min_m = 0.4, box_side_max_m = 2.0;      ///< footprint sides (SPEC obstacles) [m]
  double box_height_min_m = 0.5, box_height_max_m = 3.0;  ///< box heights (SPEC obstacles) [m]
  double wall_gap_min_m = 0.2, wall_gap_max_m = 1.0;      ///< gap between box and wall [m]
  double lateral_max_m = 0.6;          ///< box centre off the viewpoint's axis, up to [m]
  double viewpoint_clearance_m = 0.5;  ///< the box keeps this from every window viewpoint [m]
  double min_occluded_area_m2 = 0.05;  ///< a box hiding less "occludes nothing" [m^2]
  int max_attempts = 5000;             ///< drawn candidates before giving up
  int threads = 1;                     ///< scenarios flown at once (results do not depend on it)
  SimOptions sim;                      ///< the simulator's settings (adaptation set per mode)
  GlobalPlanOptions plan;              ///< the global planner's settings (method asip)
};

/// The three settings every scenario is flown with.
std::vector<ViewAdaptation> OcclusionModes();

/// The simulator options a scenario is flown with in `mode` (one of OcclusionModes()): `sim`
/// with its view adaptation set to `mode`, whatever the options ask for, and coverage repair off.
SimOptions OcclusionSimOptions(const SimOptions& sim, ViewAdaptation mode);

struct OcclusionFlight {
  double occluded_region_coverage = 0.0;  ///< seen area / occluded area
  double coverage = 0.0;                  ///< true-world coverage of the whole target [-]
  double window_coverage = 0.0;  ///< of the cells the window's nominal poses see (reference)
  double length_m = 0.0, duration_s = 0.0, min_clearance_m = 0.0;
  int collisions = 0, unreachable = 0, position_shifts = 0;
  double mean_decision_ms = 0.0;  ///< per view-angle decision [ms]
  /// The fraction of the occluded region that some yaw could have seen from this flight's own
  /// positions (each camera sample turned to 8 yaws 45 deg apart, which with a wider HFOV leave
  /// no bearing out): what turning alone could reach along the path flown [-].
  double any_yaw_bound = 0.0;
};

struct OcclusionScenario {
  int index = 0, config = 0;
  uint64_t scene_seed = 0;
  int viewpoint = 0;  ///< plan id of the viewpoint the box stands in front of
  Box box;
  double occluded_area_m2 = 0.0;
  std::vector<OcclusionFlight> flights;  ///< one per OcclusionModes() entry
  bool crashed = false;
  std::string error;
};

struct OcclusionBenchReport {
  std::vector<OcclusionScenario> scenarios;
  int excluded = 0;            ///< candidates left out, by reason below
  int excluded_overlap = 0;    ///< the box overlaps the target or other solids
  int excluded_nothing = 0;    ///< the box occludes (almost) nothing
  int excluded_viewpoint = 0;  ///< the box stands on a window viewpoint or the start
  int attempts = 0;
  double wall_time_s = 0.0;
};

/// Called after each scenario with (done, total, scenario).
using OcclusionProgress = std::function<void(int, int, const OcclusionScenario&)>;

/// Draws the scenarios (scene, viewpoint, box), then flies each in every mode.
/// @throws std::invalid_argument for bad counts, std::runtime_error when max_attempts draws
/// give fewer than `scenarios` valid ones.
OcclusionBenchReport RunOcclusionBench(const OcclusionBenchOptions& options,
                                       const OcclusionProgress& progress = {});

/// The scene (with its box and start), and the window plan of one scenario, as flown.
struct OcclusionSetup {
  Scene truth;
  Plan window;
};
OcclusionSetup BuildOcclusionSetup(const OcclusionBenchOptions& options,
                                   const OcclusionScenario& scenario);

}  // namespace asip
