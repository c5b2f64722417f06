// The mission benchmark's side-by-side table of execution modes (stop, clusters) on the same
// scenes: per config and mode the mission's duration, mean ground speed, coverage, skips,
// safety and computation, then the duration ratio of each mode to the first one.
#pragma once

#include <iosfwd>

#include "harness/bench_missions.h"

namespace asip {

/// Per config and mode: missions, duration, mean speed (length / duration) and its ratio to
/// v_max, true-world and occluded-region coverage, handovers, skipped, collisions, least
/// clearance, wall time, real-time factor; per config the mean over scenes of each mode's
/// duration over the first mode's and the largest coverage drop; the median time of the plans
/// made in motion.
void PrintExecutionComparison(const MissionBenchReport& report, std::ostream& out);

}  // namespace asip
