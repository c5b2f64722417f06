// asip bench: the scenario benchmarks (global, tsp), printing a table and optionally JSON, with
// progress on stderr.
#include <fmt/format.h>

#include <iostream>
#include <memory>

#include "cli_parse.h"
#include "commands.h"
#include "config/plan_options_json.h"
#include "flag_checks.h"
#include "formats/json_util.h"
#include "global/gsd_target.h"
#include "harness/bench_report.h"
#include "harness/bench_tsp.h"
#include "progress.h"

namespace asip::cli {
namespace {

std::vector<std::string> SplitCommas(const std::string& text) {
  std::vector<std::string> out;
  size_t at = 0;
  while (at < text.size()) {
    const size_t comma = std::min(text.find(',', at), text.size());
    out.push_back(text.substr(at, comma - at));
    at = comma + 1;
  }
  return out;
}

void AddBenchGlobal(CLI::App& bench) {
  auto* cmd = bench.add_subcommand(
      "global", "Every planning method on the same generated scenes (the paper's Table I)");
  struct Args {
    std::string configs, methods, json, config;
    GlobalBenchOptions o;
    bool quiet = false, plan_gsd = false;
    double overlap = -1.0;                       // < 0: not given
    double max_flight_s = -1.0, reserve = -1.0;  // < 0: not given
  };
  auto a = std::make_shared<Args>();
  a->configs = FormatConfigList(a->o.configs);
  cmd->add_option("--configs", a->configs, "Configurations, e.g. 1-5 or 2,4")
      ->capture_default_str();
  cmd->add_option("--instances", a->o.instances, "Scenes per configuration")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000));
  cmd->add_option("--seed", a->o.seed, "Instance i uses seed + i")->capture_default_str();
  cmd->add_option("--methods", a->methods, "Comma-separated methods (default: all)");
  cmd->add_option("--config", a->config, "JSON planning options for every method");
  cmd->add_option("--gsd-mm", a->o.gsd_mm,
                  "GSD limit of the view-quality columns, mm/px (0: any GSD)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1000.0));
  cmd->add_flag(
      "--plan-gsd", a->plan_gsd,
      "Plan every method to the --gsd-mm GSD (as asip plan --gsd-mm), not only score at it");
  cmd->add_option(
         "--overlap", a->overlap,
         "With --plan-gsd: footprint overlap along the wall and between rows (default 0.2)")
      ->check(CLI::Range(0.0, 0.9));
  cmd->add_option("--max-flight-s", a->max_flight_s,
                  "Split every plan into sorties of at most this flight time, s (as asip plan "
                  "--max-flight-s): a table of their count and total against the single flight")
      ->check(CLI::Range(0.0, 1e6));
  cmd->add_option("--reserve", a->reserve,
                  "With --max-flight-s: share kept in reserve (default 0.2)")
      ->check(CLI::Range(0.0, 0.9));
  cmd->add_option("--json", a->json, "Also write the figures as JSON (SPEC section 7)");
  cmd->add_flag("--quiet", a->quiet, "No progress on stderr");
  cmd->callback([a] {
    GlobalBenchOptions o = a->o;
    o.configs = ParseConfigList(a->configs);
    o.methods = SplitCommas(a->methods);
    for (const std::string& m : o.methods) {
      const auto all = PlannerMethods();
      if (std::find(all.begin(), all.end(), m) == all.end()) {
        throw std::invalid_argument(fmt::format("--methods: unknown method '{}'", m));
      }
    }
    o.plan = LoadPlanOptions(a->config);
    if (a->overlap >= 0 && !a->plan_gsd) throw InputError("--overlap: needs --plan-gsd");
    if (a->max_flight_s >= 0) o.plan.common.sorties.max_flight_s = a->max_flight_s;
    if (a->reserve >= 0) o.plan.common.sorties.reserve = a->reserve;
    if (a->reserve >= 0 && o.plan.common.sorties.max_flight_s <= 0) {
      throw InputError("--reserve: needs --max-flight-s");
    }
    if (a->plan_gsd) {
      if (o.gsd_mm <= 0) throw InputError("--plan-gsd: needs --gsd-mm above 0");
      o.plan.common.gsd.gsd_mm = o.gsd_mm;
      if (a->overlap >= 0) o.plan.common.gsd.overlap = a->overlap;
      CheckFlag("--gsd-mm", [&] { GsdGeometryOf(o.plan.common.camera, o.plan.common.gsd); });
    }
    const size_t methods = o.methods.empty() ? PlannerMethods().size() : o.methods.size();
    ProgressBar bar("bench global", o.configs.size() * methods * o.instances, a->quiet);
    const GlobalBenchReport report =
        RunGlobalBench(o, [&bar](int done, int, const GlobalBenchSample& s) {
          bar.Update(done, fmt::format("config {} seed {} {}: coverage {:.2f} %, {:.1f} m, "
                                       "|dyaw| {:.2f} rad, {:.2f} s",
                                       s.config, s.seed, s.method, 100 * s.coverage, s.length_m,
                                       s.dyaw_rad, s.plan_time_s));
        });
    bar.Finish();
    PrintGlobalBenchTable(report, o.gsd_mm, std::cout);
    if (!a->json.empty()) WriteFileAtomic(a->json, GlobalBenchToJson(report, o).dump(2) + "\n");
  });
}

}  // namespace

void AddBench(CLI::App& app) {
  auto* bench = app.add_subcommand("bench", "Scenario benchmarks (tables on stdout, --json)");
  bench->require_subcommand(1);
  AddBenchGlobal(*bench);
  {
    auto* cmd = bench->add_subcommand("tsp", "TSP solver against TSPLIB instances in DIR");
    struct Args {
      std::string dir, json;
      TspBenchOptions opts;
      bool quiet = false;
    };
    auto a = std::make_shared<Args>();
    cmd->add_option("DIR", a->dir, "Folder of *.tsp / *.atsp files and optimal.txt")->required();
    cmd->add_option("--json", a->json, "Also write the figures as JSON (SPEC section 7)");
    cmd->add_option("--time-limit-s", a->opts.time_limit_s, "Time limit per instance, s")
        ->capture_default_str()
        ->check(CLI::PositiveNumber);
    cmd->add_option("--seed", a->opts.seed, "Solver seed")->capture_default_str();
    cmd->add_flag("--quiet", a->quiet, "No progress on stderr");
    cmd->callback([a] {
      ProgressBar bar("bench tsp", ListTspBenchFiles(a->dir, a->opts).size(), a->quiet);
      const TspBenchReport report =
          RunTspBench(a->dir, a->opts, [&bar](size_t done, size_t, const TspBenchRow& row) {
            bar.Update(done, fmt::format("{} (n = {}): gap {:.3f} %, {:.2f} s", row.name, row.n,
                                         row.gap_pct, row.time_s));
          });
      bar.Finish();
      PrintTspBenchTable(report, std::cout);
      if (!a->json.empty()) WriteFileAtomic(a->json, TspBenchToJson(report).dump(2) + "\n");
    });
  }
}

}  // namespace asip::cli
