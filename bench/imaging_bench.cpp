// The inspection product's per-frame kernels on a generated config-5 scene with 10 cracks:
// rendering one 1280 x 720 frame (goal: at most 100 ms on one core), its face regions, the
// classical crack detector on it, and the learned one (the committed model; goal: its inference
// at most 150 ms per frame on one core: OpenCV's threads are off).
#include <benchmark/benchmark.h>

#include <opencv2/core.hpp>

#include "imaging/frame_render.h"
#include "inspect/crack_detector.h"
#include "inspect/face_regions.h"
#include "inspect/inspection.h"
#include "inspect/learned_detector.h"
#include "world/defects.h"
#include "world/generator.h"

namespace asip {
namespace {

struct World {
  Scene scene;
  RenderWorld render;
  FaceIndex faces;
  Intrinsics k;
  CameraPose pose;
  World()
      : scene(MakeScene()),
        render(scene),
        faces(render.faces(), scene.wall_height),
        k(IntrinsicsOf(CameraModel{})) {
    // 2 m in front of the first crack's face, looking at it.
    const int f = CrackFace(render.faces(), scene.wall_height, scene.defects.front());
    const Face& face = render.faces()[f];
    const Vec2 mid = 0.5 * (face.a + face.b) + 2.0 * face.normal;
    pose.p = Vec3(mid.x(), mid.y(), 1.5);
    pose.yaw = std::atan2(-face.normal.y(), -face.normal.x());
  }
  static Scene MakeScene() {
    GeneratorOptions g;
    g.config = 5;
    g.defects = 10;
    return GenerateScene(g);
  }
};

const World& TheWorld() {
  static const World w;
  return w;
}

void BM_RenderFrame(benchmark::State& state) {
  const World& w = TheWorld();
  for (auto _ : state) {
    Frame f = RenderFrame(w.render, w.k, w.pose, FrameRenderOptions{}, 0);
    benchmark::DoNotOptimize(f.rgb.data());
  }
}
BENCHMARK(BM_RenderFrame)->Unit(benchmark::kMillisecond);

void BM_FaceRegions(benchmark::State& state) {
  const World& w = TheWorld();
  const Frame f = RenderFrame(w.render, w.k, w.pose, FrameRenderOptions{}, 0);
  for (auto _ : state) {
    std::vector<int> r = FaceRegions(w.faces, w.k, w.pose, f.depth, 0.05, 4.0);
    benchmark::DoNotOptimize(r.data());
  }
}
BENCHMARK(BM_FaceRegions)->Unit(benchmark::kMillisecond);

void BM_DetectCracks(benchmark::State& state) {
  const World& w = TheWorld();
  const Frame f = RenderFrame(w.render, w.k, w.pose, FrameRenderOptions{}, 0);
  const std::vector<int> regions = FaceRegions(w.faces, w.k, w.pose, f.depth, 0.05, 4.0);
  const std::vector<uint8_t> grey = GreyOf(f.rgb);
  size_t cracks = 0;
  for (auto _ : state) {
    DetectionResult d = DetectCracks(grey, w.k.width, w.k.height, regions, DetectorOptions{});
    cracks = d.cracks.size();
    benchmark::DoNotOptimize(d.mask.data());
  }
  state.counters["cracks"] = static_cast<double>(cracks);
}
BENCHMARK(BM_DetectCracks)->Unit(benchmark::kMillisecond);

// The learned model's probabilities over every tile of the frame (none skipped), tiles of at
// most the argument a side (px).
void BM_LearnedModel(benchmark::State& state) {
  cv::setNumThreads(1);
  const World& w = TheWorld();
  const Frame f = RenderFrame(w.render, w.k, w.pose, FrameRenderOptions{}, 0);
  const std::vector<uint8_t> grey = GreyOf(f.rgb);
  const DetectorOptions o;
  LearnedModel model(DefaultModelPath(), static_cast<int>(state.range(0)), o.tile_overlap_px);
  const cv::Mat all(w.k.height, w.k.width, CV_8U, cv::Scalar(255));
  model.Probabilities(grey, w.k.width, w.k.height, all);  // the network's buffers, once
  for (auto _ : state) {
    cv::Mat p = model.Probabilities(grey, w.k.width, w.k.height, all);
    benchmark::DoNotOptimize(p.data);
  }
}
BENCHMARK(BM_LearnedModel)->Arg(736)->Arg(1280)->Unit(benchmark::kMillisecond)->Repetitions(5);

// The whole learned detector (regions given): model, threshold, tracing.
void BM_DetectCracksLearned(benchmark::State& state) {
  cv::setNumThreads(1);
  const World& w = TheWorld();
  const Frame f = RenderFrame(w.render, w.k, w.pose, FrameRenderOptions{}, 0);
  const std::vector<int> regions = FaceRegions(w.faces, w.k, w.pose, f.depth, 0.05, 4.0);
  const std::vector<uint8_t> grey = GreyOf(f.rgb);
  DetectorOptions o;
  o.detector = "learned";
  CrackDetector detector(o);
  detector.Detect(grey, w.k.width, w.k.height, regions);
  size_t cracks = 0;
  for (auto _ : state) {
    DetectionResult d = detector.Detect(grey, w.k.width, w.k.height, regions);
    cracks = d.cracks.size();
    benchmark::DoNotOptimize(d.mask.data());
  }
  state.counters["cracks"] = static_cast<double>(cracks);
}
BENCHMARK(BM_DetectCracksLearned)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace asip

BENCHMARK_MAIN();
