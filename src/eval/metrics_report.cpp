// Metrics reports (see metrics_report.h).
#include "eval/metrics_report.h"

#include <fmt/format.h>

#include <cmath>

#include "common/files.h"
#include "formats/json_util.h"
#include "sensing/camera.h"

namespace asip {
namespace {}  // namespace

nlohmann::ordered_json GsdHistogramToJson(const GsdHistogram& h) {
  nlohmann::ordered_json bins = nlohmann::ordered_json::array();
  for (const GsdBin& b : h.bins) {
    nlohmann::ordered_json to = nullptr;  // the open last bin
    if (std::isfinite(b.to_mm)) to = b.to_mm;
    bins.push_back({{"from_mm", b.from_mm}, {"to_mm", to}, {"cells", b.cells}, {"share", b.share}});
  }
  return {{"bin_mm", kGsdBinMm},
          {"bins", bins},
          {"unseen_cells", h.unseen_cells},
          {"unseen_share", h.unseen_share}};
}

namespace {

nlohmann::ordered_json GsdToJson(const GsdSummary& g) {
  return {{"limit_mm", g.limit_mm},
          {"median_mm", g.median_mm},
          {"p95_mm", g.p95_mm},
          {"mean_incidence_deg", g.mean_incidence_deg},
          {"histogram", GsdHistogramToJson(g.histogram)}};
}

std::string FormatGsd(const GsdSummary& g, double coverage_any_gsd, int width) {
  std::string limit = "off, every seen cell counts";
  if (g.limit_mm > 0) {
    limit = fmt::format("{:g} mm/px (coverage at any GSD {:.2f} %)", g.limit_mm,
                        100.0 * coverage_any_gsd);
  }
  return fmt::format(
      "{:<{}}{}\n"
      "{:<{}}median {:.2f}, 95th percentile {:.2f} mm/px (best view of each seen cell)\n"
      "{:<{}}{:.1f} deg (covered cells, best view)\n",
      "gsd_limit", width, limit, "gsd", width, g.median_mm, g.p95_mm, "mean_incidence", width,
      g.mean_incidence_deg);
}

nlohmann::ordered_json ViolationsToJson(const std::vector<Violation>& v, size_t listed) {
  nlohmann::ordered_json by_kind = nlohmann::ordered_json::object();
  nlohmann::ordered_json first = nlohmann::ordered_json::array();
  for (const Violation& x : v) {
    by_kind[x.kind] = by_kind.value(x.kind, 0) + 1;
    if (first.size() < listed) first.push_back({{"kind", x.kind}, {"detail", x.detail}});
  }
  return {{"count", v.size()}, {"by_kind", by_kind}, {"first", first}};
}

std::string FormatViolations(const std::vector<Violation>& v, size_t listed, int width) {
  std::string s = fmt::format("{:<{}}{}\n", "violations", width, v.size());
  for (size_t i = 0; i < v.size() && i < listed; ++i) {
    s += fmt::format("  {}: {}\n", v[i].kind, v[i].detail);
  }
  if (v.size() > listed) s += fmt::format("  ... and {} more\n", v.size() - listed);
  return s;
}

std::string FormatCamera(const CameraModel& c, int width) {
  return fmt::format(
      "{:<{}}HFOV {:g} x VFOV {:g} deg, range {:g} to {:g} m, incidence <= {:g} deg, {} x {} px\n",
      "camera", width, c.hfov_deg, c.vfov_deg, c.range_min_m, c.range_max_m, c.max_incidence_deg,
      c.image_width_px, c.image_height_px);
}

constexpr size_t kListed = 5;  // violations listed in full

}  // namespace

nlohmann::ordered_json PlanMetricsToJson(const PlanMetrics& m) {
  return {{"kind", "plan"},
          {"coverage", m.coverage},
          {"coverage_any_gsd", m.coverage_any_gsd},
          {"gsd", GsdToJson(m.gsd)},
          {"length_m", m.length_m},
          {"mean_abs_dyaw_rad", m.mean_abs_dyaw_rad},
          {"flight_time_s", m.flight_time_s},
          {"n_viewpoints", m.n_viewpoints},
          {"camera", CameraToJson(m.camera)},
          {"violations", ViolationsToJson(m.violations, kListed)}};
}

nlohmann::ordered_json RunMetricsToJson(const RunMetrics& m) {
  nlohmann::ordered_json j = {{"kind", "run"},
                              {"coverage", m.coverage},
                              {"coverage_any_gsd", m.coverage_any_gsd},
                              {"gsd", GsdToJson(m.gsd)},
                              {"length_m", m.length_m},
                              {"duration_s", m.duration_s},
                              {"mean_abs_dyaw_rad", m.mean_abs_dyaw_rad},
                              {"n_visits", m.n_visits},
                              {"min_clearance_m", m.min_clearance_m},
                              {"collisions", m.collisions},
                              {"unreachable_viewpoints", m.unreachable_viewpoints},
                              {"wall_time_s", m.wall_time_s},
                              {"camera", CameraToJson(m.camera)},
                              {"violations", ViolationsToJson(m.violations, kListed)}};
  if (m.occluded_region_coverage >= 0) {
    j["occluded_region_coverage"] = m.occluded_region_coverage;
  } else {
    j["occluded_region_coverage"] = nullptr;  // no plan or nothing occluded
  }
  return j;
}

std::string FormatPlanMetrics(const PlanMetrics& m) {
  return fmt::format(
             "coverage            {:.2f} %\n"
             "length_m            {:.2f} m\n"
             "mean_abs_dyaw_rad   {:.3f} rad\n"
             "flight_time_s       {:.1f} s\n"
             "n_viewpoints        {}\n",
             100.0 * m.coverage, m.length_m, m.mean_abs_dyaw_rad, m.flight_time_s, m.n_viewpoints) +
         FormatGsd(m.gsd, m.coverage_any_gsd, 20) + FormatCamera(m.camera, 20) +
         FormatViolations(m.violations, kListed, 20);
}

std::string FormatRunMetrics(const RunMetrics& m) {
  return fmt::format(
             "coverage                  {:.2f} %\n"
             "length_m                  {:.2f} m\n"
             "duration_s                {:.1f} s\n"
             "mean_abs_dyaw_rad         {:.3f} rad ({} visits)\n"
             "min_clearance_m           {:.3f} m\n"
             "collisions                {}\n"
             "unreachable_viewpoints    {}\n"
             "occluded_region_coverage  {}\n"
             "wall_time_s               {:.2f} s\n",
             100.0 * m.coverage, m.length_m, m.duration_s, m.mean_abs_dyaw_rad, m.n_visits,
             m.min_clearance_m, m.collisions, m.unreachable_viewpoints,
             m.occluded_region_coverage < 0
                 ? std::string("n/a")
                 : fmt::format("{:.2f} %", 100.0 * m.occluded_region_coverage),
             m.wall_time_s) +
         FormatGsd(m.gsd, m.coverage_any_gsd, 26) + FormatCamera(m.camera, 26) +
         FormatViolations(m.violations, kListed, 26);
}

EvalOptions EvalOptionsFromFile(const nlohmann::ordered_json& settings, const EvalOptions& base,
                                const std::string& file) {
  try {
    return EvalOptionsFromSettings(settings, base);
  } catch (const std::runtime_error& e) {
    throw InputError(fmt::format("{}: {}", file, e.what()));
  }
}

EvalOptions EvalConfigFromJson(const nlohmann::ordered_json& j, const std::string& file) {
  if (!j.is_object()) throw InputError(fmt::format("{}: expected a JSON object", file));
  // A config's keys are a plan's settings keys, so the messages say "settings." too.
  return EvalOptionsFromFile(j, {}, file);
}

EvalOptions LoadEvalConfig(const std::string& path) {
  if (path.empty()) return {};
  return EvalConfigFromJson(ParseJson(ReadFileText(path), path), path);
}

CameraModel CameraFromConfig(const nlohmann::ordered_json& j, const std::string& file) {
  if (!j.is_object()) throw InputError(fmt::format("{}: expected a JSON object", file));
  try {
    return CameraFromJson(nlohmann::json(j));
  } catch (const std::runtime_error& e) {
    throw InputError(fmt::format("{}: {}", file, e.what()));
  }
}

CameraModel LoadCameraFile(const std::string& path) {
  return CameraFromConfig(ParseJson(ReadFileText(path), path), path);
}

PlanOrRunMetrics EvaluatePlanOrRun(const Scene& scene, const PlanOrRun& input,
                                   const EvalOptions& base, const std::string& file,
                                   const EvalOverrides& overrides) {
  const auto options = [&](const nlohmann::ordered_json& settings) {
    EvalOptions o = EvalOptionsFromFile(settings, base, file);
    o.gsd_max_mm = overrides.gsd_max_mm;
    if (overrides.camera) o.camera = *overrides.camera;
    return o;
  };
  if (const Plan* plan = std::get_if<Plan>(&input)) {
    return EvaluatePlan(scene, *plan, options(plan->settings));
  }
  const Run& run = std::get<Run>(input);
  return EvaluateRun(scene, run, options(run.settings));
}

nlohmann::ordered_json MetricsToJson(const PlanOrRunMetrics& m) {
  if (const PlanMetrics* p = std::get_if<PlanMetrics>(&m)) return PlanMetricsToJson(*p);
  return RunMetricsToJson(std::get<RunMetrics>(m));
}

std::string FormatMetrics(const PlanOrRunMetrics& m) {
  if (const PlanMetrics* p = std::get_if<PlanMetrics>(&m)) return FormatPlanMetrics(*p);
  return FormatRunMetrics(std::get<RunMetrics>(m));
}

size_t ViolationCount(const PlanOrRunMetrics& m) {
  return std::visit([](const auto& x) { return x.violations.size(); }, m);
}

}  // namespace asip
