// Tables for people and JSON with the SPEC section 7 keys for the scenario benchmarks, with
// the machine and the settings that produced them.
#pragma once

#include <iosfwd>
#include <nlohmann/json.hpp>

#include "harness/bench_global.h"

namespace asip {

/// hostname, cores, compiler, build type.
nlohmann::ordered_json MachineInfo();

/// The table; `gsd_mm` names the view-quality column.
void PrintGlobalBenchTable(const GlobalBenchReport& report, double gsd_mm, std::ostream& out);
nlohmann::ordered_json GlobalBenchToJson(const GlobalBenchReport& report,
                                         const GlobalBenchOptions& options);

}  // namespace asip
