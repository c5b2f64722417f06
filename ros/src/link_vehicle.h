// The vehicle at the other end of a message link (a flight controller over ROS, or the
// simulator node): the flight logic's steps are paced by the clock, its inputs go out as
// setpoints at every control period, the state is the latest odometry and the scans are those
// that arrived. Stale odometry or clouds, and an operator's pause, brake and hold the vehicle
// until they clear; an abort ends the mission. Free of ROS itself (the node wires it to topics),
// so the whole link is tested against a simulated clock.
#pragma once

#include <deque>
#include <functional>
#include <mutex>
#include <string>
#include <vector>

#include "sim/vehicle.h"

namespace asip::ros1 {

struct LinkOptions {
  double physics_hz = 50.0;  ///< flight-logic steps per second (the simulator's physics rate) [Hz]
  double control_hz = 10.0;  ///< setpoints per second (the MPC rate) [Hz]
  double odom_timeout_s = 0.3;   ///< odometry older than this: brake and hold [s]
  double cloud_timeout_s = 0.5;  ///< a range scan older than this: brake and hold [s]
  double a_max_m_s2 = 2.0;       ///< the UAV's acceleration limit, for the stopping point [m/s^2]
};

/// What goes to the flight controller: where the vehicle should be at stamp + 1/control_hz,
/// with which velocity and heading, and the acceleration that takes it there. One goes out at
/// every control period, and between them when the flight logic changes its input (a leg
/// that starts between control periods).
struct Setpoint {
  double stamp = 0.0;     ///< time of the state it was computed from (of sending, for holds) [s]
  Vec3 p = Vec3::Zero();  ///< position [m], world frame
  Vec3 v = Vec3::Zero();  ///< velocity [m/s]
  Vec3 a = Vec3::Zero();  ///< acceleration [m/s^2]
  double yaw = 0.0;       ///< heading [rad]
  bool hold = false;      ///< a brake-and-hold setpoint (p: the stopping point, v = 0)
};

/// The clock the link runs on (ROS time in the node, a simulated clock in tests).
class LinkClock {
 public:
  virtual ~LinkClock() = default;
  virtual double Now() = 0;               ///< [s]
  virtual void SleepUntil(double t) = 0;  ///< returns at once for a time past
};

/// The link's state, as the status message gives it (docs/spec.md section 17).
enum class LinkState { kIdle, kFlying, kPaused, kHolding, kDone, kAborted };
const char* LinkStateName(LinkState s);

/// Timing figures of the link.
struct LinkStats {
  std::vector<double> control_s;     ///< per control period, the flight logic's computation [s]
  std::vector<double> round_trip_s;  ///< setpoint sent -> first odometry stamped after it [s]
  int setpoints = 0;                 ///< setpoints sent while flying
  double flying_s = 0.0;             ///< clock time from start to the last flying setpoint [s]
};

class LinkVehicle : public Vehicle {
 public:
  LinkVehicle(const LinkOptions& options, LinkClock* clock,
              std::function<void(const Setpoint&)> publish);

  // Feeds, from any thread. `stamp` is the message's clock time.
  void OnOdometry(const VehicleState& s, double stamp);
  void OnScan(Scan scan, ScanSink::Sensor sensor, double stamp);
  void Pause();
  void Resume();
  void Abort();

  /// Whether odometry has arrived and is fresh.
  bool HasOdometry();
  /// Sends brake-and-hold setpoints at the control rate until done() (the idle wait before a
  /// start, and after the mission), in state s.
  void HoldUntil(const std::function<bool()>& done, LinkState s);

  VehicleState state() const override;
  /// Starts the mission clock at the latest odometry; the scans so far into sink. Throws
  /// std::runtime_error when there is no odometry.
  void Start(ScanSink* sink) override;
  void Step(const Vec3& a, double yaw_goal, bool control, ScanSink* sink) override;
  std::string StopReason() const override;

  /// Marks the mission over (done, or aborted when it was).
  void Finish();
  LinkState link_state() const;
  /// Why the vehicle holds or stopped; "" while flying.
  std::string reason() const;
  LinkStats stats() const;

 private:
  // The reason to hold now ("" for none), under the lock.
  std::string HoldReasonLocked(double now) const;
  // Brake and hold while a reason to holds lasts.
  void HoldWhileNeeded(ScanSink* sink);
  void Drain(ScanSink* sink);
  void SendHold(double now);

  LinkOptions o_;
  LinkClock& clock_;
  std::function<void(const Setpoint&)> publish_;
  double dt_, period_;
  mutable std::mutex mu_;
  // Fed by the callbacks.
  VehicleState odom_;
  double odom_stamp_ = -1.0, scan_stamp_ = -1.0;
  std::deque<std::pair<Scan, ScanSink::Sensor>> scans_;
  bool paused_ = false, aborted_ = false;
  // The flight thread's.
  double t0_ = 0.0, next_ = 0.0, returned_at_ = -1.0;
  VehicleState s_;
  double s_stamp_ = 0.0;        // the stamp of the odometry s_ came from
  double sent_at_ = -1.0;       // the last setpoint's stamp, until its odometry comes back
  Vec3 last_a_ = Vec3::Zero();  // the input of the last setpoint
  LinkState state_ = LinkState::kIdle;
  std::string reason_;
  Vec3 hold_p_ = Vec3::Zero();
  bool holding_ = false;
  LinkStats stats_;
};

}  // namespace asip::ros1
