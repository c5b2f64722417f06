// Mission benchmark and soak reports (see mission_report.h).
#include "harness/mission_report.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <ostream>

#include "harness/bench_global.h"
#include "harness/bench_report.h"

namespace asip {

namespace {

nlohmann::ordered_json SampleJson(const MissionSample& s, bool with_faults) {
  nlohmann::ordered_json j;
  j["index"] = s.index;
  j["config"] = s.config;
  j["scene_seed"] = s.scene_seed;
  j["obstacles"] = s.obstacles;
  j["execution"] = ToString(s.execution);
  j["handovers"] = s.handovers;
  j["motion_replans"] = s.motion_replans;
  j["limit_s"] = s.limit_s;
  j["noise_std_m"] = s.noise_std_m;
  j["first_viewpoint"] = s.first_viewpoint;
  j["viewpoints_flown"] = s.viewpoints_flown;
  j["visited"] = s.visited;
  j["unreachable"] = s.unreachable;
  j["coverage"] = s.coverage;
  if (s.occluded_region_coverage >= 0) {
    j["occluded_region_coverage"] = s.occluded_region_coverage;
  } else {
    j["occluded_region_coverage"] = nullptr;
  }
  j["length_m"] = s.length_m;
  j["duration_s"] = s.duration_s;
  j["min_clearance_m"] = s.min_clearance_m;
  j["collisions"] = s.collisions;
  j["hang"] = s.hang;
  j["crashed"] = s.crashed;
  if (s.crashed) j["error"] = s.error;
  j["sim_time_s"] = s.sim_time_s;
  j["wall_time_s"] = s.wall_time_s;
  j["unreachable_reasons"] = s.reasons;
  j["outcome"] = s.outcome;
  if (!s.stop_reason.empty()) j["stop_reason"] = s.stop_reason;
  j["link_holds"] = s.link_holds;
  j["link_hold_s"] = s.link_hold_s;
  if (s.min_person_distance_m >= 0) {
    j["min_person_distance_m"] = s.min_person_distance_m;
  } else {
    j["min_person_distance_m"] = nullptr;
  }
  if (s.battery) {
    j["battery"] = {{"capacity_s", s.battery_capacity_s},
                    {"sorties", s.sorties},
                    {"early_returns", s.early_returns},
                    {"battery_deaths", s.battery_deaths},
                    {"max_sortie_s", s.max_sortie_s}};
  }
  if (s.abort_at_s >= 0) {
    j["abort_resume"] = {{"abort_at_s", s.abort_at_s},
                         {"aborted_coverage", s.aborted_coverage},
                         {"resumed_coverage", s.resumed_coverage},
                         {"resumed_collisions", s.resumed_collisions},
                         {"resumed_unreachable", s.resumed_unreachable}};
  }
  if (with_faults) {
    j["faults"] = s.fault_names;
    j["fault_options"] = FaultOptionsToJson(s.faults);
  }
  return j;
}

// The q-quantile (0..1) of v by the nearest rank; 0 for none.
double Quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const size_t k = static_cast<size_t>(std::ceil(q * static_cast<double>(v.size())));
  return v[std::min(v.size() - 1, k > 0 ? k - 1 : 0)];
}

// The soak's distribution figures: per-mission min clearance quantiles, mean coverage, the
// least distance to a walking person, over the missions that did not crash.
struct SoakFigures {
  double clearance_min = 0, clearance_p1 = 0, clearance_median = 0, mean_coverage = 0;
  double person_min = -1.0;  // -1: no person
};

SoakFigures Figures(const MissionBenchReport& r) {
  std::vector<double> clr;
  double cov = 0.0;
  SoakFigures f;
  for (const MissionSample& s : r.samples) {
    if (s.crashed) continue;
    clr.push_back(s.min_clearance_m);
    cov += s.coverage;
    if (s.min_person_distance_m >= 0 &&
        (f.person_min < 0 || s.min_person_distance_m < f.person_min)) {
      f.person_min = s.min_person_distance_m;
    }
  }
  f.clearance_min = Quantile(clr, 0.0);
  f.clearance_p1 = Quantile(clr, 0.01);
  f.clearance_median = Quantile(clr, 0.5);
  f.mean_coverage = clr.empty() ? 0.0 : cov / static_cast<double>(clr.size());
  return f;
}

// The missions flown on a battery, summed: sorties, early returns, deaths, the longest sortie
// against its battery's capacity; count 0 when none was.
struct BatteryFigures {
  int missions = 0, sorties = 0, early_returns = 0, battery_deaths = 0;
  double max_sortie_s = 0.0, max_sortie_ratio = 0.0;
};

BatteryFigures SumBattery(const MissionBenchReport& r) {
  BatteryFigures f;
  for (const MissionSample& s : r.samples) {
    if (!s.battery || s.crashed) continue;
    ++f.missions;
    f.sorties += s.sorties;
    f.early_returns += s.early_returns;
    f.battery_deaths += s.battery_deaths;
    f.max_sortie_s = std::max(f.max_sortie_s, s.max_sortie_s);
    if (s.battery_capacity_s > 0) {
      f.max_sortie_ratio = std::max(f.max_sortie_ratio, s.max_sortie_s / s.battery_capacity_s);
    }
  }
  return f;
}

// The missions aborted and resumed: the resumed run's coverage minus the whole flight's, in
// points; count 0 when none was.
struct ResumeFigures {
  int missions = 0, collisions = 0;
  double mean_diff_pts = 0.0, max_abs_diff_pts = 0.0, mean_aborted_coverage = 0.0;
};

ResumeFigures SumResumes(const MissionBenchReport& r) {
  ResumeFigures f;
  for (const MissionSample& s : r.samples) {
    if (s.abort_at_s < 0 || s.crashed) continue;
    ++f.missions;
    const double diff = 100.0 * (s.resumed_coverage - s.coverage);
    f.mean_diff_pts += diff;
    f.max_abs_diff_pts = std::max(f.max_abs_diff_pts, std::abs(diff));
    f.mean_aborted_coverage += s.aborted_coverage;
    f.collisions += s.resumed_collisions;
  }
  if (f.missions > 0) {
    f.mean_diff_pts /= f.missions;
    f.mean_aborted_coverage /= f.missions;
  }
  return f;
}

double RealTimeFactor(const MissionBenchReport& r) {
  double wall = 0.0;
  for (const MissionSample& s : r.samples) wall += s.wall_time_s;
  return wall > 0 ? r.sim_time_s / wall : 0.0;
}

}  // namespace

void PrintMissionBenchTable(const MissionBenchReport& report, std::ostream& out) {
  std::map<int, std::vector<const MissionSample*>> by_config;
  for (const MissionSample& s : report.samples) by_config[s.config].push_back(&s);
  out << fmt::format("{:>6} {:>8} {:>16} {:>16} {:>16} {:>16} {:>9} {:>10} {:>11}\n", "config",
                     "missions", "coverage %", "occluded cov %", "length m", "duration s",
                     "min clr m", "collisions", "unreachable");
  auto cell = [](const std::vector<double>& v, double scale) {
    const auto [m, s] = MeanStd(v);
    return fmt::format("{:.1f} +- {:.1f}", scale * m, scale * s);
  };
  for (const auto& [config, samples] : by_config) {
    std::vector<double> cov, occ, len, dur;
    double clr = 1e9;
    int col = 0, unr = 0;
    for (const MissionSample* s : samples) {
      if (s->crashed) continue;
      cov.push_back(s->coverage);
      if (s->occluded_region_coverage >= 0) occ.push_back(s->occluded_region_coverage);
      len.push_back(s->length_m);
      dur.push_back(s->duration_s);
      clr = std::min(clr, s->min_clearance_m);
      col += s->collisions;
      unr += s->unreachable;
    }
    out << fmt::format("{:>6} {:>8} {:>16} {:>16} {:>16} {:>16} {:>9.3f} {:>10} {:>11}\n", config,
                       samples.size(), cell(cov, 100), cell(occ, 100), cell(len, 1), cell(dur, 1),
                       cov.empty() ? 0.0 : clr, col, unr);
  }
  out << fmt::format(
      "total: {} missions, {} collisions, {} crashes, {} hangs, min clearance {:.3f} m, "
      "{} visited, {} unreachable, {} unaccounted, {:.0f} s simulated in {:.0f} s "
      "({:.1f}x real time per mission)\n",
      report.samples.size(), report.collisions, report.crashes, report.hangs,
      report.min_clearance_m, report.visited, report.unreachable, report.unaccounted,
      report.sim_time_s, report.wall_time_s, RealTimeFactor(report));
  if (const BatteryFigures b = SumBattery(report); b.missions > 0) {
    out << fmt::format(
        "battery: {} missions, {} sorties, {} early returns, {} battery deaths, longest sortie "
        "{:.1f} s ({:.3f} x the battery)\n",
        b.missions, b.sorties, b.early_returns, b.battery_deaths, b.max_sortie_s,
        b.max_sortie_ratio);
  }
  if (const ResumeFigures f = SumResumes(report); f.missions > 0) {
    out << fmt::format(
        "abort and resume: {} missions, aborted coverage {:.2f} % (mean), resumed minus whole "
        "{:+.3f} points (mean), at most {:.3f} points apart, {} collisions\n",
        f.missions, 100 * f.mean_aborted_coverage, f.mean_diff_pts, f.max_abs_diff_pts,
        f.collisions);
  }
  for (const MissionSample& s : report.samples) {
    for (const std::string& r : s.reasons) {
      out << fmt::format("  mission {} (config {} seed {}): viewpoint {}\n", s.index, s.config,
                         s.scene_seed, r);
    }
  }
}

void PrintSoakTable(const MissionBenchReport& report, std::ostream& out) {
  out << fmt::format(
      "soak: {} missions, {} collisions, {} crashes, {} hangs, min clearance {:.3f} m, "
      "{} viewpoints visited, {} unreachable, {} unaccounted, wall time {:.0f} s "
      "({:.0f} s simulated, {:.1f}x real time per mission)\n",
      report.samples.size(), report.collisions, report.crashes, report.hangs,
      report.min_clearance_m, report.visited, report.unreachable, report.unaccounted,
      report.wall_time_s, report.sim_time_s, RealTimeFactor(report));
  const SoakFigures f = Figures(report);
  out << fmt::format(
      "  min clearance per mission: min {:.3f} m, 1st percentile {:.3f} m, median {:.3f} m; "
      "mean coverage {:.2f} %\n",
      f.clearance_min, f.clearance_p1, f.clearance_median, 100 * f.mean_coverage);
  std::string outcomes;
  for (const auto& [name, count] : report.outcomes) {
    outcomes += fmt::format("{}{} {}", outcomes.empty() ? "" : ", ", count, name);
  }
  out << "  outcomes: " << outcomes << "\n";
  if (f.person_min >= 0) {
    out << fmt::format("  least distance from the UAV to a walking person: {:.3f} m\n",
                       f.person_min);
  }
  for (const MissionSample& s : report.samples) {
    if (!s.crashed && !s.hang && s.collisions == 0) continue;
    out << fmt::format("  mission {} (config {} seed {} obstacles {} noise {:g} m): {}{}{}\n",
                       s.index, s.config, s.scene_seed, s.obstacles, s.noise_std_m,
                       s.crashed ? "crashed: " + s.error + " " : "", s.hang ? "hang " : "",
                       s.collisions ? fmt::format("{} collisions", s.collisions) : "");
  }
}

nlohmann::ordered_json MissionBenchToJson(const MissionBenchReport& report,
                                          const MissionBenchOptions& o) {
  nlohmann::ordered_json j;
  j["machine"] = MachineInfo();
  nlohmann::ordered_json settings;
  settings["configs"] = o.configs;
  settings["instances"] = o.instances;
  settings["seed"] = o.seed;
  settings["obstacles"] = o.obstacles;
  settings["threads"] = o.threads;
  settings["missions"] = o.missions;
  settings["max_obstacles"] = o.max_obstacles;
  settings["noise_std_m"] = o.noise_std_m;
  settings["window_viewpoints"] = o.window_viewpoints;
  settings["mission_wall_limit_s"] = o.mission_wall_limit_s;
  settings["faults"] = o.faults;
  settings["abort_resume"] = o.abort_resume;
  settings["sim"] = SimOptionsToJson(o.sim);
  nlohmann::ordered_json modes = nlohmann::ordered_json::array();
  for (ExecutionMode m : o.executions) modes.push_back(ToString(m));
  settings["executions"] = modes;
  j["settings"] = settings;
  j["missions"] = report.samples.size();
  j["collisions"] = report.collisions;
  j["crashes"] = report.crashes;
  j["hangs"] = report.hangs;
  j["min_clearance_m"] = report.min_clearance_m;
  j["unreachable_viewpoints"] = report.unreachable;
  j["visited_viewpoints"] = report.visited;
  j["unaccounted_viewpoints"] = report.unaccounted;
  j["wall_time_s"] = report.wall_time_s;
  j["sim_time_s"] = report.sim_time_s;
  j["real_time_factor"] = RealTimeFactor(report);
  const SoakFigures f = Figures(report);
  j["min_clearance_quantiles_m"] = {
      {"min", f.clearance_min}, {"p1", f.clearance_p1}, {"median", f.clearance_median}};
  j["mean_coverage"] = f.mean_coverage;
  j["outcomes"] = report.outcomes;
  if (f.person_min >= 0) {
    j["min_person_distance_m"] = f.person_min;
  } else {
    j["min_person_distance_m"] = nullptr;
  }
  if (const BatteryFigures b = SumBattery(report); b.missions > 0) {
    j["battery"] = {{"missions", b.missions},           {"sorties", b.sorties},
                    {"early_returns", b.early_returns}, {"battery_deaths", b.battery_deaths},
                    {"max_sortie_s", b.max_sortie_s},   {"max_sortie_ratio", b.max_sortie_ratio}};
  }
  if (const ResumeFigures f = SumResumes(report); f.missions > 0) {
    j["abort_resume"] = {{"missions", f.missions},
                         {"mean_aborted_coverage", f.mean_aborted_coverage},
                         {"mean_diff_points", f.mean_diff_pts},
                         {"max_abs_diff_points", f.max_abs_diff_pts},
                         {"collisions", f.collisions}};
  }
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  for (const MissionSample& s : report.samples) rows.push_back(SampleJson(s, o.faults));
  j["per_mission"] = rows;
  return j;
}

}  // namespace asip
