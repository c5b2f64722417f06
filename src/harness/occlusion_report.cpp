// Occlusion benchmark reports (see occlusion_report.h).
#include "harness/occlusion_report.h"

#include <fmt/format.h>

#include <ostream>

#include "harness/bench_global.h"
#include "harness/bench_report.h"

namespace asip {

namespace {

// SPEC key of each mode, in OcclusionModes() order.
const char* ModeKey(size_t m) {
  static const char* const kKeys[] = {"nominal", "adaptive", "adaptive_position"};
  return kKeys[m];
}

template <typename Field>
std::pair<double, double> Stat(const OcclusionBenchReport& r, size_t mode, Field field) {
  std::vector<double> v;
  for (const OcclusionScenario& s : r.scenarios) {
    if (!s.crashed && s.flights.size() > mode) v.push_back(field(s.flights[mode]));
  }
  return MeanStd(v);
}

}  // namespace

void PrintOcclusionBenchTable(const OcclusionBenchReport& r, std::ostream& out) {
  out << fmt::format(
      "{} scenarios ({} draws; excluded {}: {} overlapping the target, {} occluding nothing, "
      "{} on a viewpoint)\n",
      r.scenarios.size(), r.attempts, r.excluded, r.excluded_overlap, r.excluded_nothing,
      r.excluded_viewpoint);
  out << fmt::format("{:<18} {:>16} {:>16} {:>16} {:>16} {:>16} {:>16} {:>10} {:>9} {:>11}\n",
                     "setting", "occluded cov %", "any-yaw bound %", "window cov %", "coverage %",
                     "length m", "duration s", "collisions", "min clr m", "decision ms");
  const auto modes = OcclusionModes();
  for (size_t m = 0; m < modes.size(); ++m) {
    auto cell = [&](auto f, double scale) {
      const auto [mean, sd] = Stat(r, m, f);
      return fmt::format("{:.1f} +- {:.1f}", scale * mean, scale * sd);
    };
    int collisions = 0;
    double clr = 1e9;
    for (const OcclusionScenario& s : r.scenarios) {
      if (s.crashed || s.flights.size() <= m) continue;
      collisions += s.flights[m].collisions;
      clr = std::min(clr, s.flights[m].min_clearance_m);
    }
    out << fmt::format(
        "{:<18} {:>16} {:>16} {:>16} {:>16} {:>16} {:>16} {:>10} {:>9.3f} {:>11.2f}\n",
        ToString(modes[m]),
        cell([](const OcclusionFlight& f) { return f.occluded_region_coverage; }, 100),
        cell([](const OcclusionFlight& f) { return f.any_yaw_bound; }, 100),
        cell([](const OcclusionFlight& f) { return f.window_coverage; }, 100),
        cell([](const OcclusionFlight& f) { return f.coverage; }, 100),
        cell([](const OcclusionFlight& f) { return f.length_m; }, 1),
        cell([](const OcclusionFlight& f) { return f.duration_s; }, 1), collisions,
        clr > 1e8 ? 0.0 : clr,
        Stat(r, m, [](const OcclusionFlight& f) { return f.mean_decision_ms; }).first);
  }
  for (const OcclusionScenario& s : r.scenarios) {
    if (s.crashed) out << fmt::format("  scenario {} crashed: {}\n", s.index, s.error);
  }
  out << fmt::format("wall time {:.0f} s\n", r.wall_time_s);
}

namespace {

nlohmann::ordered_json SettingsJson(const OcclusionBenchOptions& o) {
  return {{"scenarios", o.scenarios},
          {"seed", o.seed},
          {"configs", o.configs},
          {"window", o.window},
          {"box_side_m", {o.box_side_min_m, o.box_side_max_m}},
          {"box_height_m", {o.box_height_min_m, o.box_height_max_m}},
          {"wall_gap_m", {o.wall_gap_min_m, o.wall_gap_max_m}},
          {"lateral_max_m", o.lateral_max_m},
          {"viewpoint_clearance_m", o.viewpoint_clearance_m},
          {"min_occluded_area_m2", o.min_occluded_area_m2},
          {"sim", SimOptionsToJson(o.sim)}};
}

// The figures of mode m (OcclusionModes() order) over the scenarios that did not crash.
nlohmann::ordered_json ModeJson(const OcclusionBenchReport& r, size_t m) {
  nlohmann::ordered_json k;
  auto put = [&](auto f) {
    const auto [mean, sd] = Stat(r, m, f);
    return nlohmann::ordered_json{{"mean", mean}, {"std", sd}};
  };
  const auto occ = Stat(r, m, [](const OcclusionFlight& f) { return f.occluded_region_coverage; });
  k["mean"] = occ.first;
  k["std"] = occ.second;
  k["mode"] = ToString(OcclusionModes()[m]);
  k["any_yaw_bound"] = put([](const OcclusionFlight& f) { return f.any_yaw_bound; });
  k["window_coverage"] = put([](const OcclusionFlight& f) { return f.window_coverage; });
  k["coverage"] = put([](const OcclusionFlight& f) { return f.coverage; });
  k["length_m"] = put([](const OcclusionFlight& f) { return f.length_m; });
  k["duration_s"] = put([](const OcclusionFlight& f) { return f.duration_s; });
  k["decision_ms"] = put([](const OcclusionFlight& f) { return f.mean_decision_ms; });
  int collisions = 0;
  for (const OcclusionScenario& s : r.scenarios) {
    if (!s.crashed && s.flights.size() > m) collisions += s.flights[m].collisions;
  }
  k["collisions"] = collisions;
  return k;
}

nlohmann::ordered_json ScenarioJson(const OcclusionScenario& s) {
  nlohmann::ordered_json row;
  row["index"] = s.index;
  row["config"] = s.config;
  row["scene_seed"] = s.scene_seed;
  row["viewpoint"] = s.viewpoint;
  row["box"] = {{"min", {s.box.min.x(), s.box.min.y(), s.box.min.z()}},
                {"max", {s.box.max.x(), s.box.max.y(), s.box.max.z()}}};
  row["occluded_area_m2"] = s.occluded_area_m2;
  if (s.crashed) row["error"] = s.error;
  for (size_t m = 0; m < s.flights.size(); ++m) {
    const OcclusionFlight& f = s.flights[m];
    row[ModeKey(m)] = {{"occluded_region_coverage", f.occluded_region_coverage},
                       {"any_yaw_bound", f.any_yaw_bound},
                       {"window_coverage", f.window_coverage},
                       {"coverage", f.coverage},
                       {"length_m", f.length_m},
                       {"duration_s", f.duration_s},
                       {"min_clearance_m", f.min_clearance_m},
                       {"collisions", f.collisions},
                       {"unreachable", f.unreachable},
                       {"position_shifts", f.position_shifts}};
  }
  return row;
}

}  // namespace

nlohmann::ordered_json OcclusionBenchToJson(const OcclusionBenchReport& r,
                                            const OcclusionBenchOptions& o) {
  nlohmann::ordered_json j;
  j["machine"] = MachineInfo();
  j["settings"] = SettingsJson(o);
  j["scenarios"] = r.scenarios.size();
  j["excluded"] = r.excluded;
  j["excluded_by_reason"] = {{"overlaps_target", r.excluded_overlap},
                             {"occludes_nothing", r.excluded_nothing},
                             {"on_viewpoint", r.excluded_viewpoint}};
  for (size_t m = 0; m < OcclusionModes().size(); ++m) j[ModeKey(m)] = ModeJson(r, m);
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  for (const OcclusionScenario& s : r.scenarios) rows.push_back(ScenarioJson(s));
  j["per_scenario"] = rows;
  j["wall_time_s"] = r.wall_time_s;
  return j;
}

}  // namespace asip
