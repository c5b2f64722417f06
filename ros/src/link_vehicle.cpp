// The vehicle over a message link (see link_vehicle.h).
#include "link_vehicle.h"

#include <fmt/format.h>

#include <stdexcept>

namespace asip::ros1 {

const char* LinkStateName(LinkState s) {
  switch (s) {
    case LinkState::kIdle:
      return "idle";
    case LinkState::kFlying:
      return "flying";
    case LinkState::kPaused:
      return "paused";
    case LinkState::kHolding:
      return "holding";
    case LinkState::kDone:
      return "done";
    case LinkState::kAborted:
      return "aborted";
  }
  return "idle";
}

LinkVehicle::LinkVehicle(const LinkOptions& options, LinkClock* clock,
                         std::function<void(const Setpoint&)> publish)
    : o_(options),
      clock_(*clock),
      publish_(std::move(publish)),
      dt_(1.0 / options.physics_hz),
      period_(1.0 / options.control_hz) {}

void LinkVehicle::OnOdometry(const VehicleState& s, double stamp) {
  const double now = clock_.Now();
  std::lock_guard<std::mutex> lock(mu_);
  odom_ = s;
  odom_stamp_ = stamp;
  if (sent_at_ >= 0 && stamp >= sent_at_) {
    stats_.round_trip_s.push_back(now - sent_at_);
    sent_at_ = -1.0;
  }
}

void LinkVehicle::OnScan(Scan scan, ScanSink::Sensor sensor, double stamp) {
  std::lock_guard<std::mutex> lock(mu_);
  scans_.emplace_back(std::move(scan), sensor);
  scan_stamp_ = std::max(scan_stamp_, stamp);
}

void LinkVehicle::Pause() {
  std::lock_guard<std::mutex> lock(mu_);
  paused_ = true;
}

void LinkVehicle::Resume() {
  std::lock_guard<std::mutex> lock(mu_);
  paused_ = false;
}

void LinkVehicle::Abort() {
  std::lock_guard<std::mutex> lock(mu_);
  aborted_ = true;
}

bool LinkVehicle::HasOdometry() {
  const double now = clock_.Now();
  std::lock_guard<std::mutex> lock(mu_);
  return odom_stamp_ >= 0 && now - odom_stamp_ <= o_.odom_timeout_s;
}

VehicleState LinkVehicle::state() const { return s_; }

std::string LinkVehicle::StopReason() const {
  std::lock_guard<std::mutex> lock(mu_);
  return aborted_ ? "mission aborted by the operator" : "";
}

LinkState LinkVehicle::link_state() const {
  std::lock_guard<std::mutex> lock(mu_);
  return state_;
}

std::string LinkVehicle::reason() const {
  std::lock_guard<std::mutex> lock(mu_);
  return reason_;
}

LinkStats LinkVehicle::stats() const {
  std::lock_guard<std::mutex> lock(mu_);
  return stats_;
}

void LinkVehicle::Start(ScanSink* sink) {
  {
    std::lock_guard<std::mutex> lock(mu_);
    if (odom_stamp_ < 0) throw std::runtime_error("no odometry: the mission cannot start");
    t0_ = clock_.Now();
    s_ = odom_;
    s_stamp_ = odom_stamp_;
    s_.t = 0.0;
    state_ = LinkState::kFlying;
    reason_.clear();
  }
  next_ = t0_;
  Drain(sink);
  returned_at_ = clock_.Now();
}

void LinkVehicle::Step(const Vec3& a, double yaw_goal, bool control, ScanSink* sink) {
  const double now = clock_.Now();
  // A new input between control periods (a new leg starts from rest input) goes out too.
  if (control || a != last_a_) {
    last_a_ = a;
    Setpoint sp;
    sp.stamp = s_stamp_;
    sp.p = s_.p + s_.v * period_ + 0.5 * a * period_ * period_;
    sp.v = s_.v + a * period_;
    sp.a = a;
    sp.yaw = yaw_goal;
    {
      std::lock_guard<std::mutex> lock(mu_);
      if (control && returned_at_ >= 0) stats_.control_s.push_back(now - returned_at_);
      ++stats_.setpoints;
      stats_.flying_s = now - t0_;
      sent_at_ = now;
    }
    publish_(sp);
  }
  // Paced by the clock; a step later than a control period resynchronises.
  next_ += dt_;
  if (now > next_ + period_) next_ = now;
  clock_.SleepUntil(next_);
  Drain(sink);
  HoldWhileNeeded(sink);
  {
    std::lock_guard<std::mutex> lock(mu_);
    s_ = odom_;
    s_stamp_ = odom_stamp_;
  }
  s_.t = clock_.Now() - t0_;
  returned_at_ = clock_.Now();
}

std::string LinkVehicle::HoldReasonLocked(double now) const {
  if (aborted_) return "";
  if (paused_) return "paused by the operator";
  if (now - odom_stamp_ > o_.odom_timeout_s) {
    return fmt::format("odometry is {:.2f} s old (limit {:g} s)", now - odom_stamp_,
                       o_.odom_timeout_s);
  }
  if (now - scan_stamp_ > o_.cloud_timeout_s) {
    return fmt::format("the last range scan is {:.2f} s old (limit {:g} s)", now - scan_stamp_,
                       o_.cloud_timeout_s);
  }
  return "";
}

void LinkVehicle::HoldWhileNeeded(ScanSink* sink) {
  for (;;) {
    const double now = clock_.Now();
    {
      std::lock_guard<std::mutex> lock(mu_);
      const std::string why = HoldReasonLocked(now);
      if (why.empty()) {
        if (holding_) {
          holding_ = false;
          state_ = LinkState::kFlying;
          reason_.clear();
          next_ = now;
        }
        return;
      }
      if (!holding_) {
        // Brake to the stopping point from the last known state.
        const double speed = odom_.v.norm();
        hold_p_ = odom_.p + odom_.v * (speed / (2.0 * o_.a_max_m_s2));
        holding_ = true;
      }
      state_ = paused_ ? LinkState::kPaused : LinkState::kHolding;
      reason_ = why;
    }
    SendHold(now);
    clock_.SleepUntil(now + period_);
    Drain(sink);
  }
}

void LinkVehicle::SendHold(double now) {
  Setpoint sp;
  sp.stamp = now;
  sp.p = hold_p_;
  sp.yaw = s_.yaw;
  sp.hold = true;
  publish_(sp);
}

void LinkVehicle::HoldUntil(const std::function<bool()>& done, LinkState s) {
  {
    std::lock_guard<std::mutex> lock(mu_);
    state_ = s;
  }
  bool placed = false;  // the hold point is where the vehicle was when odometry first came
  while (!done()) {
    const double now = clock_.Now();
    if (HasOdometry()) {
      if (!placed) {
        std::lock_guard<std::mutex> lock(mu_);
        hold_p_ = odom_.p;
        s_.yaw = odom_.yaw;
        placed = true;
      }
      SendHold(now);
    }
    clock_.SleepUntil(now + period_);
  }
}

void LinkVehicle::Finish() {
  std::lock_guard<std::mutex> lock(mu_);
  state_ = aborted_ ? LinkState::kAborted : LinkState::kDone;
  if (aborted_) reason_ = "mission aborted by the operator";
}

void LinkVehicle::Drain(ScanSink* sink) {
  std::deque<std::pair<Scan, ScanSink::Sensor>> scans;
  {
    std::lock_guard<std::mutex> lock(mu_);
    scans.swap(scans_);
  }
  for (const auto& [scan, sensor] : scans) sink->Insert(scan, sensor);
}

}  // namespace asip::ros1
