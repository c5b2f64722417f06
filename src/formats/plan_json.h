// Reading and writing plan (asip-plan/1) and run (asip-run/1) files, SPEC section 3, with
// errors that name the file and the JSON path of the problem.
#pragma once

#include <string>
#include <variant>

#include "world/plan.h"

namespace asip {

Plan PlanFromJson(const nlohmann::ordered_json& j, const std::string& path_prefix = "");
nlohmann::ordered_json PlanToJson(const Plan& plan);
Run RunFromJson(const nlohmann::ordered_json& j);
nlohmann::ordered_json RunToJson(const Run& run);

/// A file that holds either a plan or a run, told apart by its "format".
using PlanOrRun = std::variant<Plan, Run>;
/// Parses a plan or run from JSON text; `file` names the source in error messages. Throws
/// InputError "FILE: PATH: what is wrong".
PlanOrRun PlanOrRunFromJsonText(const std::string& text, const std::string& file);
/// Reads a plan or run file; throws InputError "FILE: PATH: what is wrong".
PlanOrRun LoadPlanOrRun(const std::string& path);
/// LoadPlanOrRun of a plan; throws InputError "FILE: format: a run file, expected a plan
/// (asip-plan/1)" for a run.
Plan LoadPlan(const std::string& path);
/// LoadPlanOrRun of a run; throws InputError "FILE: format: a plan file, expected a run
/// (asip-run/1)" for a plan.
Run LoadRun(const std::string& path);

void SavePlan(const Plan& plan, const std::string& path);
void SaveRun(const Run& run, const std::string& path);

}  // namespace asip
