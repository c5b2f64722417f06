// The plan a flight flies: read from its file, or made here from the scene (with a planner
// options file when given). Shared by `asip simulate` and the ROS onboard node; the header
// stays free of the planner's headers so that C++17 code (the ROS adapter) includes it.
#pragma once

#include <string>

#include "world/plan.h"
#include "world/scene.h"

namespace asip {

/// LoadPlan(plan_path) when plan_path is non-empty, else PlanScene(scene, method, options)
/// with the options of plan_config_path (the defaults when empty). Throws InputError for bad
/// files, std::invalid_argument for an unknown method.
Plan LoadOrMakePlan(const Scene& scene, const std::string& plan_path,
                    const std::string& method = "asip", const std::string& plan_config_path = "");

}  // namespace asip
