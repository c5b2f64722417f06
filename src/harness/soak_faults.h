// The soak's fault draws (`asip bench soak --faults`): per mission, the odometry estimate's
// errors and a random set of faults, drawn from their own stream so that the missions
// themselves (scenes, obstacles, windows) are those of the soak without faults.
#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "sim/faults.h"
#include "world/plan.h"

namespace asip {

/// What one mission's draw asks for; the person's path is placed once the plan is known.
struct SoakFaultDraw {
  FaultOptions faults;             ///< all but the person's path
  double person_from = -1.0;       ///< the person walks between the window's viewpoints at these
  double person_to = -1.0;         ///< fractions of it; < 0: no person [-]
  std::vector<std::string> names;  ///< the faults drawn, e.g. "lidar_dropout"
};

/// The draw of mission `index` from `rng` (the fault stream): the estimate's small noise always
/// (position 0.01 m, velocity 0.02 m/s, yaw 0.005 rad), each fault with its probability.
SoakFaultDraw DrawSoakFaults(std::mt19937_64& rng, uint64_t seed);

/// The person's path between viewpoints [first, first + count) of `plan` at the draw's
/// fractions (a straight walk between the two, at the floor); nothing without a person.
void PlacePerson(const Plan& plan, int first, int count, SoakFaultDraw* draw);

/// The mission's outcome from the way it ended: "crashed", "landed", "timed out" or
/// "completed".
std::string SoakOutcome(bool crashed, bool timed_out, const std::string& stop_reason);

}  // namespace asip
