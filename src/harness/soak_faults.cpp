// The soak's fault draws (see soak_faults.h).
#include "harness/soak_faults.h"

#include <algorithm>

namespace asip {

namespace {

// Each fault's probability per mission [-].
constexpr double kDriftP = 0.5, kLidarDropoutP = 0.3, kDepthDropoutP = 0.3, kOdomLossP = 0.2,
                 kLandingP = 0.03, kWindP = 0.3, kLagP = 0.3, kPersonP = 0.3;
// When a timed fault starts: uniform in this window of the mission [s].
constexpr double kFaultFrom = 5.0, kFaultTo = 60.0;

double Between(std::mt19937_64& rng, double lo, double hi) {
  return lo + (hi - lo) * Uniform01(rng);
}

}  // namespace

SoakFaultDraw DrawSoakFaults(std::mt19937_64& rng, uint64_t seed) {
  SoakFaultDraw d;
  FaultOptions& f = d.faults;
  f.seed = seed;
  // The small noise of a LiDAR-inertial odometry, always on.
  f.estimate.position_noise_m = 0.01;
  f.estimate.velocity_noise_m_s = 0.02;
  f.estimate.yaw_noise_rad = 0.005;
  // ... and the accelerometer bias it leaves (1 mg), which drifts the dead reckoning when the
  // odometry is lost.
  f.estimate.imu_bias_m_s2 = 0.01;
  // Every draw is made whether or not its fault is kept, so that each fault's draws stay put.
  const double u_drift = Uniform01(rng), drift = Between(rng, 0.002, 0.01);
  const double u_lidar = Uniform01(rng), lidar_at = Between(rng, kFaultFrom, kFaultTo),
               lidar_s = Between(rng, 0.5, 3.0);
  const double u_depth = Uniform01(rng), depth_at = Between(rng, kFaultFrom, kFaultTo),
               depth_s = Between(rng, 0.5, 3.0);
  const double u_odom = Uniform01(rng), odom_at = Between(rng, kFaultFrom, kFaultTo),
               odom_s = Between(rng, 0.5, 3.0), u_land = Uniform01(rng),
               land_s = Between(rng, 6.0, 8.0);
  const double u_wind = Uniform01(rng), gust = Between(rng, 0.2, 0.8);
  const double u_lag = Uniform01(rng), lag = Between(rng, 0.05, 0.15);
  const double u_person = Uniform01(rng), person_from = Uniform01(rng), person_to = Uniform01(rng),
               speed = Between(rng, 1.0, 1.5);
  if (u_drift < kDriftP) {
    f.estimate.drift_m_per_sqrt_s = drift;
    f.estimate.jump_rate_hz = 1.0 / 30.0;
    f.estimate.jump_std_m = 0.03;
    d.names.push_back("drift");
  }
  if (u_lidar < kLidarDropoutP) {
    f.lidar_dropout_at_s = lidar_at;
    f.lidar_dropout_s = lidar_s;
    d.names.push_back("lidar_dropout");
  }
  if (u_depth < kDepthDropoutP) {
    f.depth_dropout_at_s = depth_at;
    f.depth_dropout_s = depth_s;
    d.names.push_back("depth_dropout");
  }
  if (u_odom < kOdomLossP || u_land < kLandingP) {
    f.odom_lost_at_s = odom_at;
    f.odom_lost_s = u_land < kLandingP ? land_s : odom_s;
    d.names.push_back(u_land < kLandingP ? "odom_loss_landing" : "odom_loss");
  }
  if (u_wind < kWindP) {
    f.gust_accel_m_s2 = gust;
    d.names.push_back("wind");
  }
  if (u_lag < kLagP) {
    f.actuator_lag_s = lag;
    d.names.push_back("actuator_lag");
  }
  if (u_person < kPersonP) {
    d.person_from = person_from;
    d.person_to = person_to;
    f.person_speed_m_s = speed;
    f.person_yield_m = 1.0;
    d.names.push_back("person");
  }
  return d;
}

void PlacePerson(const Plan& plan, int first, int count, SoakFaultDraw* d) {
  if (d->person_from < 0 || count < 1) {
    d->faults.person_speed_m_s = 0.0;
    return;
  }
  const auto at = [&](double u) {
    const int k = first + std::min(count - 1, static_cast<int>(u * count));
    const Vec3& p = plan.viewpoints[static_cast<size_t>(k)].p;
    return Vec2(p.x(), p.y());
  };
  Vec2 a = at(d->person_from), b = at(d->person_to);
  if ((a - b).norm() < 1.0) b = at(1.0 - d->person_from);  // a walk, not a standstill
  d->faults.person_path = {a, b};
}

std::string SoakOutcome(bool crashed, bool timed_out, const std::string& stop_reason) {
  if (crashed) return "crashed";
  if (!stop_reason.empty()) return "landed";
  if (timed_out) return "timed out";
  return "completed";
}

}  // namespace asip
