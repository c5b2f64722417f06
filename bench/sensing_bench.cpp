// Sensing kernels: one 14,400-beam LiDAR scan of 10 m range inserted into
// the live map (at most 10 ms), one depth image inserted, one local EDT update; also the
// ray casting of the simulated sensors and, for comparison, OctoMap's own insertion.
#include <benchmark/benchmark.h>
#include <octomap/octomap.h>

#include "sensing/depth_camera.h"
#include "sensing/distance_field.h"
#include "sensing/incremental_distance_field.h"
#include "sensing/voxel_map.h"
#include "world/generator.h"

namespace asip {
namespace {

struct World {
  Scene scene;
  RayCaster caster;
  CameraPose pose;
};

// A config-5 benchmark scene with hidden boxes; the sensor in free space near its middle.
const World& BenchWorld() {
  static const World w = [] {
    GeneratorOptions g;
    g.config = 5;
    g.seed = 3;
    g.obstacles = 8;
    Scene s = GenerateScene(g);
    RayCaster c = BuildSensorWorld(s);
    const VoxelMap probe = [&] {
      VoxelMap m = MakeSceneMap(s);
      m.SeedFromScene(s);
      return m;
    }();
    CameraPose pose{Vec3(15.05, 15.05, 1.5), 0.4};
    for (double r = 0; r < 10 && probe.IsOccupied(pose.p); r += 0.25) {
      pose.p = Vec3(15.05 + r, 15.05 - r, 1.5);
    }
    return World{std::move(s), std::move(c), pose};
  }();
  return w;
}

LidarModel BenchLidar() {
  LidarModel m;  // 360 x 40 = 14,400 beams
  m.range_max_m = 10.0;
  return m;
}

void BM_SimulateLidar14400(benchmark::State& state) {
  const World& w = BenchWorld();
  for (auto _ : state) benchmark::DoNotOptimize(SimulateLidar(w.caster, w.pose, BenchLidar()));
}
BENCHMARK(BM_SimulateLidar14400)->Unit(benchmark::kMillisecond);

void BM_InsertLidarScan14400(benchmark::State& state) {
  const World& w = BenchWorld();
  const Scan scan = SimulateLidar(w.caster, w.pose, BenchLidar());
  VoxelMap map = MakeSceneMap(w.scene);
  map.SeedFromScene(w.scene);
  for (auto _ : state) {
    map.InsertScan(scan);
    benchmark::ClobberMemory();
  }
  int hits = 0;
  for (uint8_t h : scan.hit) hits += h;
  state.counters["beams"] = static_cast<double>(scan.points.size());
  state.counters["returns"] = hits;
  state.counters["map_voxels"] = static_cast<double>(map.voxel_count());
}
BENCHMARK(BM_InsertLidarScan14400)->Unit(benchmark::kMillisecond);

void BM_InsertDepthImage(benchmark::State& state) {
  const World& w = BenchWorld();
  DepthCameraModel model;
  model.width = static_cast<int>(state.range(0));
  model.height = model.width * 3 / 4;
  const Scan scan = SimulateDepth(w.caster, w.pose, model);
  VoxelMap map = MakeSceneMap(w.scene);
  for (auto _ : state) {
    map.InsertScan(scan);
    benchmark::ClobberMemory();
  }
  state.counters["rays"] = static_cast<double>(scan.points.size());
}
BENCHMARK(BM_InsertDepthImage)->Arg(64)->Arg(640)->ArgName("width")->Unit(benchmark::kMillisecond);

void BM_DistanceFieldUpdate(benchmark::State& state) {
  const World& w = BenchWorld();
  VoxelMap map = MakeSceneMap(w.scene);
  map.SeedFromScene(w.scene);
  map.InsertScan(SimulateLidar(w.caster, w.pose, BenchLidar()));
  DistanceField df;  // default window 8 x 8 x 4 m
  for (auto _ : state) {
    df.Update(map, w.pose.p);
    benchmark::DoNotOptimize(df.DistanceAt(Vec3i(0, 0, 0)));
  }
  state.counters["window_voxels"] =
      static_cast<double>(df.size().x()) * df.size().y() * df.size().z();
}
BENCHMARK(BM_DistanceFieldUpdate)->Unit(benchmark::kMillisecond);

// The whole map's field kept up to date: per iteration, a 2 x 2 x 2 voxel block of returns
// appears (a new obstacle's corner, as the live map's dilated returns do) and the field applies
// it; the block is removed again outside the timing, so every iteration flips 8 voxels each way.
void BM_IncrementalDistanceFieldFlips(benchmark::State& state) {
  const World& w = BenchWorld();
  VoxelMap map = MakeSceneMap(w.scene);
  map.SeedFromScene(w.scene);
  map.InsertScan(SimulateLidar(w.caster, w.pose, BenchLidar()));
  IncrementalDistanceField field;
  field.Update(map);
  const Vec3i at = map.IndexOf(w.pose.p + Vec3(1.0, 0.5, -0.3));
  auto set = [&](float l) {
    for (int z = 0; z < 2; ++z)
      for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 2; ++x) map.SetLogOdds(at + Vec3i(x, y, z), l);
  };
  for (auto _ : state) {
    set(map.max_log_odds());
    field.Update(map);
    state.PauseTiming();
    set(map.min_log_odds());
    field.Update(map);
    state.ResumeTiming();
  }
  state.counters["map_voxels"] = static_cast<double>(map.voxel_count());
}
BENCHMARK(BM_IncrementalDistanceFieldFlips)->Unit(benchmark::kMicrosecond);

// The reason the live map is not an octree: OctoMap's insertion of the same scan.
void BM_OctomapInsertPointCloud14400(benchmark::State& state) {
  const World& w = BenchWorld();
  const Scan scan = SimulateLidar(w.caster, w.pose, BenchLidar());
  octomap::Pointcloud cloud;
  for (size_t i = 0; i < scan.points.size(); ++i) {
    const Vec3 p =
        scan.hit[i] ? scan.points[i] : scan.origin + 2.0 * (scan.points[i] - scan.origin);
    cloud.push_back(static_cast<float>(p.x()), static_cast<float>(p.y()),
                    static_cast<float>(p.z()));
  }
  const octomap::point3d o(scan.origin.x(), scan.origin.y(), scan.origin.z());
  octomap::OcTree tree(0.1);
  for (auto _ : state) tree.insertPointCloud(cloud, o, scan.max_range);
}
BENCHMARK(BM_OctomapInsertPointCloud14400)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace asip

BENCHMARK_MAIN();
