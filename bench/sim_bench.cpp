// Microbenchmark of the mission simulator: a flight of a config-5 plan with 5 hidden obstacles
// cut after 1 and after 11 simulated seconds (LiDAR, live map, distance window, MPC at 10 Hz,
// view-angle decisions at 5 Hz, 50 Hz dynamics); their difference over 10 s is the cost of one
// simulated second without the set-up (map seeding, planner tables).
#include <benchmark/benchmark.h>

#include "global/planner.h"
#include "sim/mission.h"
#include "world/generator.h"

namespace asip {
namespace {

struct Setup {
  Scene scene;
  Plan plan;
  Setup()
      : scene([] {
          GeneratorOptions g;
          g.config = 5;
          g.seed = 1;
          g.obstacles = 5;
          return GenerateScene(g);
        }()),
        plan(PlanScene(scene, "asip", GlobalPlanOptions{})) {}
};

void BM_SimulatedFlight(benchmark::State& state) {
  static const Setup s;
  SimOptions o;
  o.limits.max_duration_s = static_cast<double>(state.range(0));
  double sim_s = 0.0;
  for (auto _ : state) {
    const SimResult r = RunMission(s.scene, s.plan, o);
    sim_s = r.sim_time_s;
    benchmark::DoNotOptimize(r.min_clearance_m);
  }
  state.counters["sim_s"] = sim_s;
}
BENCHMARK(BM_SimulatedFlight)->Arg(1)->Arg(11)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace asip

BENCHMARK_MAIN();
