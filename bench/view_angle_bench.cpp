// Microbenchmark of one adaptive view-angle decision (360 candidates) on a config-5 scene with
// an unmapped box in front of the inspected wall, and of the per-decision score update.
#include <benchmark/benchmark.h>

#include "global/planner.h"
#include "local/view_angle.h"
#include "world/generator.h"
#include "world/occluders.h"

namespace asip {
namespace {

struct Setup {
  Scene scene;
  Plan plan;
  TargetSurface surface;
  OcclusionIndex reference;
  VoxelMap map;
  Viewpoint vp;
  Setup()
      : scene([] {
          GeneratorOptions g;
          g.config = 5;
          g.seed = 1;
          return GenerateScene(g);
        }()),
        plan(PlanScene(scene, "asip", GlobalPlanOptions{})),
        surface(BuildTargetSurface(scene, 0.1)),
        reference(BuildOcclusion(scene, WorldKind::kReference)),
        map(MakeSceneMap(scene)) {
    map.SeedFromScene(scene);
    vp = plan.viewpoints[plan.viewpoints.size() / 2];
    // A 1 m box, 2 m tall, halfway between the viewpoint and its wall, marked occupied.
    const Vec3 f(std::cos(vp.yaw), std::sin(vp.yaw), 0.0);
    const Vec3 c = vp.p + 1.2 * f;
    const double r = map.resolution();
    for (double z = r / 2; z < 2.0; z += r)
      for (double y = c.y() - 0.5; y < c.y() + 0.5; y += r)
        for (double x = c.x() - 0.5; x < c.x() + 0.5; x += r)
          map.SetLogOdds(map.IndexOf(Vec3(x, y, z)), map.max_log_odds());
  }
};

const Setup& TheSetup() {
  static const Setup s;
  return s;
}

void BM_ViewAngleDecision(benchmark::State& state) {
  const Setup& s = TheSetup();
  ViewAnglePlanner planner(s.surface, s.reference, CameraModel{});
  planner.MarkBlocked(s.map, s.vp.id, {s.vp.p, s.vp.yaw});
  // Decide from 0.8 m beside the viewpoint, as on the approach.
  const Vec3 p = s.vp.p + 0.8 * Vec3(-std::sin(s.vp.yaw), std::cos(s.vp.yaw), 0.0);
  ViewDecision d;
  for (auto _ : state) {
    d = planner.Decide(s.map, p, s.vp.yaw);
    benchmark::DoNotOptimize(d);
  }
  state.counters["candidates"] = planner.options().candidates;
  state.counters["cells"] = d.cells_considered;
  state.counters["adapted"] = d.adapted;
}
BENCHMARK(BM_ViewAngleDecision)->Unit(benchmark::kMillisecond);

// The whole per-decision update of the simulator: scanned cells from the pose, three upcoming
// viewpoints checked for blocking (their nominal views cached after the first call), decide.
void BM_ViewAngleUpdate(benchmark::State& state) {
  const Setup& s = TheSetup();
  ViewAnglePlanner planner(s.surface, s.reference, CameraModel{});
  const size_t k = s.plan.viewpoints.size() / 2;
  for (auto _ : state) {
    planner.MarkScanned(s.map, {s.vp.p, s.vp.yaw});
    for (size_t i = k; i < k + 3 && i < s.plan.viewpoints.size(); ++i) {
      const Viewpoint& v = s.plan.viewpoints[i];
      planner.MarkBlocked(s.map, v.id, {v.p, v.yaw});
    }
    benchmark::DoNotOptimize(planner.Decide(s.map, s.vp.p, s.vp.yaw));
  }
}
BENCHMARK(BM_ViewAngleUpdate)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace asip

BENCHMARK_MAIN();
