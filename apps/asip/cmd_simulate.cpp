// asip simulate: closed-loop flight of a plan in the scene's true world (SPEC section 3,
// asip-run/1), with the run's metrics of section 4 and a one-line summary.
#include <fmt/format.h>

#include <iostream>
#include <memory>
#include <optional>

#include "commands.h"
#include "config/plan_source.h"
#include "config/sim_options_json.h"
#include "eval/run_metrics.h"
#include "formats/plan_json.h"
#include "formats/scene_json.h"
#include "progress.h"
#include "sim/mission.h"
#include "sim/resume.h"

namespace asip::cli {

namespace {

struct SimulateArgs {
  std::string scene, plan, out, sim_config, resume;
  bool no_adapt = false;
  bool quiet = false, no_timing = false;
  SimOptions flags;  // the flags' values; the library's defaults until given
  std::string view = ToString(flags.view.adaptation);
  std::string execution = ToString(flags.control.execution);
};

void AddSimulateOptions(CLI::App* cmd, SimulateArgs* a) {
  cmd->add_option("SCENE", a->scene, "Scene file (asip-scene/1)")->required();
  auto* plan_opt = cmd->add_option("--plan", a->plan,
                                   "Plan to fly (asip-plan/1); default: plan the scene with asip");
  cmd->add_option("--resume", a->resume,
                  "Interrupted run (asip-run/1) to continue: its plan's viewpoints not yet "
                  "visited or skipped, flown from where it stopped with its settings.sim; the "
                  "output is the whole mission")
      ->excludes(plan_opt);
  cmd->add_option("--abort-at-s", a->flags.limits.abort_at_s,
                  "Abort the mission at this mission time [s] (as an operator would)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--sim-config", a->sim_config,
                  "JSON simulator options (the keys of a run's settings.sim); the flags below "
                  "override them");
  cmd->add_flag("--no-adapt", a->no_adapt, "Hold the nominal view angle (no adaptation)");
  cmd->add_option("--view-adaptation", a->view,
                  "nominal, yaw (the adaptive view angle) or yaw+position (also shift the "
                  "position up to 1 m where turning is not enough)")
      ->capture_default_str()
      ->check(CLI::IsMember({"nominal", "yaw", "yaw+position"}));
  cmd->add_option("--execution", a->execution,
                  "clusters (one timed trajectory per cluster, viewpoints visited in passing) or "
                  "stop (rest to rest at every viewpoint)")
      ->capture_default_str()
      ->check(CLI::IsMember({"stop", "clusters"}));
  cmd->add_option("--first-viewpoint", a->flags.limits.first_viewpoint,
                  "Start at this viewpoint of the plan (its leg is searched on the live map)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--max-viewpoints", a->flags.limits.max_viewpoints,
                  "Fly only the first N viewpoints (default: all)");
  cmd->add_flag("--quiet", a->quiet, "No progress on stderr");
  cmd->add_option("--lidar-noise-m", a->flags.sensors.lidar_noise_std_m,
                  "Std of Gaussian LiDAR range noise [m]")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--seed", a->flags.sensors.noise_seed, "Seed of the range noise")
      ->capture_default_str();
  cmd->add_flag("--no-timing", a->no_timing,
                "Write wall-clock figures as 0 so that the same inputs give a byte-identical file");
  cmd->add_option("--out", a->out, "Output run file (asip-run/1)")->required();
}

// The resumed run's options, or the defaults; then the file's options and the flags given on
// the command line.
SimOptions OptionsOf(const SimulateArgs& a, const CLI::App& cmd,
                     const std::optional<Run>& resumed) {
  SimOptions so =
      LoadSimOptions(a.sim_config, resumed ? ResumeOptionsOf(*resumed, a.resume) : SimOptions{});
  const auto given = [&cmd](const char* flag) { return cmd.count(flag) > 0; };
  const SimOptions& f = a.flags;
  if (given("--view-adaptation")) so.view.adaptation = ParseViewAdaptation(a.view);
  if (a.no_adapt) so.view.adaptation = ViewAdaptation::kNominal;
  if (given("--execution")) so.control.execution = ParseExecutionMode(a.execution);
  if (given("--max-viewpoints")) so.limits.max_viewpoints = f.limits.max_viewpoints;
  if (given("--first-viewpoint")) so.limits.first_viewpoint = f.limits.first_viewpoint;
  if (given("--lidar-noise-m")) so.sensors.lidar_noise_std_m = f.sensors.lidar_noise_std_m;
  if (given("--seed")) so.sensors.noise_seed = f.sensors.noise_seed;
  if (given("--abort-at-s")) so.limits.abort_at_s = f.limits.abort_at_s;
  return so;
}

// The summary on stdout: the run's figures, the battery, why it stopped, where it resumed, and
// the skips of their own one by one (those the mission's stop left in one line).
void PrintSummary(const SimResult& r, const RunMetrics& m, const Plan& plan, const std::string& out,
                  bool resumed) {
  const double rtf = r.wall_time_s > 0 ? r.sim_time_s / r.wall_time_s : 0.0;
  std::cout << fmt::format(
      "wrote {}: coverage {:.2f} %, length {:.1f} m, duration {:.1f} s, collisions {}, "
      "min clearance {:.3f} m, unreachable {} of {}, wall time {:.2f} s ({:.1f}x real time)\n",
      out, 100 * m.coverage, m.length_m, m.duration_s, m.collisions, m.min_clearance_m,
      m.unreachable_viewpoints, plan.viewpoints.size(), m.wall_time_s, rtf);
  if (r.battery.on) std::cout << "  " << FormatBatteryLog(r.battery) << "\n";
  if (!r.stop_reason.empty()) std::cout << "  stopped: " << r.stop_reason << "\n";
  if (resumed) {
    const ResumeRecord& x = r.resumes.back();
    std::cout << fmt::format(
        "  resumed at {:.1f} s from ({:.2f}, {:.2f}, {:.2f}): {} viewpoints left\n", x.t, x.p.x(),
        x.p.y(), x.p.z(), x.viewpoints_left);
  }
  size_t not_flown = 0;
  for (const Unreachable& u : r.unreachable) {
    if (!r.stop_reason.empty() && u.reason == r.stop_reason) {
      ++not_flown;
    } else {
      std::cout << fmt::format("  viewpoint {}: {}\n", u.viewpoint, u.reason);
    }
  }
  if (not_flown > 0) {
    std::cout << fmt::format("  {} viewpoints not flown: the mission stopped\n", not_flown);
  }
}

}  // namespace

void AddSimulate(CLI::App& app) {
  auto* cmd =
      app.add_subcommand("simulate", "Closed-loop flight in the true world (obstacles included)");
  auto a = std::make_shared<SimulateArgs>();
  AddSimulateOptions(cmd, a.get());
  cmd->callback([a, cmd] {
    const Scene scene = LoadScene(a->scene);
    std::optional<Run> resumed;
    if (!a->resume.empty()) resumed = LoadRun(a->resume);
    SimOptions so = OptionsOf(*a, *cmd, resumed);
    if (resumed) ResumePointOf(*resumed, a->resume);  // its errors before any planning
    const Plan plan = resumed ? *resumed->plan : LoadOrMakePlan(scene, a->plan);
    std::unique_ptr<ProgressBar> bar;  // made as the flight starts, over its viewpoints
    so.progress = [&bar, a](size_t done, size_t total) {
      if (!bar) bar = std::make_unique<ProgressBar>("simulate", total, a->quiet);
      bar->Update(done);
    };
    SimResult r =
        resumed ? ResumeMission(scene, *resumed, a->resume, so) : RunMission(scene, plan, so);
    bar.reset();  // its final line before the summary
    const RunMetrics m = FillRunMetrics(scene, &r);
    if (a->no_timing) OmitTimings(&r.run);
    SaveRun(r.run, a->out);
    PrintSummary(r, m, plan, a->out, resumed.has_value());
  });
}

}  // namespace asip::cli
