// The true world's vehicle (see sim_vehicle.h).
#include "sim/sim_vehicle.h"

#include <algorithm>

#include "sim/mission.h"

namespace asip {

SimVehicle::SimVehicle(const Scene& truth, const SimOptions& o)
    : truth_(truth), o_(o), solids_(truth), sensors_(truth, o), dt_(1.0 / o.control.physics_hz) {
  s_.p = StartOf(truth);
}

void SimVehicle::Start(ScanSink* sink) { sensors_.Start(s_.p, s_.yaw, sink); }

void SimVehicle::Step(const Vec3& a, double yaw_goal, bool /*control*/, ScanSink* sink) {
  s_.p += s_.v * dt_ + 0.5 * a * dt_ * dt_;
  s_.v += a * dt_;
  const double dyaw = WrapAngle(yaw_goal - s_.yaw);
  const double max_step = o_.uav.yaw_rate_max_rad_s * dt_;
  s_.yaw = WrapAngle(s_.yaw + std::clamp(dyaw, -max_step, max_step));
  ++step_;
  s_.t = static_cast<double>(step_) * dt_;
  const double c = TrueClearance(truth_, solids_, s_.p);
  min_clearance_ = std::min(min_clearance_, c);
  const bool contact = c < o_.uav.radius_m;
  if (contact && !in_contact_) ++collisions_;
  in_contact_ = contact;
  sensors_.Update(step_, s_.p, s_.yaw, sink);
}

}  // namespace asip
