// Closed-loop mission benchmark and soak (see bench_missions.h).
#include "harness/bench_missions.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <mutex>
#include <random>
#include <stdexcept>
#include <thread>

#include "eval/run_metrics.h"
#include "harness/soak_faults.h"
#include "sim/resume.h"
#include "world/flight_time.h"
#include "world/generator.h"

namespace asip {

namespace {

// Uniform integer in [lo, hi] from one 64-bit draw (the same on every standard library, unlike
// std::uniform_int_distribution).
int Draw(std::mt19937_64& rng, int lo, int hi) {
  const uint64_t span = static_cast<uint64_t>(hi - lo) + 1;
  return lo + static_cast<int>(rng() % span);
}

// The mission aborted at a share of `whole_s` drawn from its own stream, then resumed.
void AbortAndResume(const Scene& scene, const Plan& plan, const SimOptions& so, double whole_s,
                    MissionSample* s) {
  std::mt19937_64 rng(s->scene_seed * 104723 + static_cast<uint64_t>(s->index) + 0xab07);
  const double share = 0.1 + 0.8 * static_cast<double>(rng() >> 11) * 0x1.0p-53;
  SimOptions cut_at = so;
  cut_at.limits.abort_at_s = std::max(share * whole_s, 1e-3);
  s->abort_at_s = cut_at.limits.abort_at_s;
  SimResult cut = RunMission(scene, plan, cut_at);
  s->aborted_coverage = FillRunMetrics(scene, &cut).coverage;
  if (cut.stop_reason.empty()) {  // it ended before the abort: nothing to resume
    s->resumed_coverage = s->aborted_coverage;
    s->resumed_collisions = cut.collisions;
    s->resumed_unreachable = static_cast<int>(cut.unreachable.size());
    return;
  }
  SimResult resumed = ResumeMission(scene, cut.run, "the aborted run", so);
  const RunMetrics m = FillRunMetrics(scene, &resumed);
  s->resumed_coverage = m.coverage;
  s->resumed_collisions = m.collisions;
  s->resumed_unreachable = static_cast<int>(resumed.unreachable.size());
}

void Fly(const MissionBenchOptions& o, MissionSample* s) {
  GeneratorOptions g;
  g.config = s->config;
  g.seed = s->scene_seed;
  g.obstacles = s->obstacles;
  const Scene scene = GenerateScene(g);
  const Plan plan = PlanScene(scene, "asip", o.plan);
  SimOptions so = o.sim;
  so.control.execution = s->execution;
  const int n = static_cast<int>(plan.viewpoints.size());
  if (o.missions > 0 && o.window_viewpoints > 0 && n > o.window_viewpoints) {
    // The window's start was drawn as a fraction in [0, 1e6): place it in this plan.
    s->first_viewpoint = static_cast<int>(static_cast<int64_t>(s->first_viewpoint) *
                                          (n - o.window_viewpoints + 1) / 1000000);
    so.limits.first_viewpoint = s->first_viewpoint;
    so.limits.max_viewpoints = o.window_viewpoints;
  } else {
    s->first_viewpoint = 0;
  }
  s->viewpoints_flown = so.limits.max_viewpoints >= 0
                            ? std::min(so.limits.max_viewpoints, n - so.limits.first_viewpoint)
                            : n - so.limits.first_viewpoint;
  so.sensors.lidar_noise_std_m = s->noise_std_m;
  so.sensors.noise_seed = s->scene_seed * 7919 + static_cast<uint64_t>(s->index);
  if (o.faults) {
    SoakFaultDraw draw{s->faults, s->person_from, s->person_to, s->fault_names};
    PlacePerson(plan, so.limits.first_viewpoint, s->viewpoints_flown, &draw);
    s->faults = draw.faults;
    so.faults = draw.faults;
  }
  if (so.limits.max_wall_time_s <= 0) so.limits.max_wall_time_s = o.mission_wall_limit_s;
  SimResult r = RunMission(scene, plan, so);
  const RunMetrics m = FillRunMetrics(scene, &r);
  s->visited = static_cast<int>(r.run.visits.size());
  s->unreachable = static_cast<int>(r.unreachable.size());
  for (const Unreachable& u : r.unreachable) {
    s->reasons.push_back(std::to_string(u.viewpoint) + ": " + u.reason);
  }
  s->coverage = m.coverage;
  s->occluded_region_coverage = m.occluded_region_coverage;
  s->length_m = m.length_m;
  s->duration_s = m.duration_s;
  s->min_clearance_m = m.min_clearance_m;
  s->collisions = m.collisions;
  s->hang = r.timed_out;
  s->sim_time_s = r.sim_time_s;
  s->v_max_m_s = so.uav.v_max_m_s;
  FlightTimeOptions limit;
  limit.mode = FlightMode::kFlyThrough;
  s->limit_s = EstimateFlightTime(plan, so.uav, limit).total_s;
  s->handovers = r.handovers;
  s->motion_replans = r.motion_replans;
  s->replan_times_s = r.replan_times_s;
  s->stop_reason = r.stop_reason;
  s->outcome = SoakOutcome(false, r.timed_out, r.stop_reason);
  s->link_holds = r.link_holds;
  s->link_hold_s = r.link_hold_s;
  s->min_person_distance_m =
      std::isfinite(r.min_person_distance_m) ? r.min_person_distance_m : -1.0;
  s->battery = r.battery.on;
  s->sorties = static_cast<int>(r.battery.sorties.size());
  s->early_returns = r.battery.early_returns;
  s->battery_deaths = r.battery.battery_deaths;
  s->battery_capacity_s = r.battery.capacity_s;
  for (const SortieRecord& k : r.battery.sorties) {
    s->max_sortie_s = std::max(s->max_sortie_s, k.flight_time_s);
  }
  if (o.abort_resume) AbortAndResume(scene, plan, so, r.sim_time_s, s);
  if (o.keep_runs) {
    OmitTimings(&r.run);
    s->run = std::move(r.run);
  }
}

}  // namespace

std::vector<MissionSample> PlanMissionList(const MissionBenchOptions& o) {
  if (o.configs.empty() || o.instances < 1 || o.missions < 0 || o.obstacles < 0 ||
      o.max_obstacles < 0 || !(o.noise_std_m >= 0)) {
    throw std::invalid_argument(
        "bench missions: configs must be non-empty, instances >= 1, counts >= 0");
  }
  std::vector<MissionSample> list;
  if (o.missions == 0) {
    const std::vector<ExecutionMode> modes =
        o.executions.empty() ? std::vector<ExecutionMode>{o.sim.control.execution} : o.executions;
    for (int config : o.configs) {
      for (int i = 0; i < o.instances; ++i) {
        for (ExecutionMode mode : modes) {
          MissionSample s;
          s.index = static_cast<int>(list.size());
          s.config = config;
          s.scene_seed = o.seed + static_cast<uint64_t>(i);
          s.obstacles = o.obstacles;
          s.noise_std_m = o.sim.sensors.lidar_noise_std_m;
          s.execution = mode;
          list.push_back(s);
        }
      }
    }
    return list;
  }
  std::mt19937_64 rng(o.seed);
  std::mt19937_64 fault_rng(o.seed ^ 0x5deece66dULL);  // apart from the missions' draws
  for (int i = 0; i < o.missions; ++i) {
    MissionSample s;
    s.index = i;
    s.config = o.configs[static_cast<size_t>(Draw(rng, 0, static_cast<int>(o.configs.size()) - 1))];
    s.scene_seed = rng() % 1000000 + 1;
    s.obstacles = Draw(rng, 0, o.max_obstacles);
    s.noise_std_m = Draw(rng, 0, 1) == 1 ? o.noise_std_m : 0.0;
    s.first_viewpoint = Draw(rng, 0, 999999);  // a fraction, placed once the plan is known
    s.execution = o.sim.control.execution;
    if (o.faults) {
      const SoakFaultDraw d =
          DrawSoakFaults(fault_rng, s.scene_seed * 104729 + 17 + static_cast<uint64_t>(i));
      s.faults = d.faults;
      s.person_from = d.person_from;
      s.person_to = d.person_to;
      s.fault_names = d.names;
    }
    list.push_back(s);
  }
  return list;
}

MissionBenchReport RunMissionBench(const MissionBenchOptions& o, const MissionProgress& progress) {
  if (o.threads < 1) throw std::invalid_argument("bench missions: threads must be >= 1");
  const auto start = std::chrono::steady_clock::now();
  MissionBenchReport report;
  report.samples = PlanMissionList(o);
  const int total = static_cast<int>(report.samples.size());
  std::atomic<int> next{0};
  std::mutex done_mutex;
  int done = 0;
  auto worker = [&] {
    for (int i = next++; i < total; i = next++) {
      MissionSample& s = report.samples[static_cast<size_t>(i)];
      const auto t0 = std::chrono::steady_clock::now();
      try {
        Fly(o, &s);
      } catch (const std::exception& e) {
        s.crashed = true;
        s.error = e.what();
        s.outcome = SoakOutcome(true, false, "");
      }
      s.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::lock_guard<std::mutex> lock(done_mutex);
      ++done;
      if (progress) progress(done, total, s);
    }
  };
  const int n_threads = std::min(o.threads, std::max(total, 1));
  std::vector<std::thread> pool;
  for (int t = 1; t < n_threads; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();

  report.min_clearance_m = std::numeric_limits<double>::infinity();
  for (const MissionSample& s : report.samples) {
    report.collisions += s.collisions;
    report.crashes += s.crashed ? 1 : 0;
    report.hangs += s.hang ? 1 : 0;
    report.unreachable += s.unreachable;
    report.visited += s.visited;
    if (!s.crashed) {
      report.unaccounted += std::max(0, s.viewpoints_flown - s.visited - s.unreachable);
      report.min_clearance_m = std::min(report.min_clearance_m, s.min_clearance_m);
    }
    report.sim_time_s += s.sim_time_s;
    ++report.outcomes[s.outcome];
  }
  if (!std::isfinite(report.min_clearance_m)) report.min_clearance_m = 0.0;
  report.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return report;
}

}  // namespace asip
