// Tables and JSON (SPEC section 7) of the closed-loop mission benchmark and of the soak.
#pragma once

#include <iosfwd>
#include <nlohmann/json.hpp>

#include "harness/bench_missions.h"

namespace asip {

/// Per-config means (coverage, occluded-region coverage, length, duration, min clearance,
/// collisions, unreachable) and the totals; every unreachable reason after the table.
void PrintMissionBenchTable(const MissionBenchReport& report, std::ostream& out);

/// The soak's summary: missions, collisions, crashes, hangs, clearance, unreachable, time, and
/// each mission that crashed, hung or collided.
void PrintSoakTable(const MissionBenchReport& report, std::ostream& out);

/// SPEC section 7 keys of `bench soak` (missions, collisions, crashes, hangs, min_clearance_m,
/// unreachable_viewpoints, wall_time_s) plus machine, settings, totals and per-mission rows.
nlohmann::ordered_json MissionBenchToJson(const MissionBenchReport& report,
                                          const MissionBenchOptions& options);

}  // namespace asip
