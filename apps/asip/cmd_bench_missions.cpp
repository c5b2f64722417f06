// asip bench missions / asip bench soak: closed-loop missions on generated scenes with hidden
// obstacles, a table on stdout and the SPEC section 7 JSON.
#include <fmt/format.h>

#include <iostream>
#include <memory>

#include "cli_parse.h"
#include "commands.h"
#include "io/json_util.h"
#include "io/mission_report.h"
#include "io/plan_options_json.h"

namespace asip::cli {

namespace {

struct MissionArgs {
  std::string configs = "1-5", json, config;
  MissionBenchOptions o;
  bool quiet = false;
};

void AddCommonOptions(CLI::App* cmd, MissionArgs* a) {
  cmd->add_option("--configs", a->configs, "Configurations, e.g. 1-5 or 2,4")
      ->capture_default_str();
  cmd->add_option("--seed", a->o.seed, "Seed of the scenes (and of the soak's draws)")
      ->capture_default_str();
  cmd->add_option("--threads", a->o.threads, "Missions flown at once")
      ->capture_default_str()
      ->check(CLI::Range(1, 64));
  cmd->add_option("--config", a->config, "JSON planning options");
  cmd->add_option("--json", a->json, "Also write the figures as JSON (SPEC section 7)");
  cmd->add_flag("--quiet", a->quiet, "No progress lines on stderr");
}

void Run(const MissionArgs& a, bool soak) {
  MissionBenchOptions o = a.o;
  o.configs = ParseConfigList(a.configs);
  o.plan = LoadPlanOptions(a.config);
  const bool quiet = a.quiet;
  const MissionBenchReport report =
      RunMissionBench(o, [quiet](int done, int total, const MissionSample& s) {
        if (quiet) return;
        std::cerr << fmt::format(
            "[{:>4}/{}] config {} seed {} obstacles {}: coverage {:.2f} %, {} visited, "
            "{} unreachable, {} collisions, min clearance {:.3f} m{}{}, {:.1f} s\n",
            done, total, s.config, s.scene_seed, s.obstacles, 100 * s.coverage, s.visited,
            s.unreachable, s.collisions, s.min_clearance_m, s.hang ? ", HANG" : "",
            s.crashed ? ", CRASH: " + s.error : "", s.wall_time_s);
      });
  if (soak) {
    PrintSoakTable(report, std::cout);
  } else {
    PrintMissionBenchTable(report, std::cout);
  }
  if (!a.json.empty()) WriteFileAtomic(a.json, MissionBenchToJson(report, o).dump(2) + "\n");
}

}  // namespace

void AddBenchMissions(CLI::App& bench) {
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
    cmd->callback([a] { Run(*a, true); });
  }
}

}  // namespace asip::cli
