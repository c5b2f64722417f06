// Visibility kernel: evaluating 1,000 viewpoints on a config-5 scene (target: under
// 1 s on one core), and a single viewpoint, in the reference map and the true world.
#include <benchmark/benchmark.h>

#include <random>

#include "eval/evaluate.h"
#include "sensing/visibility.h"
#include "world/generator.h"
#include "world/occluders.h"
#include "world/solids.h"

namespace asip {
namespace {

// Poses 1.0-2.0 m in front of random target cells, facing them: what a planner evaluates.
std::vector<CameraPose> PosesFacingWalls(const Scene& scene, const TargetSurface& surface, int n) {
  std::mt19937_64 rng(42);
  const Solids solids(scene);
  std::vector<CameraPose> poses;
  while (static_cast<int>(poses.size()) < n) {
    const CellColumn& c = surface.columns[rng() % surface.columns.size()];
    const Vec2 normal = surface.faces[c.face].normal;
    const double standoff = 1.0 + (rng() % 1000) / 1000.0;
    const Vec2 p = c.xy + standoff * normal;
    if (solids.InsideSolid(p) || solids.Clearance(p) < 0.4) continue;
    poses.push_back(
        {Vec3(p.x(), p.y(), 0.5 + (rng() % 2000) / 1000.0), std::atan2(-normal.y(), -normal.x())});
  }
  return poses;
}

void BM_Evaluate1000Viewpoints(benchmark::State& state) {
  GeneratorOptions g;
  g.config = 5;
  g.seed = 3;
  g.obstacles = state.range(0) ? 5 : 0;
  const Scene scene = GenerateScene(g);
  const TargetSurface surface = BuildTargetSurface(scene, 0.1);
  const OcclusionIndex occ =
      BuildOcclusion(scene, state.range(0) ? WorldKind::kTrue : WorldKind::kReference);
  const VisibilityEvaluator vis(surface, occ, CameraModel{});
  const std::vector<CameraPose> poses = PosesFacingWalls(scene, surface, 1000);
  std::vector<uint8_t> seen(surface.cell_count());
  for (auto _ : state) {
    std::fill(seen.begin(), seen.end(), 0);
    for (const CameraPose& p : poses) vis.MarkSeen(p, &seen);
    benchmark::DoNotOptimize(seen.data());
  }
  state.counters["cells"] = static_cast<double>(surface.cell_count());
  state.counters["coverage"] = surface.FlaggedArea(seen) / surface.TotalArea();
}
BENCHMARK(BM_Evaluate1000Viewpoints)
    ->Arg(0)
    ->Arg(1)
    ->ArgName("obstacles")
    ->Unit(benchmark::kMillisecond);

// The whole evaluator as `asip evaluate` runs it: target cells, occluders and 1,000 poses.
void BM_ComputeCoverageEndToEnd(benchmark::State& state) {
  GeneratorOptions g;
  g.config = 5;
  g.seed = 3;
  const Scene scene = GenerateScene(g);
  const TargetSurface surface = BuildTargetSurface(scene, 0.1);
  const std::vector<CameraPose> poses = PosesFacingWalls(scene, surface, 1000);
  for (auto _ : state) {
    benchmark::DoNotOptimize(ComputeCoverage(scene, poses, false, EvalOptions{}).coverage());
  }
}
BENCHMARK(BM_ComputeCoverageEndToEnd)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace asip

BENCHMARK_MAIN();
