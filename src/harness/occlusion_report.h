// Table and JSON (SPEC section 7 `bench occlusion` keys) of the occlusion benchmark.
#pragma once

#include <iosfwd>
#include <nlohmann/json.hpp>

#include "harness/bench_occlusion.h"

namespace asip {

/// Mean +- std per mode of occluded-region coverage, window coverage, total coverage, length,
/// duration; exclusions by reason; collisions and decision time.
void PrintOcclusionBenchTable(const OcclusionBenchReport& report, std::ostream& out);

/// {"scenarios", "excluded", "nominal": {"mean", "std"}, "adaptive": {...},
/// "adaptive_position": {...}, "per_scenario": [...]} plus machine, settings and the other
/// figures per mode.
nlohmann::ordered_json OcclusionBenchToJson(const OcclusionBenchReport& report,
                                            const OcclusionBenchOptions& options);

}  // namespace asip
