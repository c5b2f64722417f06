// The odometry estimate (see state_estimate.h).
#include "sim/state_estimate.h"

#include <cmath>

namespace asip {

namespace {

Vec3 GaussianVec(std::mt19937_64& rng, double std) {
  const double x = Gaussian(rng), y = Gaussian(rng), z = Gaussian(rng);
  return std * Vec3(x, y, z);
}

// The accelerometer bias's own stream, so that drawing it leaves the estimate's draws as they
// are without a bias.
constexpr uint64_t kImuStream = 0xbf58476d1ce4e5b9ULL;

}  // namespace

StateEstimator::StateEstimator(const FaultOptions& f, double dt) : f_(f), dt_(dt), rng_(f.seed) {
  const EstimateOptions& e = f.estimate;
  exact_ =
      !(e.position_noise_m > 0 || e.velocity_noise_m_s > 0 || e.yaw_noise_rad > 0 ||
        e.drift_m_per_sqrt_s > 0 || (e.jump_rate_hz > 0 && e.jump_std_m > 0) || f.odom_lost_s > 0);
  if (e.imu_bias_m_s2 > 0) {
    std::mt19937_64 imu_rng(f.seed ^ kImuStream);
    imu_bias_ = GaussianVec(imu_rng, e.imu_bias_m_s2);
  }
}

VehicleState StateEstimator::Estimate(const VehicleState& truth, const Vec3& accel) {
  VehicleState s = EstimateOdometry(truth);
  s.imu_accel = accel + imu_bias_;
  s.has_imu = true;
  return s;
}

VehicleState StateEstimator::EstimateOdometry(const VehicleState& truth) {
  if (exact_) return truth;
  const EstimateOptions& e = f_.estimate;
  const bool lost = f_.odom_lost_s > 0 && truth.t >= f_.odom_lost_at_s &&
                    truth.t < f_.odom_lost_at_s + f_.odom_lost_s;
  if (lost) {
    VehicleState s = last_;
    s.odom_age_s = truth.t - last_.t;
    s.t = truth.t;
    return s;
  }
  if (e.drift_m_per_sqrt_s > 0) drift_ += GaussianVec(rng_, e.drift_m_per_sqrt_s * std::sqrt(dt_));
  if (e.jump_rate_hz > 0 && e.jump_std_m > 0 && Uniform01(rng_) < e.jump_rate_hz * dt_) {
    drift_ = GaussianVec(rng_, e.jump_std_m);
    ++jumps_;
  }
  VehicleState s = truth;
  s.p += drift_;
  if (e.position_noise_m > 0) s.p += GaussianVec(rng_, e.position_noise_m);
  if (e.velocity_noise_m_s > 0) s.v += GaussianVec(rng_, e.velocity_noise_m_s);
  if (e.yaw_noise_rad > 0) s.yaw = WrapAngle(s.yaw + e.yaw_noise_rad * Gaussian(rng_));
  s.odom_age_s = 0.0;
  last_ = s;
  return s;
}

}  // namespace asip
