// The simulator's imperfections and faults: the odometry estimate the flight logic sees (noise,
// drift, relocalisation jumps), sensor dropouts, odometry loss, wind gusts, actuator lag and a
// walking person; the flight logic's thresholds for reacting to stale data; and the true
// world's disturbances (gusts, lag) as one small model. All are off by default.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <random>
#include <vector>

#include "geometry/types.h"

namespace asip {

/// The odometry estimate: the true state plus white noise, a random-walk drift of the position
/// (as a LiDAR-inertial odometry drifts) and relocalisation jumps (the drift snaps to a small
/// residual when the estimate re-registers against the map). Collisions, clearance and coverage
/// are counted on the true state; the flight logic and the live map see the estimate.
struct EstimateOptions {
  double position_noise_m = 0.0;    ///< std of white noise on each position axis [m]
  double velocity_noise_m_s = 0.0;  ///< std of white noise on each velocity axis [m/s]
  double yaw_noise_rad = 0.0;       ///< std of white noise on the yaw [rad]
  /// Random walk of the position drift: std on each axis after 1 s, growing with sqrt(t)
  /// [m/sqrt(s)].
  double drift_m_per_sqrt_s = 0.0;
  double jump_rate_hz = 0.0;  ///< relocalisation jumps per second (Poisson); 0: none [1/s]
  double jump_std_m = 0.0;    ///< at a jump the drift becomes a fresh offset of this std [m]
  /// The accelerometer's constant bias: std on each axis, drawn once per mission; it is what
  /// makes dead reckoning drift while the odometry is lost [m/s^2].
  double imu_bias_m_s2 = 0.0;
};

/// Faults of one mission (each off by default) and the flight logic's reactions to stale data.
struct FaultOptions {
  EstimateOptions estimate;  ///< the odometry the flight logic sees
  uint64_t seed = 1;         ///< seed of the estimate's, the gusts' and the person's draws
  /// LiDAR silent from lidar_dropout_at_s for lidar_dropout_s; 0: no dropout [s].
  double lidar_dropout_at_s = 0.0;
  double lidar_dropout_s = 0.0;
  double depth_dropout_at_s = 0.0;  ///< depth camera silent from here ... [s]
  double depth_dropout_s = 0.0;     ///< ... for this long; 0: no dropout [s]
  double odom_lost_at_s = 0.0;      ///< odometry stops (the estimate freezes) here ... [s]
  double odom_lost_s = 0.0;         ///< ... for this long; 0: never lost [s]
  /// Flight logic: the LiDAR's or the depth camera's newest scan older than this: brake and
  /// hold until data returns [s].
  double scan_stale_after_s = 0.3;
  double odom_stale_after_s = 0.3;  ///< flight logic: odometry older than this: hold [s]
  double land_after_s = 5.0;        ///< ... older than this: land in place, the mission ends [s]
  double land_speed_m_s = 0.3;      ///< descent speed of the landing [m/s]
  double gust_accel_m_s2 = 0.0;     ///< peak acceleration of the strongest gust; 0: no wind [m/s^2]
  double gust_rate_hz = 0.2;        ///< gusts per second (Poisson arrivals) [1/s]
  double gust_duration_s = 1.0;     ///< each gust: a half-sine of this length [s]
  double actuator_lag_s =
      0.0;  ///< first-order time constant of the applied acceleration; 0: none [s]
  /// A walking person (a box) at this speed through the scene; 0: none [m/s].
  double person_speed_m_s = 0.0;
  Vec3 person_size_m = Vec3(0.5, 0.5, 1.8);  ///< the person's box: x, y, height [m]
  /// The person walks back and forth along these floor points [m]; fewer than two: none.
  std::vector<Vec2> person_path;
  /// The person waits while the true UAV is this near its box (people stop for a drone in
  /// their way); 0: never waits [m].
  double person_yield_m = 0.0;
};

/// Whether any fault or estimate error is on (the thresholds alone are not faults).
bool AnyFault(const FaultOptions& f);

/// The `faults` section of a run's settings.sim (docs/spec.md section 13).
nlohmann::ordered_json FaultOptionsToJson(const FaultOptions& f);

/// @throws std::invalid_argument for negative durations, rates, noise or sizes, non-positive
/// thresholds or landing speed.
void ValidateFaultOptions(const FaultOptions& f);

/// A uniform draw in [0, 1) and a standard normal one (Box-Muller), the same on every standard
/// library.
double Uniform01(std::mt19937_64& rng);
double Gaussian(std::mt19937_64& rng);

/// The true world's disturbances on the commanded acceleration: a first-order actuator lag and
/// wind gusts (Poisson arrivals, each a half-sine of uniform peak up to gust_accel_m_s2 in a
/// uniform random direction, horizontal with a smaller vertical part).
class Disturbance {
 public:
  Disturbance(const FaultOptions& f, double dt);
  /// The acceleration acting on the UAV during the step at time t under command a.
  Vec3 Apply(const Vec3& a, double t);
  const Vec3& wind() const { return wind_; }  ///< the gust's acceleration in the last step

 private:
  const FaultOptions& f_;
  double dt_;
  std::mt19937_64 rng_;
  Vec3 applied_ = Vec3::Zero();  // the lagged acceleration
  Vec3 wind_ = Vec3::Zero();
  double gust_start_ = -1.0;  // the current gust's start; < 0: none [s]
  double next_gust_ = 0.0;    // the next gust's arrival [s]
  Vec3 gust_peak_ = Vec3::Zero();
};

}  // namespace asip
