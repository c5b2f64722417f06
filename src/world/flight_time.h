// The time to fly a plan's path with the UAV's limits (SPEC section 4, flight_time_s): one
// estimate that the planners, the evaluator, the simulator's checks and the benchmarks share.
//
// The path is flown as straight pieces with a speed profile under v_max and a_max (the
// acceleration limit taken as a bound on the speed's rate of change along the path). The
// speed at a vertex is bounded by the corner it turns: sqrt(a_max * r), where r is the radius
// of the arc that rounds the corner within the allowed tolerance and fits in half of each
// adjacent piece; a reversal of direction is a stop. A forward pass (accelerating) and a
// backward pass (braking) give the speed at every vertex, and each piece is then flown with a
// trapezoidal or triangular profile between its end speeds.
//
// The yaw turns toward the next viewpoint's yaw at yaw_rate_max while the UAV moves; where the
// leg to that viewpoint is shorter in time than the turn, the UAV waits (stop mode) or flies
// the leg slower (fly-through) for the difference.
#pragma once

#include <string>
#include <vector>

#include "geometry/types.h"
#include "world/plan.h"
#include "world/uav.h"

namespace asip {

/// How the viewpoints are flown.
enum class FlightMode {
  kStopAtViewpoints,  ///< at rest at every viewpoint (the simulator's execution)
  kFlyThrough,        ///< through the viewpoints, rounding them within viewpoint_tolerance_m
};

struct FlightTimeOptions {
  FlightMode mode = FlightMode::kStopAtViewpoints;  ///< how the viewpoints are flown
  double viewpoint_tolerance_m = 0.1;  ///< fly-through: how far the path may round a viewpoint [m]
  double corner_tolerance_m = 0.1;     ///< rounding allowed at the other path corners [m]
  /// Stop mode: a viewpoint counts as reached this close to it, as the simulator's
  /// control.reach_tolerance_m: the braking toward rest there still has sqrt(2 a_max d) at that
  /// distance, and the path may round the viewpoint within it; 0: at rest at every viewpoint [m].
  double reach_tolerance_m = 0.0;
  double viewpoint_match_m = 0.05;  ///< a path vertex this close to a viewpoint is its stop [m]
  double start_yaw_rad = 0.0;       ///< yaw at the start, before the first leg [rad]
};

/// The estimate and its parts (total_s = moving_s + yaw_wait_s).
struct FlightTimeEstimate {
  double total_s = 0.0;          ///< time from the start to rest at the path's end [s]
  double moving_s = 0.0;         ///< time of the speed profiles alone [s]
  double yaw_wait_s = 0.0;       ///< time added where the yaw turn outlasts its leg [s]
  double length_m = 0.0;         ///< length of the path flown [m]
  int legs = 0;                  ///< legs timed: pieces of path between consecutive viewpoints
  int yaw_limited_legs = 0;      ///< legs whose time the yaw turn sets
  int unmatched_viewpoints = 0;  ///< viewpoints no path vertex passes within viewpoint_match_m
};

/// Name of a mode as in files and on the command line: "stop" or "fly-through".
std::string FlightModeName(FlightMode mode);
/// @throws std::invalid_argument for a name that is neither.
FlightMode ParseFlightMode(const std::string& name);

/// Flight time of `plan`'s path (its viewpoints in order from the first when the path is
/// empty) under `uav`'s limits.
/// @throws std::invalid_argument for non-positive limits or negative tolerances.
FlightTimeEstimate EstimateFlightTime(const Plan& plan, const UavLimits& uav,
                                      const FlightTimeOptions& options = {});

/// The speed profile alone: the time of each piece of `path` (size - 1 of them) flown from
/// rest to rest, each inner vertex i rounded within vertex_tolerance_m[i] (0 means at rest
/// there) and passed at most at vertex_speed_cap[i] (sizes equal to the path's) [s].
std::vector<double> PieceTimes(const std::vector<Vec3>& path,
                               const std::vector<double>& vertex_tolerance_m,
                               const std::vector<double>& vertex_speed_cap, const UavLimits& uav);

/// Greatest speed at a corner of turning angle `turn_rad` (0 = straight on, pi = reversal)
/// between pieces of lengths `len_in` and `len_out`, rounded within `tolerance_m` [m/s].
double CornerSpeed(double turn_rad, double len_in, double len_out, double tolerance_m,
                   const UavLimits& uav);

}  // namespace asip
