// Metrics as JSON and as aligned text for people, and evaluation settings read from files.
#pragma once

#include <optional>
#include <string>
#include <variant>

#include "eval/evaluate.h"
#include "formats/plan_json.h"

namespace asip {

/// {"bin_mm", "bins": [{"from_mm", "to_mm" (null for the open last bin), "cells", "share"}],
/// "unseen_cells", "unseen_share"}.
nlohmann::ordered_json GsdHistogramToJson(const GsdHistogram& h);
nlohmann::ordered_json PlanMetricsToJson(const PlanMetrics& m);
nlohmann::ordered_json RunMetricsToJson(const RunMetrics& m);
std::string FormatPlanMetrics(const PlanMetrics& m);
std::string FormatRunMetrics(const RunMetrics& m);

/// Evaluation options from a JSON config (same keys as a plan's settings); `file` names its
/// source in errors. Throws InputError naming the file and field.
EvalOptions EvalConfigFromJson(const nlohmann::ordered_json& j, const std::string& file);
/// EvalConfigFromJson of a file; the defaults when path is empty.
EvalOptions LoadEvalConfig(const std::string& path);
/// A camera from a JSON object of the camera keys (section 11.2; absent keys take the
/// defaults). Throws InputError "FILE: hfov_deg: 179 is outside [0.001, 170]".
CameraModel CameraFromConfig(const nlohmann::ordered_json& j, const std::string& file);
/// CameraFromConfig of a file.
CameraModel LoadCameraFile(const std::string& path);
/// EvalOptionsFromSettings with errors prefixed by the file name.
EvalOptions EvalOptionsFromFile(const nlohmann::ordered_json& settings, const EvalOptions& base,
                                const std::string& file);

/// What `asip evaluate` changes over the settings a plan or run records.
struct EvalOverrides {
  double gsd_max_mm = 0.0;            ///< EvalOptions::gsd_max_mm [mm/px]; 0: off
  std::optional<CameraModel> camera;  ///< score with this camera instead of the recorded one
};

/// The metrics of a plan or of a run.
using PlanOrRunMetrics = std::variant<PlanMetrics, RunMetrics>;

/// What `asip evaluate` computes: the options the plan's or run's settings record over
/// `base` (EvalOptionsFromFile, errors naming `file`), then `overrides`, then EvaluatePlan
/// or EvaluateRun.
PlanOrRunMetrics EvaluatePlanOrRun(const Scene& scene, const PlanOrRun& input,
                                   const EvalOptions& base, const std::string& file,
                                   const EvalOverrides& overrides = {});
/// PlanMetricsToJson or RunMetricsToJson.
nlohmann::ordered_json MetricsToJson(const PlanOrRunMetrics& m);
/// FormatPlanMetrics or FormatRunMetrics.
std::string FormatMetrics(const PlanOrRunMetrics& m);
/// The number of violations the metrics list.
size_t ViolationCount(const PlanOrRunMetrics& m);

}  // namespace asip
