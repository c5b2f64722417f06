// The simulator's options from a JSON config file (`asip simulate --sim-config FILE`, the
// mission benches), with the keys SimOptionsToJson writes, so a run's `settings.sim` can be
// fed back as a config.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "sim/mission.h"
#include "world/plan.h"

namespace asip {

/// Overrides the fields of `base` present in j: the keys of SimOptionsToJson, the sections
/// `view` (with `view.planner`), `mpc`, `follow` and `map` included; `view_adaptation` is
/// "nominal", "yaw" or "yaw+position", and `adapt: false` means nominal (and contradicts any
/// other mode); both set SimOptions::view.adaptation. Then ValidateSimOptions.
/// @throws InputError "FILE: KEY.PATH: what is wrong" for an unknown key, a wrong type, a
/// non-finite number or a value out of range, and "FILE: simulate: ..." when the whole fails
/// ValidateSimOptions.
SimOptions SimOptionsFromJson(const nlohmann::ordered_json& j, const std::string& file,
                              SimOptions base = {});
/// Reads a config file over `base`; `base` itself when path is empty.
SimOptions LoadSimOptions(const std::string& path, const SimOptions& base = {});

/// The options an interrupted run was flown with (its settings.sim; the defaults for the keys it
/// lacks), for resuming it: without the abort (abort_at_s 0). Throws InputError "RUN_FILE:
/// settings.sim: KEY: what is wrong".
SimOptions ResumeOptionsOf(const Run& run, const std::string& run_file);

}  // namespace asip
