// Global planning options from a JSON config file (`asip plan --config FILE`), with the same
// keys the plan's `settings` record, so a plan's settings can be fed back as a config.
#pragma once

#include <string>

#include "global/planner.h"

namespace asip {

/// The options as a config holding every method's section (camera, cell_size_m, uav, travel,
/// asip, flat, fc-style, hcpp-style): the keys PlanOptionsFromJson knows. A plan's settings
/// hold the first four and its own method's section.
nlohmann::ordered_json PlanOptionsToJson(const GlobalPlanOptions& o);

/// Overrides fields of `base` present in j; throws InputError "FILE: KEY.PATH: what is wrong"
/// for a wrong type, a non-finite number, a value out of range or an unknown key.
GlobalPlanOptions PlanOptionsFromJson(const nlohmann::ordered_json& j, const std::string& file,
                                      GlobalPlanOptions base = {});
/// Reads a config file; the defaults when path is empty.
GlobalPlanOptions LoadPlanOptions(const std::string& path);

}  // namespace asip
