// The mission simulator: closed-loop flight of a global plan in the true world, with the
// LiDAR and the live voxel map in the loop, the MPC tracking the plan's path at 10 Hz.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "local/mpc.h"
#include "sensing/lidar.h"
#include "sensing/voxel_map.h"
#include "sim/map_field.h"
#include "sim/path_follow.h"
#include "sim/view_adaptation.h"
#include "world/plan.h"
#include "world/scene.h"

namespace asip {

struct SimOptions {
  double physics_hz = 50.0;         ///< double-integrator integration rate [Hz]
  double control_hz = 10.0;         ///< MPC rate; its step is the MPC dt [Hz]
  double lidar_hz = 10.0;           ///< LiDAR scans inserted into the map [Hz]
  double field_hz = 5.0;            ///< distance window recomputations [Hz]
  double record_hz = 10.0;          ///< trajectory samples written to the run [Hz]
  int lidar_horizontal_beams = 90;  ///< beams per ring (reduced from the Mid-360's for speed)
  int lidar_vertical_beams = 16;    ///< rings between the model's elevation limits
  double depth_hz = 5.0;            ///< depth camera frames into the map; 0: no depth camera [Hz]
  int depth_width = 32;             ///< depth image columns (rays across the camera's HFOV)
  int depth_height = 24;            ///< depth image rows (rays across the VFOV)
  /// Downward range sensor (a small ToF array under the UAV, as on optical-flow modules): the
  /// LiDAR's lowest ring is 7 degrees below the horizon and the camera looks level, so without
  /// it a box top under the UAV stays unseen and a descent lands on it. 0: none [Hz]
  double down_hz = 10.0;
  int down_rays = 8;                   ///< rays per side of the down sensor's square pattern
  double down_fov_deg = 60.0;          ///< the down sensor's field of view on each axis [deg]
  double down_range_m = 8.0;           ///< the down sensor's farthest return [m]
  double lidar_insert_range_m = 10.0;  ///< returns beyond it are inserted as free up to it [m]
  double uav_radius_m = 0.3;           ///< clearance below which a step is a collision [m]
  double v_max = 1.0;                  ///< speed limit [m/s]
  double a_max = 1.0;                  ///< acceleration limit per axis [m/s^2]
  double yaw_rate_max = 0.8;           ///< yaw rate limit [rad/s]
  double reach_tolerance_m = 0.3;      ///< a viewpoint is reached within this distance [m]
  double yaw_tolerance_rad = 0.2;  ///< ... and with the yaw within this of the planned one [rad]
  double replan_after_s = 3.0;     ///< no progress this long: re-plan the leg on the live map [s]
  double give_up_after_s = 10.0;   ///< no progress this long: skip the viewpoint [s]
  double inside_probe_m = 1.0;   ///< a stalled goal with occupied voxels this near is "inside" [m]
  double progress_step_m = 0.1;  ///< a decrease of the distance left that counts as progress [m]
  double max_duration_s = 7200.0;  ///< simulated time limit of the whole mission [s]
  int first_viewpoint = 0;         ///< start at this viewpoint (its leg is searched on the map)
  int max_viewpoints = -1;         ///< fly only this many viewpoints from there; < 0: all
  double max_wall_time_s = 0.0;    ///< computation time limit of the mission; 0: none [s]
  double lidar_noise_std_m = 0.0;  ///< std of Gaussian range noise on LiDAR returns [m]
  uint64_t noise_seed = 1;         ///< seed of the range noise
  bool adapt = true;  ///< false: hold the nominal yaw (same as view_adaptation = kNominal)
  ViewAdaptation view_adaptation = ViewAdaptation::kYaw;  ///< view-angle (and position) adaptation
  ViewAdaptationOptions view;                             ///< the view-angle planner's settings
  CameraModel camera;        ///< inspection camera of the view-angle planner (plan's if present)
  double cell_size_m = 0.1;  ///< target cell size of the view-angle planner's scores [m]
  double guide_margin_m = 0.15;  ///< guide paths keep uav_radius + this from the live map [m]
  bool static_planner = true;    ///< smooth each leg's guide path into a B-spline (ViGO-style)
  double static_sample_s = 0.1;  ///< the spline is handed to the MPC sampled this often [s]
  MpcOptions mpc;                ///< the tracking MPC (v_max, a_max, radius set from above)
  FollowOptions follow;          ///< the reference along the path
  MapFieldOptions field;         ///< the live map's distance window
  VoxelMapOptions map;           ///< the live occupancy map
  /// Progress: called with (0, viewpoints to fly) before the first leg, then with (viewpoints
  /// reached or skipped, viewpoints to fly) after each; empty: not called. Not recorded.
  std::function<void(size_t, size_t)> progress;
};

nlohmann::ordered_json SimOptionsToJson(const SimOptions& o);

/// @throws std::invalid_argument for non-positive rates, limits or tolerances, negative
/// counts, offsets or noise, or bad sensor sizes.
void ValidateSimOptions(const SimOptions& o);

/// A planned viewpoint the mission skipped, and why.
struct Unreachable {
  int viewpoint = 0;  ///< plan viewpoint id
  std::string reason;
};

struct SimResult {
  /// settings (the plan's, plus "sim"), the plan, trajectory, visits, and metrics the
  /// simulator knows itself: duration_s, collisions, min_clearance_m, unreachable_viewpoints
  /// (array of {id, reason}), wall_time_s. Coverage and the rest are evaluation's job.
  Run run;
  std::vector<Unreachable> unreachable;
  int collisions = 0;            ///< entries into true clearance < uav_radius_m, every step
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
};

/// Distance from p to the true world's walls (full-height prisms) and obstacle boxes, 0 below
/// the floor or above the ceiling [m].
double TrueClearance(const Scene& truth, const Solids& solids, const Vec3& p);

/// The adaptation the options ask for: kNominal when adapt is false, else view_adaptation.
ViewAdaptation EffectiveAdaptation(const SimOptions& options);

/// Flies `plan` in `truth` (walls and hidden obstacles). The map starts seeded with the
/// reference walls; obstacles become known only through the LiDAR. Viewpoints are taken in
/// plan order; one that the live map shows inside or too near an obstacle, or toward which
/// no progress is made for give_up_after_s, is skipped and listed with its reason.
/// @throws std::invalid_argument for non-positive rates or limits.
SimResult RunMission(const Scene& truth, const Plan& plan, const SimOptions& options = {});

}  // namespace asip
