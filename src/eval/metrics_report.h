// Metrics as JSON and as aligned text for people, and evaluation settings read from files.
#pragma once

#include <string>

#include "eval/evaluate.h"

namespace asip {

nlohmann::ordered_json PlanMetricsToJson(const PlanMetrics& m);
nlohmann::ordered_json RunMetricsToJson(const RunMetrics& m);
std::string FormatPlanMetrics(const PlanMetrics& m);
std::string FormatRunMetrics(const RunMetrics& m);

/// Evaluation options from a JSON config file (same keys as a plan's settings); the
/// defaults when path is empty. Throws InputError naming the file and field.
EvalOptions LoadEvalConfig(const std::string& path);
/// A camera from a JSON file holding an object of the camera keys (section 11.2; absent
/// keys take the defaults). Throws InputError "FILE: hfov_deg: 179 is outside [0.001, 170]".
CameraModel LoadCameraFile(const std::string& path);
/// EvalOptionsFromSettings with errors prefixed by the file name.
EvalOptions EvalOptionsFromFile(const nlohmann::ordered_json& settings, const EvalOptions& base,
                                const std::string& file);

}  // namespace asip
