// A plan's tour split into sorties that each fit a battery: every sortie takes off at a take-off
// or landing point, flies a run of consecutive viewpoints of the tour and lands at a landing
// point, within a flight-time budget of T (1 - F) (T the longest flight, F the reserve).
//
// Each sortie is timed with the flight-time estimate the evaluator reports (world/flight_time.h,
// stop mode): at rest at every viewpoint, so a sortie's time is the sum of its legs' times (out
// from home, between consecutive viewpoints, back to a landing point) and the legs are timed
// once each. With the tour's order fixed, dynamic programming over the cut points (and the
// landing point of every sortie) gives the split of least total flight time: optimal for that
// order. The tour is also tried from other starting viewpoints (rotations of the closed tour,
// the last viewpoint followed by the first), in both directions, the best kept: optimal over
// the rotations and directions tried; the order itself is the single-flight tour's, a
// heuristic for the split (an order made for sorties could do better).
#pragma once

#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "world/plan.h"
#include "world/uav.h"

namespace asip {

struct SortieOptions {
  /// T, the longest flight one battery allows, the reserve included [s]; 0: one flight (off).
  double max_flight_s = 0.0;
  /// F, the share of T kept in reserve at landing, in [0, 0.9]: 0.2 lands a LiPo battery with
  /// a fifth of its charge (below it the voltage sags and the cells age), which also absorbs
  /// what the estimate does not see (tracking, re-planning, view adaptation in flight).
  double reserve = 0.2;
  /// Starting viewpoints of the closed tour tried, evenly spaced (all of them when the tour
  /// has at most this many viewpoints); 1: the tour's own start only.
  int max_rotations = 256;
  /// Also try the tour flown backwards (each rotation of it), the better kept.
  bool reverse = true;
};

/// A tour that no split into sorties fits (the message says why, on one line).
class SortieError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// The budget of one sortie, T (1 - F) [s].
double SortieBudget(const SortieOptions& options);

/// The collision-free path a -> b flown between two points, both ends included (the planner's
/// travel in the reference map; straight lines in tests).
using LegPath = std::function<std::vector<Vec3>(const Vec3& a, const Vec3& b)>;

/// What a split costs against the single flight.
struct SortieSplit {
  std::vector<Sortie> sorties;
  double total_s = 0.0;       ///< sum of the sorties' flight times [s]
  double single_s = 0.0;      ///< the one flight through the tour from homes[0], not back [s]
  double max_sortie_s = 0.0;  ///< longest sortie [s]
  int rotation = 0;           ///< tour position the first sortie starts at
  bool reversed = false;      ///< the tour is flown backwards (rotation counts from its end)
  int rotations_tried = 0;    ///< rotations compared, both directions
};

/// Splits `plan`'s tour (its viewpoints in order) into sorties of at most SortieBudget(options)
/// each, of least total flight time for the tour's order and the rotations tried. homes[0] is
/// the take-off point of the first sortie; every sortie lands at one of `homes` and the next
/// takes off there. A sortie starts at yaw 0. Throws std::invalid_argument for options out of
/// range, SortieError with one line where no split fits:
/// "viewpoint 12 at (3.10, 4.20, 1.50): its round trip from the take-off point takes 312.4 s,
/// more than the 240.0 s a sortie may fly (300 s less the 20 % reserve)", or "no split into
/// sorties of at most ... s lands at reachable landing points" when none exists.
SortieSplit SplitIntoSorties(const Plan& plan, const std::vector<Vec3>& homes, const LegPath& leg,
                             const UavLimits& uav, const SortieOptions& options);

/// The record of a split in a plan's metrics (docs/spec.md section 10.2): count, flight_time_s,
/// single_flight_time_s, ratio, max_sortie_s, budget_s, rotation, reversed, rotations_tried.
nlohmann::ordered_json SortieMetrics(const SortieSplit& split, const SortieOptions& options);

/// One line of the record for people: "3 sorties of at most 240.0 s (the longest 236.1 s):
/// 702.4 s in all, 1.08 x the single flight (650.2 s)".
std::string FormatSortieRecord(const nlohmann::ordered_json& record);

/// The plan's settings record of the options: {max_flight_s, reserve, max_rotations, reverse}.
nlohmann::ordered_json SortieOptionsToJson(const SortieOptions& options);

}  // namespace asip
