// The harness behind `asip bench missions` and `asip bench soak`: closed-loop missions on
// generated scenes with hidden obstacles (generate -> plan -> simulate -> evaluate), in parallel
// threads, with per-mission figures and totals (collisions, clearance, crashes, hangs).
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "global/planner.h"
#include "sim/faults.h"
#include "sim/mission.h"

namespace asip {

struct MissionBenchOptions {
  std::vector<int> configs = {1, 2, 3, 4, 5};  ///< scene configurations (SPEC section 5)
  int instances = 10;  ///< scenes per configuration (missions: fixed grid configs x instances)
  uint64_t seed = 1;   ///< instance i uses seed + i; the soak draws everything from it
  int obstacles = 5;   ///< hidden boxes per scene (fixed grid)
  int threads = 1;     ///< missions flown at once (results do not depend on it)
  SimOptions sim;      ///< the simulator's settings for every mission
  /// Missions: every scene flown once per mode, side by side; empty: sim's mode only.
  std::vector<ExecutionMode> executions;
  GlobalPlanOptions plan;  ///< the global planner's settings (method asip)

  /// Soak: `missions` > 0 replaces the grid by that many randomized missions: a config drawn
  /// from `configs`, a scene seed, 0..max_obstacles boxes, LiDAR range noise of 0 or
  /// noise_std_m, and `window_viewpoints` consecutive viewpoints from a random one of the plan.
  int missions = 0;
  int max_obstacles = 8;                ///< soak: most hidden boxes per scene
  double noise_std_m = 0.02;            ///< soak: range noise of the noisy missions [m]
  int window_viewpoints = 20;           ///< soak: viewpoints flown per mission (<= 0: all)
  double mission_wall_limit_s = 600.0;  ///< a mission computing longer than this is a hang [s]
  bool keep_runs =
      false;  ///< keep each mission's plan and run (with timings omitted) in its sample
  /// Soak: per mission a random draw of the faults (soak_faults.h) from a stream of its own,
  /// so that the missions are those of the soak without faults on the same seed.
  bool faults = false;
  /// Each mission is also flown aborted at a random point (a share of its duration uniform in
  /// [0.1, 0.9], from a stream of its own) and resumed (sim/resume.h): the resumed run's
  /// coverage against the whole flight's.
  bool abort_resume = false;
};

/// One mission's figures.
struct MissionSample {
  int index = 0;  ///< position in the run (missions are numbered before they are flown)
  int config = 0;
  uint64_t scene_seed = 0;
  int obstacles = 0;
  double noise_std_m = 0.0;
  ExecutionMode execution = ExecutionMode::kClusters;  ///< how the plan was flown
  int first_viewpoint = 0;
  int viewpoints_flown = 0;  ///< viewpoints the mission was asked to fly
  int visited = 0;           ///< reached within tolerance
  int unreachable = 0;       ///< skipped, each with a reason
  double coverage = 0.0;     ///< true-world coverage of the whole target (SPEC section 4)
  double occluded_region_coverage = -1.0;  ///< -1: nothing occluded
  double length_m = 0.0, duration_s = 0.0, min_clearance_m = 0.0;
  int collisions = 0;
  bool hang = false;         ///< simulated or wall-clock time limit reached
  bool crashed = false;      ///< an exception escaped planning, flight or evaluation
  std::string error;         ///< the exception's message
  double wall_time_s = 0.0;  ///< plan + flight + evaluation [s]
  double sim_time_s = 0.0;
  double v_max_m_s = 1.0;  ///< the UAV's speed limit [m/s]
  /// The plan's time-optimal fly-through under v_max, a_max and yaw_rate_max, viewpoints and
  /// corners rounded within 0.1 m (EstimateFlightTime, kFlyThrough) [s].
  double limit_s = 0.0;
  int handovers = 0;                   ///< viewpoints flown to as stop-mode legs in cluster flight
  int motion_replans = 0;              ///< cluster paths re-planned in motion for a blocked path
  std::vector<double> replan_times_s;  ///< computation time of each plan made in motion [s]
  std::vector<std::string> reasons;    ///< "id: reason" of each unreachable viewpoint
  std::optional<Run> run;  ///< with keep_runs: the run (its plan inside), timings omitted
  /// With faults: the faults drawn (names, and the options flown), and how the mission ended.
  std::vector<std::string> fault_names;
  FaultOptions faults;
  double person_from = -1.0, person_to = -1.0;  ///< the person's path, as drawn (-1: none)
  /// "completed", "landed", "timed out" or "crashed".
  std::string outcome;
  std::string stop_reason;   ///< why it ended early (a landing); "" for none
  int link_holds = 0;        ///< brake-and-hold episodes on stale scans or odometry
  double link_hold_s = 0.0;  ///< time spent in them [s]
  /// Least distance from the true UAV position to the walking person's box; -1: no person [m].
  double min_person_distance_m = -1.0;
  /// On a battery (a plan with sorties, or the options' battery; sim/battery.h): the sorties
  /// flown, the early returns, whether it ran flat, the longest sortie and the capacity.
  bool battery = false;
  int sorties = 0, early_returns = 0, battery_deaths = 0;
  double max_sortie_s = 0.0, battery_capacity_s = 0.0;  ///< [s]
  /// With abort_resume: when the abort came, the aborted flight's coverage, and the resumed
  /// run's coverage, collisions and viewpoints left unvisited; abort_at_s < 0: not flown.
  double abort_at_s = -1.0;
  double aborted_coverage = 0.0, resumed_coverage = 0.0;
  int resumed_collisions = 0, resumed_unreachable = 0;
};

struct MissionBenchReport {
  std::vector<MissionSample> samples;  ///< in mission order
  int collisions = 0, crashes = 0, hangs = 0, unreachable = 0, visited = 0;
  int unaccounted = 0;  ///< viewpoints neither visited nor listed (must be 0)
  double min_clearance_m = 0.0;
  /// Missions per outcome ("completed", "landed", "timed out", "crashed").
  std::map<std::string, int> outcomes;
  double wall_time_s = 0.0;  ///< whole run [s]
  double sim_time_s = 0.0;   ///< sum over missions [s]
};

/// Called after each mission with (done, total, sample); from the worker threads, serialised.
using MissionProgress = std::function<void(int, int, const MissionSample&)>;

/// The missions the options describe, in order, before flying (configs, seeds, obstacles,
/// noise, windows): the same list for any thread count.
std::vector<MissionSample> PlanMissionList(const MissionBenchOptions& options);

/// Flies every mission; sample i depends only on the options and i.
/// @throws std::invalid_argument for bad counts.
MissionBenchReport RunMissionBench(const MissionBenchOptions& options,
                                   const MissionProgress& progress = {});

}  // namespace asip
