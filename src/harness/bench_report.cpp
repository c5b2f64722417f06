// Benchmark tables and JSON (see bench_report.h).
#include "harness/bench_report.h"

#include <fmt/format.h>
#include <unistd.h>

#include <ostream>
#include <thread>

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

void PrintGlobalBenchTable(const GlobalBenchReport& report, std::ostream& out) {
  out << fmt::format("{:<7} {:<11} {:>3}  {:>15}  {:>16}  {:>13}  {:>9} {:>8}  {:>5}\n", "config",
                     "method", "n", "coverage %", "length m", "|dYaw| rad", "plan s", "max s",
                     "vps");
  int last = -1;
  for (const GlobalBenchRow& r : report.rows) {
    if (r.config != last && last >= 0) out << "\n";
    last = r.config;
    out << fmt::format(
        "{:<7} {:<11} {:>3}  {:>7.2f} +- {:<5.2f}  {:>7.1f} +- {:<6.1f}  {:>5.2f} +- {:<4.2f}  "
        "{:>9.3f} {:>8.3f}  {:>5.0f}\n",
        r.config, r.method, r.instances, 100 * r.coverage_mean, 100 * r.coverage_std,
        r.length_m_mean, r.length_m_std, r.dyaw_rad_mean, r.dyaw_rad_std, r.plan_time_s_mean,
        r.plan_time_s_max, r.viewpoints_mean);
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
                    {"viewpoints_mean", r.viewpoints_mean}});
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
                       {"n_viewpoints", s.n_viewpoints}});
  }
  return {{"machine", MachineInfo()},
          {"settings",
           {{"configs", o.configs},
            {"instances", o.instances},
            {"seed", o.seed},
            {"common", CommonOptionsToJson(o.plan.common)},
            {"asip", AsipOptionsToJson(o.plan.asip)}}},
          {"rows", rows},
          {"samples", samples}};
}

}  // namespace asip
