// The side-by-side table of execution modes (see execution_report.h).
#include "harness/execution_report.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <ostream>
#include <utility>
#include <vector>

#include "harness/bench_global.h"

namespace asip {

namespace {

double Median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const size_t h = v.size() / 2;
  return v.size() % 2 ? v[h] : 0.5 * (v[h - 1] + v[h]);
}

// The q-quantile (0..1) of v, nearest rank; 0 for none.
double Quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const size_t rank = static_cast<size_t>(std::ceil(q * static_cast<double>(v.size())));
  return v[std::clamp<size_t>(rank, 1, v.size()) - 1];
}

// One row of the table: the means over the config's missions flown in one mode.
void PrintRow(int config, ExecutionMode mode, const std::vector<const MissionSample*>& samples,
              std::ostream& out) {
  std::vector<double> dur, speed, ratio, cov, occ, limit;
  double clr = 1e9, wall = 0.0, sim = 0.0;
  int col = 0, skipped = 0, handovers = 0, flown = 0;
  for (const MissionSample* s : samples) {
    if (s->crashed) continue;
    ++flown;
    dur.push_back(s->duration_s);
    if (s->limit_s > 0) limit.push_back(s->duration_s / s->limit_s);
    const double v = s->duration_s > 0 ? s->length_m / s->duration_s : 0.0;
    speed.push_back(v);
    ratio.push_back(v / s->v_max_m_s);
    cov.push_back(s->coverage);
    if (s->occluded_region_coverage >= 0) occ.push_back(s->occluded_region_coverage);
    clr = std::min(clr, s->min_clearance_m);
    col += s->collisions;
    skipped += s->unreachable;
    handovers += s->handovers;
    wall += s->wall_time_s;
    sim += s->sim_time_s;
  }
  const auto mean = [](const std::vector<double>& v, double scale) {
    return fmt::format("{:.2f}", scale * MeanStd(v).first);
  };
  out << fmt::format(
      "{:>6} {:>9} {:>8} {:>10} {:>8} {:>7} {:>8} {:>9} {:>9} {:>9} {:>7} {:>10} {:>9} {:>9} "
      "{:>6}\n",
      config, ToString(mode), flown, mean(dur, 1), mean(speed, 1), mean(ratio, 1),
      limit.empty() ? "-" : mean(limit, 1), mean(cov, 100), occ.empty() ? "-" : mean(occ, 100),
      handovers, skipped, col, fmt::format("{:.3f}", flown ? clr : 0.0),
      fmt::format("{:.1f}", wall), wall > 0 ? fmt::format("{:.1f}", sim / wall) : "-");
}

}  // namespace

void PrintExecutionComparison(const MissionBenchReport& report, std::ostream& out) {
  // (config, scene seed) -> the samples of each mode, in the order flown.
  std::map<std::pair<int, uint64_t>, std::vector<const MissionSample*>> scenes;
  std::map<int, std::map<ExecutionMode, std::vector<const MissionSample*>>> rows;
  std::vector<ExecutionMode> modes;
  std::vector<double> replan_times;
  for (const MissionSample& s : report.samples) {
    scenes[{s.config, s.scene_seed}].push_back(&s);
    rows[s.config][s.execution].push_back(&s);
    if (std::find(modes.begin(), modes.end(), s.execution) == modes.end()) {
      modes.push_back(s.execution);
    }
    replan_times.insert(replan_times.end(), s.replan_times_s.begin(), s.replan_times_s.end());
  }
  out << fmt::format(
      "{:>6} {:>9} {:>8} {:>10} {:>8} {:>7} {:>8} {:>9} {:>9} {:>9} {:>7} {:>10} {:>9} {:>9} "
      "{:>6}\n",
      "config", "execution", "missions", "duration s", "speed", "/v_max", "/limit", "coverage%",
      "occluded%", "handovers", "skipped", "collisions", "min clr m", "wall s", "rtf");
  for (const auto& [config, by_mode] : rows) {
    for (ExecutionMode mode : modes) {
      const auto it = by_mode.find(mode);
      if (it != by_mode.end()) PrintRow(config, mode, it->second, out);
    }
  }
  // Per config: each mode's duration over the first mode's, and the largest coverage drop.
  for (size_t m = 1; m < modes.size(); ++m) {
    std::map<int, std::vector<double>> ratios;
    std::map<int, double> drop;
    for (const auto& [key, samples] : scenes) {
      const MissionSample* base = nullptr;
      const MissionSample* other = nullptr;
      for (const MissionSample* s : samples) {
        if (s->crashed) continue;
        if (s->execution == modes[0]) base = s;
        if (s->execution == modes[m]) other = s;
      }
      if (!base || !other || !(base->duration_s > 0)) continue;
      ratios[key.first].push_back(other->duration_s / base->duration_s);
      drop[key.first] = std::max(drop[key.first], base->coverage - other->coverage);
    }
    for (const auto& [config, r] : ratios) {
      const auto [mean, sd] = MeanStd(r);
      out << fmt::format(
          "config {}: duration {} / {} = {:.3f} +- {:.3f} (max {:.3f}) over {} scenes, largest "
          "coverage drop {:.2f} points\n",
          config, ToString(modes[m]), ToString(modes[0]), mean, sd,
          *std::max_element(r.begin(), r.end()), r.size(), 100 * drop[config]);
    }
  }
  out << fmt::format(
      "plans made in motion: {}, median computation time {:.1f} ms, 95th percentile {:.1f} ms\n",
      replan_times.size(), 1e3 * Median(replan_times), 1e3 * Quantile(replan_times, 0.95));
}

}  // namespace asip
