// The mission simulator: closed-loop flight of a global plan in the true world, with the
// LiDAR and the live voxel map in the loop, the MPC tracking the plan's path at 10 Hz.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "sim/battery.h"
#include "sim/sim_options.h"
#include "sim/vehicle.h"
#include "world/plan.h"
#include "world/scene.h"
#include "world/solids.h"

namespace asip {

/// A resumption of an interrupted run (sim/resume.h).
struct ResumeRecord {
  double t = 0.0;           ///< mission time of the take-off [s]
  Vec3 p = Vec3::Zero();    ///< where it took off [m]
  int viewpoints_left = 0;  ///< plan viewpoints it had to fly
};

struct SimResult {
  /// settings (the plan's, plus "sim"), the plan, trajectory, visits, and metrics the
  /// simulator knows itself: duration_s, collisions, min_clearance_m, unreachable_viewpoints
  /// (array of {id, reason}), wall_time_s. Coverage and the rest are evaluation's job.
  Run run;
  std::vector<Unreachable> unreachable;
  int collisions = 0;            ///< entries into true clearance < the UAV radius, every step
  double min_clearance_m = 0.0;  ///< smallest true clearance over all physics steps [m]
  double sim_time_s = 0.0;       ///< simulated duration [s]
  double wall_time_s = 0.0;      ///< computation time [s]
  int mpc_solves = 0;
  int mpc_braking = 0;                ///< solves that ended in full braking
  int replans = 0;                    ///< legs re-planned on the live map
  int guard_brakes = 0;               ///< steps where the safety guard overrode the MPC
  int static_plans = 0;               ///< B-spline optimisations of leg guides
  int static_fallbacks = 0;           ///< of which the guide polyline was flown instead
  int view_decisions = 0;             ///< view-angle decisions taken
  int view_adapted = 0;               ///< of which turned away from the nominal yaw
  double view_decision_time_s = 0.0;  ///< their total computation time [s]
  int direct_tracking = 0;            ///< control periods tracked without the MPC (it kept braking)
  int position_shifts = 0;            ///< bounded position shifts flown (yaw+position adaptation)
  bool timed_out = false;             ///< max_duration_s or max_wall_time_s reached
  int cluster_plans = 0;              ///< cluster trajectories planned (cluster flight)
  int motion_replans = 0;             ///< of which re-planned in motion for a blocked path
  int handovers = 0;                  ///< viewpoints flown to as stop-mode legs in cluster flight
  std::vector<double> replan_times_s;  ///< computation time of each plan made in motion [s]
  /// Viewpoints that coverage repair inserted, in the order they were planned.
  std::vector<Replacement> replacements;
  std::string stop_reason;   ///< why the mission ended early (a landing); "" for none
  int link_holds = 0;        ///< brake-and-hold episodes on stale scans or odometry
  double link_hold_s = 0.0;  ///< time spent in them (holding or landing) [s]
  BatteryLog battery;        ///< the sorties flown with the battery (off without one)
  /// Least distance from the true UAV position to the walking person [m]; infinity: none.
  double min_person_distance_m = std::numeric_limits<double>::infinity();
  std::vector<ResumeRecord> resumes;  ///< the resumptions, in order (none: one flight)
};

/// The options flown with: the view-angle planner scores the plan's own cells with the plan's
/// camera (and cell size) when the plan records them.
SimOptions WithPlanCamera(const SimOptions& given, const Plan& plan);

/// The run's settings (the plan's, the UAV radius, the mode, "sim"), its plan and the metrics
/// the simulator knows itself, from r's fields.
void RecordRun(const Plan& plan, const SimOptions& options, SimResult* r);

/// Distance from p to the true world's walls (full-height prisms) and obstacle boxes, 0 below
/// the floor or above the ceiling [m].
double TrueClearance(const Scene& truth, const Solids& solids, const Vec3& p);

/// Flies `plan` in `truth` (walls and hidden obstacles). The map starts seeded with the
/// reference walls; obstacles become known only through the LiDAR. Viewpoints are taken in
/// plan order; one that the live map shows inside or too near an obstacle, or toward which
/// no progress is made for give_up_after_s, is skipped and listed with its reason.
/// @throws std::invalid_argument for non-positive rates or limits.
SimResult RunMission(const Scene& truth, const Plan& plan, const SimOptions& options = {});

/// Flies `plan` over the reference scene (its walls; listed obstacles are not used) with
/// `vehicle`, whose state and scans are all the flight logic sees: the same logic as
/// RunMission, for a vehicle outside the simulator (a ROS link). The true world is the
/// vehicle's business: the result's collisions and min_clearance_m are 0.
/// @throws std::invalid_argument for non-positive rates or limits.
SimResult FlyMission(const Scene& reference, const Plan& plan, const SimOptions& options,
                     Vehicle* vehicle);

}  // namespace asip
