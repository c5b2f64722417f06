// The inspection benchmark (see bench_inspect.h).
#include "harness/bench_inspect.h"

#include <fmt/format.h>

#include <stdexcept>

#include "world/generator.h"

namespace asip {

InspectBenchReport RunInspectBench(const InspectBenchOptions& o,
                                   const InspectBenchProgress& progress) {
  if (o.scenes < 1 || o.defects < 0) {
    throw std::invalid_argument("scenes must be at least 1 and defects not negative");
  }
  InspectBenchReport rep;
  for (int i = 0; i < o.scenes; ++i) {
    GeneratorOptions g;
    g.config = o.config;
    g.scale = o.scale;
    g.seed = o.seed + static_cast<uint64_t>(i);
    g.obstacles = o.obstacles;
    g.defects = o.defects;
    const Scene scene = GenerateScene(g);
    const Plan plan = PlanScene(scene, "asip", o.plan);
    SimOptions so = o.sim;
    so.sensors.lidar_noise_std_m = o.noise_std_m;
    so.sensors.noise_seed = g.seed * 7919;
    const SimResult flight = RunMission(scene, plan, so);
    InspectOptions io = o.inspect;
    io.write_images = false;
    const InspectionResult r = RunInspection(scene, flight.run, io, "");
    InspectBenchSample s;
    s.seed = g.seed;
    s.frames = static_cast<int>(r.captures.size());
    s.defects = static_cast<int>(r.defects.size());
    s.true_cracks = static_cast<int>(scene.defects.size());
    s.render_ms_median = MedianOf(r.render_ms);
    s.detect_ms_median = MedianOf(r.detect_ms);
    s.score = r.score;
    s.reconstruction = ReconstructionScoreToJson(r.reconstruction_score);
    s.reconstruction_ms = r.reconstruction_ms;
    MergeReconstructionScores(&rep.reconstruction, r.reconstruction_score);
    MergeScores(&rep.total, r.score);
    rep.render_ms.insert(rep.render_ms.end(), r.render_ms.begin(), r.render_ms.end());
    rep.detect_ms.insert(rep.detect_ms.end(), r.detect_ms.begin(), r.detect_ms.end());
    rep.samples.push_back(std::move(s));
    if (progress) progress(i + 1, o.scenes);
  }
  return rep;
}

nlohmann::ordered_json InspectBenchToJson(const InspectBenchReport& r,
                                          const InspectBenchOptions& o) {
  nlohmann::ordered_json j;
  j["bench"] = "inspect";
  j["options"] = {{"scenes", o.scenes},           {"defects", o.defects},
                  {"config", o.config},           {"scale", o.scale},
                  {"obstacles", o.obstacles},     {"seed", o.seed},
                  {"noise_std_m", o.noise_std_m}, {"inspect", InspectOptionsToJson(o.inspect)}};
  nlohmann::ordered_json scenes = nlohmann::ordered_json::array();
  for (const InspectBenchSample& s : r.samples) {
    scenes.push_back({{"seed", s.seed},
                      {"frames", s.frames},
                      {"defects", s.defects},
                      {"true_cracks", s.true_cracks},
                      {"render_ms_median", s.render_ms_median},
                      {"detect_ms_median", s.detect_ms_median},
                      {"score", ScoreToJson(s.score, o.inspect.score)},
                      {"reconstruction", s.reconstruction},
                      {"reconstruction_ms", s.reconstruction_ms}});
  }
  j["scenes"] = scenes;
  j["score"] = ScoreToJson(r.total, o.inspect.score);
  j["reconstruction"] = ReconstructionScoreToJson(r.reconstruction);
  j["timing_ms"] = {{"frames", r.render_ms.size()},
                    {"render_median", MedianOf(r.render_ms)},
                    {"detect_median", MedianOf(r.detect_ms)}};
  return j;
}

std::string InspectBenchToText(const InspectBenchReport& r, const InspectBenchOptions& o) {
  std::string out = fmt::format(
      "{} scenes (config {}, seeds {}..{}), {} cracks each, LiDAR noise {} m: {} frames, render "
      "{:.1f} ms, detection {:.1f} ms per frame (median)\n",
      o.scenes, o.config, o.seed, o.seed + o.scenes - 1, o.defects, o.noise_std_m,
      r.render_ms.size(), MedianOf(r.render_ms), MedianOf(r.detect_ms));
  return out + ScoreToText(r.total, o.inspect.score) + ReconstructionScoreToText(r.reconstruction);
}

}  // namespace asip
