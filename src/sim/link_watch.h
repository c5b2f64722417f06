// The flight logic's watch over its data: the scans that reach the live maps and the odometry's
// age. Staler than the thresholds of SimOptions::faults, the flight brakes to its stopping point
// and holds there (as the ROS link does inside its vehicle), and goes on when the data returns;
// odometry lost longer than land_after_s makes it land in place, which ends the mission. Without
// odometry it knows its state by dead reckoning from the last fresh estimate and the IMU (or its
// own inputs, on a vehicle without one), and it keeps off what the newest LiDAR scan shows
// around it: that needs no odometry, since each return's offset from the sensor is measured.
// A blind landing descends on the downward range sensor's height above what is below. When the
// odometry returns during a landing, the landing goes on where the UAV then is.
#pragma once

#include <string>

#include "sim/live_maps.h"
#include "sim/sim_options.h"
#include "sim/vehicle.h"

namespace asip {

class LinkWatch : public ScanSink {
 public:
  enum class Action { kFly, kHold, kLand };

  /// Passes scans on to `maps`, which must outlive it; `enabled` false: never holds (a vehicle
  /// that holds on stale data itself).
  LinkWatch(const SimOptions& o, LiveMaps* maps, bool enabled);

  /// Notes the scan's arrival and inserts it into the maps, unless the odometry is stale: then
  /// the scan's pose is unknown, and only its offsets from the sensor are used.
  void Insert(const Scan& scan, Sensor sensor) override;
  /// After a physics step under input `a` that reached state s: what the flight does now.
  Action Observe(const VehicleState& s, const Vec3& a);
  Action action() const { return action_; }
  /// The input that brakes and holds at the stopping point, or lands below it [m/s^2].
  Vec3 Input() const;
  /// Why the flight holds or lands now; "" while it flies.
  const std::string& reason() const { return reason_; }
  /// After the landing: why the mission ended; "" before.
  const std::string& stop_reason() const { return stop_reason_; }
  int holds() const { return holds_; }       ///< hold (or landing) episodes so far
  double held_s() const { return held_s_; }  ///< time spent holding or landing [s]

 private:
  // The reason to hold, "" for none.
  std::string StaleReason(const VehicleState& s) const;
  // The height the landing descends to: the live map's first occupied voxel under the UAV (or
  // the floor), plus the UAV radius and a margin [m].
  double LandingHeight() const;
  // How far the landing still descends: on the downward range sensor while blind, else to the
  // landing height [m].
  double HeightToGo() const;
  // While blind: moves the hold point away from the newest LiDAR scan's nearest return at the
  // UAV's height, so that it stays keep_out away.
  void KeepOff();

  const SimOptions& o_;
  LiveMaps& maps_;
  bool enabled_;
  double dt_;
  bool lidar_seen_ = false, depth_seen_ = false;  // scans during the step being observed
  double lidar_at_ = 0.0, depth_at_ = 0.0;        // the newest scans' times [s]
  double t_ = 0.0;
  bool blind_ = false;  // the odometry was stale at the last observation
  // The newest LiDAR scan's nearest return at the UAV's height, placed from the known position
  // by its measured offset [m].
  Vec2 nearest_ = Vec2::Zero();
  bool nearest_valid_ = false;
  double below_ = 0.0;  // the newest downward scan's nearest return below the sensor [m]
  bool below_valid_ = false;
  Vec3 p_ = Vec3::Zero(), v_ = Vec3::Zero();  // the known state (estimate or dead reckoning)
  Action action_ = Action::kFly;
  Vec3 hold_p_ = Vec3::Zero();  // the stopping point (the landing's target below it)
  std::string reason_, stop_reason_;
  int holds_ = 0;
  double held_s_ = 0.0;
};

}  // namespace asip
