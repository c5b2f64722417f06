// Benchmark tables and JSON (see bench_report.h).
#include "harness/bench_report.h"

#include <fmt/format.h>
#include <unistd.h>

#include <ostream>
#include <thread>

#include "eval/metrics_report.h"
#include "global/planning_context.h"

namespace asip {

nlohmann::ordered_json MachineInfo() {
  char host[256] = {0};
  gethostname(host, sizeof(host) - 1);
  return {{"hostname", host},
          {"hardware_threads", std::thread::hardware_concurrency()},
          {"compiler", fmt::format("g++ {}.{}.{}", __GNUC__, __GNUC_MINOR__, __GNUC_PATCHLEVEL__)},
#ifdef NDEBUG
          {"build", "Release"}
#else
          {"build", "Debug"}
#endif
  };
}

void PrintGlobalBenchTable(const GlobalBenchReport& report, double gsd_mm, std::ostream& out) {
  const std::string gsd = fmt::format("cov@{:g}mm %", gsd_mm);
  out << fmt::format(
      "{:<7} {:<11} {:>3}  {:>15}  {:>16}  {:>13}  {:>16}  {:>15}  {:>5}  {:>7}  {:>5} {:>5} "
      "{:>5}  {:>9} {:>8}  {:>5}\n",
      "config", "method", "n", "coverage %", "length m", "|dYaw| rad", "flight s", gsd, "inc",
      "s/m2", "ft/b", "dy/b", "len/b", "plan s", "max s", "vps");
  int last = -1;
  for (const GlobalBenchRow& r : report.rows) {
    if (r.config != last && last >= 0) out << "\n";
    last = r.config;
    out << fmt::format(
        "{:<7} {:<11} {:>3}  {:>7.2f} +- {:<5.2f}  {:>7.1f} +- {:<6.1f}  {:>5.2f} +- {:<4.2f}  "
        "{:>7.1f} +- {:<5.1f}  {:>6.2f} +- {:<5.2f}  {:>5.1f}  {:>7.3f}  {:>5.2f} {:>5.2f} "
        "{:>5.2f}  "
        "{:>9.3f} {:>8.3f}  {:>5.0f}\n",
        r.config, r.method, r.instances, 100 * r.coverage_mean, 100 * r.coverage_std,
        r.length_m_mean, r.length_m_std, r.dyaw_rad_mean, r.dyaw_rad_std, r.flight_time_s_mean,
        r.flight_time_s_std, 100 * r.coverage_at_gsd_mean, 100 * r.coverage_at_gsd_std,
        r.mean_incidence_deg_mean, r.s_per_m2_at_gsd_mean, r.flight_time_ratio, r.dyaw_ratio,
        r.length_ratio, r.plan_time_s_mean, r.plan_time_s_max, r.viewpoints_mean);
  }
  // With sorties (a split in every plan), their count and total against the single flight.
  bool any_sorties = false;
  for (const GlobalBenchSample& s : report.samples) any_sorties = any_sorties || s.sorties > 0;
  if (!any_sorties) return;
  out << fmt::format("\n{:<7} {:<11} {:>8}  {:>13}  {:>12}\n", "config", "method", "sorties",
                     "sorties/single", "max ratio");
  for (const GlobalBenchRow& r : report.rows) {
    out << fmt::format("{:<7} {:<11} {:>8.2f}  {:>14.3f}  {:>12.3f}\n", r.config, r.method,
                       r.sorties_mean, r.sortie_ratio_mean, r.sortie_ratio_max);
  }
}

nlohmann::ordered_json GlobalBenchToJson(const GlobalBenchReport& report,
                                         const GlobalBenchOptions& o) {
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  for (const GlobalBenchRow& r : report.rows) {
    rows.push_back({{"config", r.config},
                    {"method", r.method},
                    {"instances", r.instances},
                    {"coverage_mean", r.coverage_mean},
                    {"coverage_std", r.coverage_std},
                    {"length_m_mean", r.length_m_mean},
                    {"length_m_std", r.length_m_std},
                    {"dyaw_rad_mean", r.dyaw_rad_mean},
                    {"dyaw_rad_std", r.dyaw_rad_std},
                    {"plan_time_s_mean", r.plan_time_s_mean},
                    {"plan_time_s_max", r.plan_time_s_max},
                    {"viewpoints_mean", r.viewpoints_mean},
                    {"flight_time_s_mean", r.flight_time_s_mean},
                    {"flight_time_s_std", r.flight_time_s_std},
                    {"coverage_at_gsd_mean", r.coverage_at_gsd_mean},
                    {"coverage_at_gsd_std", r.coverage_at_gsd_std},
                    {"mean_incidence_deg_mean", r.mean_incidence_deg_mean},
                    {"gsd_median_mm_mean", r.gsd_median_mm_mean},
                    {"flight_s_per_m2_at_gsd_mean", r.s_per_m2_at_gsd_mean},
                    {"gsd_histogram", GsdHistogramToJson(r.gsd_histogram)},
                    {"flight_time_ratio", r.flight_time_ratio},
                    {"dyaw_ratio", r.dyaw_ratio},
                    {"length_ratio", r.length_ratio}});
    if (o.plan.common.sorties.max_flight_s > 0) {
      rows.back()["sorties_mean"] = r.sorties_mean;
      rows.back()["sortie_ratio_mean"] = r.sortie_ratio_mean;
      rows.back()["sortie_ratio_max"] = r.sortie_ratio_max;
    }
  }
  nlohmann::ordered_json samples = nlohmann::ordered_json::array();
  for (const GlobalBenchSample& s : report.samples) {
    samples.push_back({{"config", s.config},
                       {"seed", s.seed},
                       {"method", s.method},
                       {"coverage", s.coverage},
                       {"length_m", s.length_m},
                       {"dyaw_rad", s.dyaw_rad},
                       {"plan_time_s", s.plan_time_s},
                       {"n_viewpoints", s.n_viewpoints},
                       {"flight_time_s", s.flight_time_s},
                       {"coverage_at_gsd", s.coverage_at_gsd},
                       {"mean_incidence_deg", s.mean_incidence_deg},
                       {"gsd_median_mm", s.gsd_median_mm},
                       {"flight_s_per_m2_at_gsd", s.s_per_m2_at_gsd},
                       {"gsd_histogram", GsdHistogramToJson(s.gsd_histogram)}});
    if (o.plan.common.sorties.max_flight_s > 0) {
      samples.back()["sorties"] = s.sorties;
      samples.back()["sorties_flight_time_s"] = s.sorties_flight_time_s;
    }
  }
  return {{"machine", MachineInfo()},
          {"settings",
           {{"configs", o.configs},
            {"instances", o.instances},
            {"seed", o.seed},
            {"gsd_mm", o.gsd_mm},
            {"common", CommonOptionsToJson(o.plan.common)},
            {"asip", AsipOptionsToJson(o.plan.asip)}}},
          {"rows", rows},
          {"samples", samples}};
}

}  // namespace asip
