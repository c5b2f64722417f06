// The battery of a simulated flight: a flight-time budget counted in seconds of hover, drained
// in proportion to the time airborne and faster while climbing, and the rule that sends the UAV
// home before the energy left no longer covers the way back and the reserve.
//
// Energy is measured in seconds of hover: a full battery of capacity C keeps the UAV hovering
// for C seconds. Airborne, the drain rate is 1 + k max(0, vz) per second (k = climb_factor, per
// m/s of climb rate): lifting the UAV's weight m g at vz costs m g vz on top of the hover power
// P_h, so k = m g / P_h, about 0.05 to 0.1 s/m for a small indoor multirotor (P_h of 100 to
// 200 W per kg); level flight at the simulator's speeds (1 m/s) costs about what hover costs.
// Descending is counted as hover. On the ground nothing is drained: the battery is swapped
// there.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "geometry/types.h"

namespace asip {

/// The `battery` section of the simulator options (docs/spec.md section 13.7).
struct BatteryOptions {
  /// C, the flight time of a full battery in hover [s]; 0: the plan's sorties.max_flight_s
  /// when the plan has sorties, else no battery (the flight of a plan without sorties).
  double capacity_s = 0.0;
  /// F, the share of C kept for landing: the UAV heads home when the energy left falls below
  /// the way home plus F C; negative: the plan's sorties.reserve (0.2 without one) [-].
  double reserve = -1.0;
  /// k, the extra drain per m/s of climb rate [s of hover per m climbed] (see above).
  double climb_factor = 0.1;
  /// The way home is estimated (world/flight_time.h, stop mode, from rest) and multiplied by
  /// this: the flown way is slower than the estimate (the MPC's reference cruises at
  /// follow.v_ref, below v_max; re-planning around what the sensors find) [-].
  double home_margin = 1.25;
  /// How often the way home is re-estimated on the live map while a sortie flies [Hz].
  double check_hz = 1.0;
  /// Time a battery swap takes on the ground, between two sorties; not flown and not in the
  /// run's duration_s (metrics.battery.swap_time_s adds it up) [s].
  double swap_s = 120.0;
};

/// The record of the options (every key).
nlohmann::ordered_json BatteryOptionsToJson(const BatteryOptions& o);

/// @throws std::invalid_argument for an option out of its range.
void ValidateBatteryOptions(const BatteryOptions& o);

/// The drain rate at vertical speed vz [m/s]: 1 + climb_factor max(0, vz) airborne, 0 on the
/// ground [s of hover per s].
double DrainRate(double vz, bool airborne, double climb_factor);

/// The energy the way home needs: margin (home_s + climb_factor max(0, climb_m)), with
/// home_s its estimated flight time and climb_m the height gained on it [s of hover].
double HomeEnergy(double home_s, double climb_m, double climb_factor, double margin);

/// Whether the UAV must head home now: energy_s < home_energy_s + reserve_s.
bool MustReturnHome(double energy_s, double home_energy_s, double reserve_s);

/// One sortie as flown: from a take-off to a landing (or to where the mission stopped).
struct SortieRecord {
  int id = 0;                   ///< rank in flying order, from 0
  Vec3 home = Vec3::Zero();     ///< take-off position [m]
  Vec3 land = Vec3::Zero();     ///< landing position [m]
  std::vector<int> visited;     ///< viewpoint ids visited, in order
  std::vector<int> skipped;     ///< viewpoint ids skipped, in order
  std::vector<int> deferred;    ///< viewpoint ids left for the next sortie by an early return
  double takeoff_t = 0.0;       ///< mission time of the take-off [s]
  double flight_time_s = 0.0;   ///< take-off to landing (or to the stop) [s]
  double energy_used_s = 0.0;   ///< energy drained [s of hover]
  bool returned_early = false;  ///< the battery sent the UAV home before the sortie's end
  bool landed = false;          ///< it reached its landing point (false: the mission stopped)
};

/// The battery's part of a run (empty when the flight had no battery).
struct BatteryLog {
  bool on = false;          ///< the flight had a battery
  double capacity_s = 0.0;  ///< C [s]
  double reserve_s = 0.0;   ///< F C [s]
  double swap_s = 0.0;      ///< time of one swap [s]
  std::vector<SortieRecord> sorties;
  int early_returns = 0;   ///< sorties the battery sent home early
  int battery_deaths = 0;  ///< the battery ran flat in flight (the mission stopped)
};

/// The run's metrics of the log (docs/spec.md section 10.3): sorties_flown, early_returns,
/// battery_deaths, battery {capacity_s, reserve_s, swap_s, swaps, swap_time_s} and sorties.
void RecordBatteryLog(const BatteryLog& log, nlohmann::ordered_json* metrics);

/// The log of a run's metrics (RecordBatteryLog's keys; `on` when they hold `sorties`).
/// Throws nlohmann::json's errors for a wrong type.
BatteryLog BatteryLogFromMetrics(const nlohmann::ordered_json& metrics);

/// One line for people: "3 sorties (the longest 251.2 s of 300 s), 1 early return, 0 battery
/// deaths".
std::string FormatBatteryLog(const BatteryLog& log);

/// A battery's charge: full at construction and after each swap.
class Battery {
 public:
  /// @throws std::invalid_argument for a capacity <= 0 or a negative climb factor.
  Battery(double capacity_s, double climb_factor);

  /// dt seconds airborne at vertical speed vz [s, m/s]; the energy stops at 0.
  void Drain(double dt_s, double vz);
  /// A full battery.
  void Swap() { energy_s_ = capacity_s_; }

  double capacity_s() const { return capacity_s_; }
  double energy_s() const { return energy_s_; }              ///< energy left [s of hover]
  double used_s() const { return capacity_s_ - energy_s_; }  ///< since the last swap
  bool empty() const { return energy_s_ <= 0.0; }

 private:
  double capacity_s_;
  double climb_factor_;
  double energy_s_;
};

}  // namespace asip
