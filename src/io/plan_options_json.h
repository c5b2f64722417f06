// Global planning options from a JSON config file (`asip plan --config FILE`), with the same
// keys the plan's `settings` record, so a plan's settings can be fed back as a config.
#pragma once

#include <string>

#include "global/planner.h"

namespace asip {

/// Overrides fields of `base` present in j; throws InputError "FILE: KEY.PATH: what is wrong"
/// for a wrong type, a non-finite number or a value out of range.
GlobalPlanOptions PlanOptionsFromJson(const nlohmann::ordered_json& j, const std::string& file,
                                      GlobalPlanOptions base = {});
/// Reads a config file; the defaults when path is empty.
GlobalPlanOptions LoadPlanOptions(const std::string& path);

}  // namespace asip
