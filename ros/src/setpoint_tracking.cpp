// Setpoints into accelerations (see setpoint_tracking.h).
#include "setpoint_tracking.h"

#include <algorithm>

namespace asip::ros1 {

void SetpointTracker::OnSetpoint(const Setpoint& sp, const VehicleState& s, double now) {
  // The time left until the setpoint is due: it was computed from the state at its stamp.
  const double period = 1.0 / o_.control_hz;
  const double T = std::clamp(period - (now - sp.stamp), 0.5 * period, period);
  const Vec3 missed = sp.p - s.p - 0.5 * (s.v + sp.v) * T;
  const Vec3 a = (sp.v - s.v) / T + o_.position_gain * missed / (T * T);
  a_ = a.cwiseMax(-o_.a_max_m_s2).cwiseMin(o_.a_max_m_s2);
  yaw_ = sp.yaw;
  at_ = now;
  have_ = true;
}

Vec3 SetpointTracker::Acceleration(const VehicleState& s, double now) const {
  if (!have_) return Vec3::Zero();
  if (now - at_ <= o_.failsafe_s) return a_;
  const double T = 1.0 / o_.control_hz;
  return (-s.v / T).cwiseMax(-o_.a_max_m_s2).cwiseMin(o_.a_max_m_s2);
}

}  // namespace asip::ros1
