// A mission flown sortie by sortie on a battery: each sortie takes off at its home, flies its
// viewpoints, flies to its landing point and lands; the battery is swapped there and the next
// sortie takes off. The live maps, the coverage repair's state and the route stay from one
// sortie to the next: one flight, interrupted by landings. While a sortie flies, the way home
// from the UAV's position is re-estimated on the live map (the flight-time estimate of
// world/flight_time.h along the guide search's path); when the energy left falls below what it
// needs (times a margin) plus the reserve, the UAV abandons the sortie and flies home, and the
// viewpoints it did not reach move to the front of the next sortie (a sortie is appended when
// it was the last). A battery that runs flat in flight ends the mission. Internal to the
// simulator.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "sim/battery.h"
#include "sim/flight.h"

namespace asip {
namespace sim_internal {

/// Flies viewpoints [i, *end) of `route` (mission.cpp): cluster flight with stop-mode legs
/// where it hands a viewpoint over, or stop mode throughout; *end grows with the replacements
/// of coverage repair, skips go to *unreachable, the progress counts from `first`. Returns
/// *end when every viewpoint was flown, else the first one not flown (the battery called the
/// UAV home).
size_t FlyViewpoints(Flight* flight, Route* route, size_t i, size_t* end, size_t first,
                     std::vector<Unreachable>* unreachable, const SimOptions& options);

/// A sortie of the route: its viewpoints [begin, end), from `home` to `land`.
struct RouteSortie {
  size_t begin = 0, end = 0;
  Vec3 home = Vec3::Zero(), land = Vec3::Zero();
};

/// The route of a flight on a battery, cut into sorties.
struct SortieRoute {
  Route route;
  std::vector<RouteSortie> sorties;
  double capacity_s = 0.0;  ///< C [s of hover]
  double reserve_s = 0.0;   ///< F C [s of hover]
};

/// The battery in flight: drains it, re-estimates the way home, calls the UAV home, and notes a
/// flat battery or a way home that failed.
class SortieWatch {
 public:
  SortieWatch(double capacity_s, double reserve_s, const BatteryOptions& o, const UavLimits& uav);

  /// A sortie `id` takes off at time t [s] toward landing point `land`.
  void Begin(int id, const Vec3& land, double t);
  /// One physics step of dt [s] airborne at time t, position p and vertical speed vz.
  void Drain(double dt, double t, const Vec3& p, double vz);
  /// Whether the way home is due for a new estimate at time t (at check_hz).
  bool CheckDue(double t) const;
  /// The way home at time t: braking for brake_s to the stopping point p, then from rest
  /// along `path` (from p to the landing point); calls the UAV home when the energy left is
  /// below its energy times the margin plus the reserve.
  void Check(double t, const Vec3& p, double brake_s, const std::vector<Vec3>& path);
  /// The mission ends: the way home failed.
  void Fail(const std::string& why);
  /// A full battery.
  void Swap();

  const Vec3& land() const { return land_; }
  bool returning() const { return returning_; }
  bool dead() const { return dead_; }
  /// Why the mission ends (a flat battery, a failed way home); "" while it goes on.
  const std::string& stop() const { return stop_; }
  const Battery& battery() const { return battery_; }

 private:
  Battery battery_;
  BatteryOptions o_;
  UavLimits uav_;
  double reserve_s_;
  Vec3 land_ = Vec3::Zero();
  int sortie_ = 0;
  double takeoff_t_ = 0.0;
  double last_check_t_ = 0.0;
  bool checked_ = false;  // the way home was estimated in this sortie
  bool returning_ = false, dead_ = false;
  std::string stop_;
};

/// Where the UAV at p moving at v comes to rest braking at a_max, and how long that takes [m, s].
Vec3 StoppingPoint(const Vec3& p, const Vec3& v, const UavLimits& uav);
double StoppingTime(const Vec3& v, const UavLimits& uav);

/// The route of a flight on a battery: the plan's sorties in flying order, each viewpoint's leg
/// along its sortie's path, or for a plan without sorties `single`'s viewpoints [first, end)
/// as one sortie from `start` back to it. nullopt when the flight has no battery (neither
/// battery.capacity_s nor plan sorties).
/// @throws std::invalid_argument for a plan with sorties and no settings.sorties.max_flight_s
/// when battery.capacity_s is 0, or with first_viewpoint or max_viewpoints set.
std::optional<SortieRoute> PlanSortieRoute(const Plan& plan, const SimOptions& o, const Vec3& start,
                                           const Route& single, size_t first, size_t end);

/// Flies `sr` sortie by sortie with `flight`; the result of Flight::Finish with the skips, the
/// battery's log and, when the battery stopped the mission, its stop_reason.
SimResult FlySorties(Flight* flight, SortieRoute sr, const SimOptions& o);

}  // namespace sim_internal
}  // namespace asip
