// The mission simulator's options, grouped by concern (the UAV, its sensors, the control loop,
// the mission's limits, the view adaptation, the live map), and their JSON record.
#pragma once

#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "local/mpc.h"
#include "sensing/camera.h"
#include "sensing/voxel_map.h"
#include "sim/battery.h"
#include "sim/coverage_repair.h"
#include "sim/faults.h"
#include "sim/leg_planner.h"
#include "sim/map_field.h"
#include "sim/path_follow.h"
#include "sim/view_adaptation.h"
#include "world/plan.h"
#include "world/uav.h"

namespace asip {

/// The range sensors on the UAV and what their returns do to the live map.
struct SimSensorOptions {
  double lidar_hz = 10.0;           ///< LiDAR scans inserted into the map [Hz]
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
  double lidar_noise_std_m = 0.0;  ///< std of Gaussian range noise on every sensor's returns [m]
  uint64_t noise_seed = 1;         ///< seed of the range noise
};

/// How the plan is flown.
enum class ExecutionMode {
  kStop,      ///< rest to rest from one viewpoint to the next, each held until reached
  kClusters,  ///< one timed trajectory per cluster through its viewpoints, joined in motion
};
std::string ToString(ExecutionMode mode);
/// "stop" or "clusters"; @throws std::invalid_argument otherwise.
ExecutionMode ParseExecutionMode(const std::string& text);

/// Cluster flight (ExecutionMode::kClusters): the visit rule, the speed limits of the time law,
/// and when a viewpoint is handed to a stop-mode leg instead.
struct ClusterFlightOptions {
  double visit_tolerance_m = 0.2;        ///< visited when the UAV passes this near [m]
  double visit_yaw_tolerance_deg = 5.0;  ///< ... with the yaw this near the planned one [deg]
  double capture_speed_max_m_s = 0.0;    ///< speed limit at the viewpoints; 0: v_max [m/s]
  double lateral_accel_m_s2 = 1.0;       ///< centripetal acceleration of the time law [m/s^2]
  double blocked_check_m = 3.0;          ///< the path this far ahead is checked against the map [m]
  /// Past a viewpoint by this arc length without a visit: it is flown to as a stop-mode leg [m].
  double miss_margin_m = 0.5;
};

/// The control loop: its rates, when a viewpoint counts as reached, the leg guides and the
/// tracking MPC.
struct SimControlOptions {
  double physics_hz = 50.0;        ///< double-integrator integration rate [Hz]
  double control_hz = 10.0;        ///< MPC rate; its step is the MPC dt [Hz]
  double field_hz = 5.0;           ///< distance window recomputations [Hz]
  double record_hz = 10.0;         ///< trajectory samples written to the run [Hz]
  double reach_tolerance_m = 0.3;  ///< a viewpoint is reached within this distance [m]
  double yaw_tolerance_rad = 0.2;  ///< ... and with the yaw within this of the planned one [rad]
  LegPlannerOptions legs;          ///< guide paths and their B-splines (ViGO-style)
  MpcOptions mpc;                  ///< the tracking MPC (its dt is set from control_hz)
  FollowOptions follow;            ///< the reference along the path
  ExecutionMode execution = ExecutionMode::kClusters;  ///< fly clusters, or stop at every viewpoint
  ClusterFlightOptions clusters;                       ///< cluster flight
};

/// When the mission re-plans a leg, skips a viewpoint or stops, and which viewpoints it flies.
struct SimLimitOptions {
  double replan_after_s = 3.0;    ///< no progress this long: re-plan the leg on the live map [s]
  double give_up_after_s = 10.0;  ///< no progress this long: skip the viewpoint [s]
  double inside_probe_m = 1.0;    ///< a stalled goal with occupied voxels this near is "inside" [m]
  double progress_step_m = 0.1;   ///< a decrease of the distance left that counts as progress [m]
  double max_duration_s = 7200.0;  ///< simulated time limit of the whole mission [s]
  double max_wall_time_s = 0.0;    ///< computation time limit of the mission; 0: none [s]
  int first_viewpoint = 0;         ///< start at this viewpoint (its leg is searched on the map)
  int max_viewpoints = -1;         ///< fly only this many viewpoints from there; < 0: all
  double abort_at_s = 0.0;  ///< the operator aborts the mission at this mission time; 0: never [s]
};

/// Where and when the vehicle takes off, at rest: a resumed run's flight (sim/resume.h) goes
/// on from where the interrupted one stopped, on its clock.
struct SimStart {
  double t = 0.0;                ///< mission time of the take-off [s]
  Vec3 p = Vec3::Zero();         ///< take-off position [m]
  double yaw = 0.0;              ///< yaw at take-off [rad]
  int first_replacement_id = 0;  ///< replacement viewpoints get ids from here on at least
};

class LiveMaps;

/// A planned viewpoint the mission skipped, and why.
struct Unreachable {
  int viewpoint = 0;  ///< plan viewpoint id
  std::string reason;
};

/// Where a mission stands, as its observer sees it.
struct FlightProgress {
  double t = 0.0;  ///< mission time [s]
  int viewpoint =
      0;  ///< plan index of the viewpoint flown to (a replacement: of the one it stands in for)
  int visited = 0;     ///< viewpoints visited so far
  int skipped = 0;     ///< viewpoints skipped so far
  int viewpoints = 0;  ///< viewpoints to fly in all
  /// The reference the MPC tracks over its horizon (samples 1/control_hz apart from now);
  /// empty before the first solve.
  const std::vector<MpcState>* reference = nullptr;
  const std::vector<Visit>* visits = nullptr;       ///< the visits so far
  const std::vector<Unreachable>* skips = nullptr;  ///< the skips so far
  const LiveMaps* maps = nullptr;                   ///< the live maps
  // The pointers are valid during the call.
};

struct SimOptions {
  UavLimits uav;               ///< the UAV: collision radius, speed, acceleration, yaw rate
  SimSensorOptions sensors;    ///< LiDAR, depth camera, down sensor
  SimControlOptions control;   ///< rates, tolerances, leg guides, MPC
  SimLimitOptions limits;      ///< re-planning, giving up, time limits, viewpoints flown
  ViewAdaptationOptions view;  ///< view-angle (and position) adaptation and its planner
  CameraModel camera;          ///< inspection camera of the view-angle planner (plan's if present)
  double cell_size_m = 0.1;    ///< target cell size of the view-angle planner's scores [m]
  MapFieldOptions field;       ///< the live map's distance window
  CoverageRepairOptions repair;  ///< replacement viewpoints for skipped and blocked ones
  VoxelMapOptions map;           ///< the live occupancy map
  FaultOptions faults;           ///< the odometry estimate's errors and the faults (all off)
  BatteryOptions battery;        ///< the battery and the sorties (off without plan sorties)
  /// Empty: at rest at the scene's start at time 0. Not recorded in settings.sim (a resumed
  /// run records it in metrics.resumes).
  std::optional<SimStart> start;
  /// Progress: called with (0, viewpoints to fly) before the first leg, then with (viewpoints
  /// reached or skipped, viewpoints to fly) after each; empty: not called. Not recorded.
  std::function<void(size_t, size_t)> progress;
  /// Called at every control period with the flight's progress (a ROS node's status); empty:
  /// not called. Not recorded.
  std::function<void(const FlightProgress&)> observer;
};

/// The record of a run's settings.sim: flat keys, the mode as `adapt` and `view_adaptation`.
nlohmann::ordered_json SimOptionsToJson(const SimOptions& o);

/// @throws std::invalid_argument for non-positive rates, limits or tolerances, negative
/// counts, offsets or noise, or bad sensor sizes.
void ValidateSimOptions(const SimOptions& o);

}  // namespace asip
