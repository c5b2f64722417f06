// asip bench missions / soak / occlusion: closed-loop flights on generated scenes with hidden
// obstacles, a table on stdout, the SPEC section 7 JSON, progress on stderr.
#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>

#include "cli_parse.h"
#include "commands.h"
#include "config/plan_options_json.h"
#include "config/sim_options_json.h"
#include "formats/json_util.h"
#include "harness/execution_report.h"
#include "harness/mission_report.h"
#include "harness/occlusion_figures.h"
#include "harness/occlusion_report.h"
#include "progress.h"

namespace asip::cli {

namespace {

struct MissionArgs {
  std::string configs, json, config, sim_config, executions;
  MissionBenchOptions o;
  bool quiet = false;
  double max_flight_s = -1.0, reserve = -1.0;  // < 0: not given
};

void AddCommonOptions(CLI::App* cmd, MissionArgs* a) {
  a->configs = FormatConfigList(a->o.configs);
  cmd->add_option("--configs", a->configs, "Configurations, e.g. 1-5 or 2,4")
      ->capture_default_str();
  cmd->add_option("--seed", a->o.seed, "Seed of the scenes (and of the soak's draws)")
      ->capture_default_str();
  cmd->add_option("--threads", a->o.threads, "Missions flown at once")
      ->capture_default_str()
      ->check(CLI::Range(1, 64));
  cmd->add_option("--config", a->config, "JSON planning options");
  cmd->add_option("--sim-config", a->sim_config,
                  "JSON simulator options for every mission (the keys of a run's settings.sim)");
  cmd->add_option("--json", a->json, "Also write the figures as JSON (SPEC section 7)");
  cmd->add_flag("--quiet", a->quiet, "No progress lines on stderr");
}

void Run(const MissionArgs& a, bool soak) {
  MissionBenchOptions o = a.o;
  o.configs = ParseConfigList(a.configs);
  o.plan = LoadPlanOptions(a.config);
  if (a.max_flight_s >= 0) o.plan.common.sorties.max_flight_s = a.max_flight_s;
  if (a.reserve >= 0) {
    if (o.plan.common.sorties.max_flight_s <= 0)
      throw InputError("--reserve: needs --max-flight-s");
    o.plan.common.sorties.reserve = a.reserve;
  }
  o.sim = LoadSimOptions(a.sim_config);  // each mission's noise seed (soak: noise, window) is drawn
  if (!a.executions.empty()) o.executions = ParseExecutionList(a.executions);
  // A scene flown in several execution modes is one mission per mode.
  const size_t total = o.missions > 0 ? static_cast<size_t>(o.missions)
                                      : o.configs.size() * static_cast<size_t>(o.instances) *
                                            std::max<size_t>(1, o.executions.size());
  ProgressBar bar(soak ? "bench soak" : "bench missions", total, a.quiet);
  const bool modes = o.executions.size() > 1;
  const MissionBenchReport report =
      RunMissionBench(o, [&bar, modes](int done, int, const MissionSample& s) {
        const std::string battery =
            s.battery ? fmt::format(", {} sorties (longest {:.1f} s), {} early returns, {} deaths",
                                    s.sorties, s.max_sortie_s, s.early_returns, s.battery_deaths)
                      : "";
        bar.Update(static_cast<size_t>(done),
                   fmt::format("config {} seed {}{}: {} collisions, {} unreachable, coverage "
                               "{:.2f} %{}{}{}",
                               s.config, s.scene_seed, modes ? " " + ToString(s.execution) : "",
                               s.collisions, s.unreachable, 100 * s.coverage, battery,
                               s.hang ? ", HANG" : "", s.crashed ? ", CRASH" : ""));
      });
  bar.Finish();
  if (soak) {
    PrintSoakTable(report, std::cout);
  } else {
    PrintMissionBenchTable(report, std::cout);
    if (!o.executions.empty()) PrintExecutionComparison(report, std::cout);
  }
  if (!a.json.empty()) WriteFileAtomic(a.json, MissionBenchToJson(report, o).dump(2) + "\n");
}

void AddBenchOcclusion(CLI::App& bench) {
  auto* cmd = bench.add_subcommand(
      "occlusion", "Occluded-region coverage: nominal vs adaptive view angle (and position)");
  struct Args {
    std::string configs, json, config, sim_config, figure;
    OcclusionBenchOptions o;
    bool quiet = false;
  };
  auto a = std::make_shared<Args>();
  a->configs = FormatConfigList(a->o.configs);
  cmd->add_option("--scenarios", a->o.scenarios, "Valid scenarios to fly")
      ->capture_default_str()
      ->check(CLI::Range(1, 10000));
  cmd->add_option("--seed", a->o.seed, "Seed of the scenario draws")->capture_default_str();
  cmd->add_option("--configs", a->configs, "Configurations drawn from, e.g. 1-5 or 2,4")
      ->capture_default_str();
  cmd->add_option("--window", a->o.window, "Viewpoints flown before and after the occluded one")
      ->capture_default_str()
      ->check(CLI::Range(0, 50));
  cmd->add_option("--threads", a->o.threads, "Scenarios flown at once")
      ->capture_default_str()
      ->check(CLI::Range(1, 64));
  cmd->add_option("--config", a->config, "JSON planning options");
  cmd->add_option("--sim-config", a->sim_config,
                  "JSON simulator options (the keys of a run's settings.sim; the view "
                  "adaptation is set per flight)");
  cmd->add_option("--json", a->json, "Also write the figures as JSON (SPEC section 7)");
  cmd->add_option("--figure", a->figure,
                  "Folder (made if missing) for occlusion_{nominal,adaptive}.{svg,png} of the "
                  "first scenario");
  cmd->add_flag("--quiet", a->quiet, "No progress on stderr");
  cmd->callback([a] {
    OcclusionBenchOptions o = a->o;
    o.configs = ParseConfigList(a->configs);
    o.plan = LoadPlanOptions(a->config);
    o.sim = LoadSimOptions(a->sim_config);
    // The figures' folder is made before the flights, so that a bad path fails at once.
    if (!a->figure.empty()) std::filesystem::create_directories(a->figure);
    ProgressBar bar("bench occlusion", static_cast<size_t>(o.scenarios), a->quiet);
    const OcclusionBenchReport report =
        RunOcclusionBench(o, [&bar](int done, int, const OcclusionScenario& s) {
          std::string note =
              fmt::format("config {} seed {} vp {}:", s.config, s.scene_seed, s.viewpoint);
          for (const OcclusionFlight& f : s.flights) {
            note += fmt::format(" {:.0f} %", 100 * f.occluded_region_coverage);
          }
          bar.Update(static_cast<size_t>(done), note);
        });
    bar.Finish();
    PrintOcclusionBenchTable(report, std::cout);
    if (!a->json.empty()) {
      WriteFileAtomic(a->json, OcclusionBenchToJson(report, o).dump(2) + "\n");
    }
    if (!a->figure.empty() && !report.scenarios.empty()) {
      WriteOcclusionFigures(o, report.scenarios.front(), a->figure);
    }
  });
}

}  // namespace

void AddBenchMissions(CLI::App& bench) {
  AddBenchOcclusion(bench);
  {
    auto* cmd = bench.add_subcommand(
        "missions",
        "Closed-loop flights of whole plans: configs x instances with hidden obstacles");
    auto a = std::make_shared<MissionArgs>();
    AddCommonOptions(cmd, a.get());
    cmd->add_option("--instances", a->o.instances, "Scenes per configuration")
        ->capture_default_str()
        ->check(CLI::Range(1, 1000));
    cmd->add_option("--obstacles", a->o.obstacles, "Hidden boxes per scene")
        ->capture_default_str()
        ->check(CLI::Range(0, 100));
    cmd->add_option("--execution", a->executions,
                    "Execution modes flown on every scene, side by side, e.g. stop,clusters "
                    "(default: the simulator options' mode)");
    cmd->add_option("--max-flight-s", a->max_flight_s,
                    "Plan sorties of at most T s each and fly them on a battery of T s (with "
                    "landings and swaps; a line and a JSON object of the battery's figures)")
        ->check(CLI::Range(0.0, 1e6));
    cmd->add_option("--reserve", a->reserve,
                    "With --max-flight-s: share kept in reserve (default 0.2)")
        ->check(CLI::Range(0.0, 0.9));
    cmd->add_flag("--abort-resume", a->o.abort_resume,
                  "Also fly each mission aborted at a random point and resumed: the resumed "
                  "run's coverage against the whole flight's");
    cmd->callback([a] { Run(*a, false); });
  }
  {
    auto* cmd = bench.add_subcommand(
        "soak", "Randomized closed-loop missions: collisions, crashes, hangs, clearance");
    auto a = std::make_shared<MissionArgs>();
    a->o.missions = 500;
    AddCommonOptions(cmd, a.get());
    cmd->add_option("--missions", a->o.missions, "Randomized missions")
        ->capture_default_str()
        ->check(CLI::Range(1, 100000));
    cmd->add_option("--max-obstacles", a->o.max_obstacles, "Most hidden boxes per scene")
        ->capture_default_str()
        ->check(CLI::Range(0, 100));
    cmd->add_option("--window", a->o.window_viewpoints,
                    "Viewpoints flown per mission from a random one (0: all)")
        ->capture_default_str()
        ->check(CLI::Range(0, 100000));
    cmd->add_option("--noise-m", a->o.noise_std_m, "LiDAR range noise of the noisy half [m]")
        ->capture_default_str()
        ->check(CLI::Range(0.0, 1.0));
    cmd->add_flag("--faults", a->o.faults,
                  "Per mission a random draw of faults (odometry noise and drift, dropouts, "
                  "odometry loss, wind, actuator lag, a walking person)");
    cmd->callback([a] { Run(*a, true); });
  }
}

}  // namespace asip::cli
