// Fault options and the true world's disturbances (see faults.h).
#include "sim/faults.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace asip {

namespace {

constexpr double kTwoPi = 6.283185307179586;
// A gust's vertical part relative to its horizontal one (indoor draughts are mostly level) [-].
constexpr double kGustVertical = 0.3;
// The gusts' stream is the seed's with this offset, apart from the estimate's [1].
constexpr uint64_t kGustStream = 0x9e3779b97f4a7c15ULL;

// The next Poisson arrival after t at `rate_hz` (infinity for rate 0) [s].
double NextArrival(std::mt19937_64& rng, double t, double rate_hz) {
  if (!(rate_hz > 0)) return std::numeric_limits<double>::infinity();
  return t - std::log(1.0 - Uniform01(rng)) / rate_hz;
}

}  // namespace

double Uniform01(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * (1.0 / 9007199254740992.0);
}

double Gaussian(std::mt19937_64& rng) {
  const double u = 1.0 - Uniform01(rng);  // (0, 1]
  const double v = Uniform01(rng);
  return std::sqrt(-2.0 * std::log(u)) * std::cos(kTwoPi * v);
}

bool AnyFault(const FaultOptions& f) {
  const EstimateOptions& e = f.estimate;
  return e.position_noise_m > 0 || e.velocity_noise_m_s > 0 || e.yaw_noise_rad > 0 ||
         e.drift_m_per_sqrt_s > 0 || (e.jump_rate_hz > 0 && e.jump_std_m > 0) ||
         f.lidar_dropout_s > 0 || f.depth_dropout_s > 0 || f.odom_lost_s > 0 ||
         f.gust_accel_m_s2 > 0 || f.actuator_lag_s > 0 ||
         (f.person_speed_m_s > 0 && f.person_path.size() >= 2);
}

nlohmann::ordered_json FaultOptionsToJson(const FaultOptions& f) {
  const EstimateOptions& e = f.estimate;
  nlohmann::ordered_json j;
  j["position_noise_m"] = e.position_noise_m;
  j["velocity_noise_m_s"] = e.velocity_noise_m_s;
  j["yaw_noise_rad"] = e.yaw_noise_rad;
  j["drift_m_per_sqrt_s"] = e.drift_m_per_sqrt_s;
  j["jump_rate_hz"] = e.jump_rate_hz;
  j["jump_std_m"] = e.jump_std_m;
  j["imu_bias_m_s2"] = e.imu_bias_m_s2;
  j["seed"] = f.seed;
  j["lidar_dropout_at_s"] = f.lidar_dropout_at_s;
  j["lidar_dropout_s"] = f.lidar_dropout_s;
  j["depth_dropout_at_s"] = f.depth_dropout_at_s;
  j["depth_dropout_s"] = f.depth_dropout_s;
  j["odom_lost_at_s"] = f.odom_lost_at_s;
  j["odom_lost_s"] = f.odom_lost_s;
  j["scan_stale_after_s"] = f.scan_stale_after_s;
  j["odom_stale_after_s"] = f.odom_stale_after_s;
  j["land_after_s"] = f.land_after_s;
  j["land_speed_m_s"] = f.land_speed_m_s;
  j["gust_accel_m_s2"] = f.gust_accel_m_s2;
  j["gust_rate_hz"] = f.gust_rate_hz;
  j["gust_duration_s"] = f.gust_duration_s;
  j["actuator_lag_s"] = f.actuator_lag_s;
  j["person_speed_m_s"] = f.person_speed_m_s;
  j["person_size_m"] = {f.person_size_m.x(), f.person_size_m.y(), f.person_size_m.z()};
  nlohmann::ordered_json path = nlohmann::ordered_json::array();
  for (const Vec2& q : f.person_path) path.push_back({q.x(), q.y()});
  j["person_path"] = path;
  j["person_yield_m"] = f.person_yield_m;
  return j;
}

void ValidateFaultOptions(const FaultOptions& f) {
  const EstimateOptions& e = f.estimate;
  const double non_negative[] = {e.position_noise_m,   e.velocity_noise_m_s, e.yaw_noise_rad,
                                 e.drift_m_per_sqrt_s, e.jump_rate_hz,       e.jump_std_m,
                                 e.imu_bias_m_s2,      f.lidar_dropout_at_s, f.lidar_dropout_s,
                                 f.depth_dropout_at_s, f.depth_dropout_s,    f.odom_lost_at_s,
                                 f.odom_lost_s,        f.gust_accel_m_s2,    f.gust_rate_hz,
                                 f.actuator_lag_s,     f.person_speed_m_s,   f.person_yield_m};
  for (double v : non_negative) {
    if (!(v >= 0) || !std::isfinite(v)) {
      throw std::invalid_argument(
          "simulate: fault times, durations, rates, noise and speeds must not be negative");
    }
  }
  const double positive[] = {f.scan_stale_after_s, f.odom_stale_after_s, f.land_after_s,
                             f.land_speed_m_s,     f.gust_duration_s,    f.person_size_m.x(),
                             f.person_size_m.y(),  f.person_size_m.z()};
  for (double v : positive) {
    if (!(v > 0) || !std::isfinite(v)) {
      throw std::invalid_argument(
          "simulate: stale-data thresholds, landing speed, gust duration and person size must "
          "be positive");
    }
  }
}

Disturbance::Disturbance(const FaultOptions& f, double dt)
    : f_(f), dt_(dt), rng_(f.seed ^ kGustStream) {
  next_gust_ = f.gust_accel_m_s2 > 0 ? NextArrival(rng_, 0.0, f.gust_rate_hz)
                                     : std::numeric_limits<double>::infinity();
}

Vec3 Disturbance::Apply(const Vec3& a, double t) {
  if (f_.actuator_lag_s > 0) {
    applied_ += (a - applied_) * (1.0 - std::exp(-dt_ / f_.actuator_lag_s));
  } else {
    applied_ = a;
  }
  if (gust_start_ < 0 && t >= next_gust_) {
    gust_start_ = next_gust_;
    const double heading = kTwoPi * Uniform01(rng_);
    const double up = kGustVertical * (2.0 * Uniform01(rng_) - 1.0);
    const Vec3 dir = Vec3(std::cos(heading), std::sin(heading), up).normalized();
    gust_peak_ = f_.gust_accel_m_s2 * Uniform01(rng_) * dir;
  }
  wind_ = Vec3::Zero();
  if (gust_start_ >= 0) {
    const double phase = (t - gust_start_) / f_.gust_duration_s;
    if (phase >= 1.0) {
      gust_start_ = -1.0;
      next_gust_ = NextArrival(rng_, t, f_.gust_rate_hz);
    } else {
      wind_ = std::sin(0.5 * kTwoPi * phase) * gust_peak_;
    }
  }
  return applied_ + wind_;
}

}  // namespace asip
