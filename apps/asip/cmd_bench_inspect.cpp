// asip bench inspect: generated scenes with cracks flown and inspected, scored in aggregate.
#include <fmt/format.h>

#include <iostream>
#include <memory>

#include "commands.h"
#include "common/files.h"
#include "config/plan_options_json.h"
#include "config/sim_options_json.h"
#include "harness/bench_inspect.h"
#include "progress.h"

namespace asip::cli {

void AddBenchInspect(CLI::App& bench) {
  auto* cmd = bench.add_subcommand(
      "inspect", "Crack detection and localisation on generated scenes flown closed-loop");
  struct Args {
    InspectBenchOptions o;
    std::string json, config, sim_config, inspect_config;
    bool quiet = false;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("--scenes", a->o.scenes, "Generated scenes")
      ->capture_default_str()
      ->check(CLI::Range(1, 10000));
  cmd->add_option("--defects", a->o.defects, "Cracks per scene")
      ->capture_default_str()
      ->check(CLI::Range(0, 1000));
  cmd->add_option("--scene-config", a->o.config, "Scene configuration 1-5")
      ->capture_default_str()
      ->check(CLI::Range(1, 5));
  cmd->add_option("--scale", a->o.scale, "Scene scale")->capture_default_str();
  cmd->add_option("--seed", a->o.seed, "First scene seed")->capture_default_str();
  cmd->add_option("--noise-m", a->o.noise_std_m, "LiDAR range noise std of the flights [m]")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--sample-every", a->o.inspect.sample_every,
                  "Also a frame at every N-th camera sample (0: visited viewpoints only)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--detector", a->o.detectors,
                  "Detectors compared on the same flights and frames, comma-separated "
                  "(classical, learned, both); default: the inspect config's detector")
      ->delimiter(',')
      ->check(CLI::IsMember({"classical", "learned", "both"}));
  cmd->add_option("--config", a->config, "JSON planning options (camera, standoff, ...)");
  cmd->add_option("--sim-config", a->sim_config, "JSON simulator options");
  cmd->add_option("--inspect-config", a->inspect_config,
                  "JSON inspection options (render, detector, fusion, score, reconstruction)");
  cmd->add_option("--json", a->json, "Also write the figures as JSON");
  cmd->add_flag("--quiet", a->quiet, "No progress on stderr");
  cmd->callback([a, cmd] {
    InspectBenchOptions o = a->o;
    o.plan = LoadPlanOptions(a->config);
    o.sim = LoadSimOptions(a->sim_config);
    const int every = o.inspect.sample_every;
    o.inspect = LoadInspectOptions(a->inspect_config);
    if (cmd->count("--sample-every") > 0) o.inspect.sample_every = every;
    ProgressBar bar("bench inspect", static_cast<size_t>(o.scenes), a->quiet);
    const InspectBenchReport r =
        RunInspectBench(o, [&bar](int done, int) { bar.Update(static_cast<size_t>(done)); });
    bar.Finish();
    std::cout << InspectBenchToText(r, o);
    if (!a->json.empty()) WriteFileAtomic(a->json, InspectBenchToJson(r, o).dump(2) + "\n");
  });
}

}  // namespace asip::cli
