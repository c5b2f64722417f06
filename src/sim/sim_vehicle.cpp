// The true world's vehicle (see sim_vehicle.h).
#include "sim/sim_vehicle.h"

#include <fmt/format.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "sim/mission.h"

namespace asip {

namespace {

// Scans taken from the true pose, passed on as registered at the estimated one: each point
// keeps its place relative to the sensor.
class RegisteringSink : public ScanSink {
 public:
  RegisteringSink(ScanSink* sink, const VehicleState& truth, const VehicleState& estimate)
      : sink_(*sink),
        from_(truth.p),
        to_(estimate.p),
        turn_(Eigen::AngleAxisd(estimate.yaw - truth.yaw, Vec3::UnitZ()).toRotationMatrix()) {}

  void Insert(const Scan& scan, Sensor sensor) override {
    Scan moved = scan;
    moved.origin = Move(scan.origin);
    for (Vec3& q : moved.points) q = Move(q);
    sink_.Insert(moved, sensor);
  }

 private:
  Vec3 Move(const Vec3& q) const { return to_ + turn_ * (q - from_); }

  ScanSink& sink_;
  Vec3 from_, to_;
  Eigen::Matrix3d turn_;
};

}  // namespace

SimVehicle::SimVehicle(const Scene& truth, const SimOptions& o)
    : truth_(truth),
      o_(o),
      solids_(truth),
      sensors_(truth, o),
      dt_(1.0 / o.control.physics_hz),
      estimator_(o.faults, 1.0 / o.control.physics_hz),
      disturbance_(o.faults, 1.0 / o.control.physics_hz),
      person_(o.faults) {
  s_.p = StartOf(truth);
  if (o.start) {
    t0_ = o.start->t;
    s_.t = t0_;
    s_.p = o.start->p;
    s_.yaw = o.start->yaw;
  }
  estimate_ = s_;
  if (!estimator_.exact()) true_log_.push_back(s_);
}

void SimVehicle::Start(ScanSink* sink) { sensors_.Start(s_.p, s_.yaw, sink); }

std::string SimVehicle::StopReason() const {
  const double abort_at = o_.limits.abort_at_s;
  if (!(abort_at > 0) || s_.t < abort_at) return "";
  return fmt::format("mission aborted by the operator at {:.1f} s at ({:.2f}, {:.2f}, {:.2f})",
                     s_.t, s_.p.x(), s_.p.y(), s_.p.z());
}

void SimVehicle::Step(const Vec3& a, double yaw_goal, bool /*control*/, ScanSink* sink) {
  const Vec3 acc = disturbance_.Apply(a, s_.t);
  s_.p += s_.v * dt_ + 0.5 * acc * dt_ * dt_;
  s_.v += acc * dt_;
  const double dyaw = WrapAngle(yaw_goal - s_.yaw);
  const double max_step = o_.uav.yaw_rate_max_rad_s * dt_;
  s_.yaw = WrapAngle(s_.yaw + std::clamp(dyaw, -max_step, max_step));
  ++step_;
  s_.t = t0_ + static_cast<double>(step_) * dt_;
  person_.Step(dt_, s_.p);
  const double to_person = person_.Clearance(s_.p);
  min_person_ = std::min(min_person_, to_person);
  const double c = std::min(TrueClearance(truth_, solids_, s_.p), to_person);
  min_clearance_ = std::min(min_clearance_, c);
  const bool contact = c < o_.uav.radius_m;
  if (contact && !in_contact_) ++collisions_;
  in_contact_ = contact;
  estimate_ = estimator_.Estimate(s_, acc);
  const MovingObstacle* person = person_.active() ? &person_ : nullptr;
  if (estimator_.exact()) {
    sensors_.Update(step_, s_.p, s_.yaw, sink, person);
    return;
  }
  true_log_.push_back(s_);
  RegisteringSink registered(sink, s_, estimate_);
  sensors_.Update(step_, s_.p, s_.yaw, &registered, person);
}

void SimVehicle::TrueTrajectory(std::vector<TrajectorySample>* trajectory) const {
  if (true_log_.empty()) return;
  for (TrajectorySample& q : *trajectory) {
    const auto k = static_cast<size_t>(std::clamp<int64_t>(
        std::llround((q.t - t0_) / dt_), 0, static_cast<int64_t>(true_log_.size()) - 1));
    const VehicleState& s = true_log_[k];
    q.p = s.p;
    q.v = s.v;
    q.yaw = s.yaw;
  }
}

}  // namespace asip
