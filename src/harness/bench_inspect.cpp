// The inspection benchmark (see bench_inspect.h).
#include "harness/bench_inspect.h"

#include <fmt/format.h>

#include <algorithm>
#include <limits>
#include <opencv2/core.hpp>
#include <stdexcept>

#include "world/generator.h"

namespace asip {
namespace {

// The detectors compared: the options' list, else the inspection's own detector.
std::vector<std::string> DetectorsOf(const InspectBenchOptions& o) {
  if (!o.detectors.empty()) return o.detectors;
  return {o.inspect.detector.detector};
}

void AddDetectorFigures(const InspectionResult& r, DetectorBenchFigures* f) {
  for (size_t i = 0; i < r.defects.size(); ++i) {
    const int t = i < r.score.detection_truth.size() ? r.score.detection_truth[i] : -1;
    f->detection_width_mm.push_back(t >= 0 ? r.score.truths[t].width_mm : r.defects[i].width_mm);
  }
  MergeScores(&f->total, r.score);
  f->detect_ms.insert(f->detect_ms.end(), r.detect_ms.begin(), r.detect_ms.end());
  f->model_ms.insert(f->model_ms.end(), r.model_ms.begin(), r.model_ms.end());
}

struct WidthClass {
  const char* name;
  double lo, hi;  // mm, [lo, hi)
};

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr WidthClass kWidthClasses[] = {
    {"all", 0, kInf},     {"<0.6mm", 0, 0.6},  {"0.6-1mm", 0.6, 1.0}, {"1-2mm", 1.0, 2.0},
    {">=2mm", 2.0, kInf}, {"0.3-1mm", 0, 1.0}, {">=1mm", 1.0, kInf}};

double Median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

nlohmann::ordered_json DetectorClassesToJson(const DetectorBenchFigures& f) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (const WidthClass& c : kWidthClasses) {
    auto in = [&c](double w) { return w >= c.lo && w < c.hi; };
    int cracks = 0, found = 0, dets = 0, matched = 0;
    std::vector<double> loc;
    for (const TruthRecord& t : f.total.truths) {
      if (!in(t.width_mm)) continue;
      ++cracks;
      if (t.recalled) {
        ++found;
        loc.push_back(t.localisation_m);
      }
    }
    for (size_t i = 0; i < f.detection_width_mm.size(); ++i) {
      if (!in(f.detection_width_mm[i])) continue;
      ++dets;
      matched += i < f.total.detection_truth.size() && f.total.detection_truth[i] >= 0;
    }
    const double recall = cracks > 0 ? static_cast<double>(found) / cracks : 0.0;
    const double precision = dets > 0 ? static_cast<double>(matched) / dets : 0.0;
    const double f1 = precision + recall > 0 ? 2 * precision * recall / (precision + recall) : 0.0;
    out.push_back({{"class", c.name},
                   {"cracks", cracks},
                   {"found", found},
                   {"recall", recall},
                   {"detections", dets},
                   {"matched_detections", matched},
                   {"precision", precision},
                   {"f1", f1},
                   {"localisation_median_m", Median(loc)}});
  }
  return out;
}

InspectBenchReport RunInspectBench(const InspectBenchOptions& o,
                                   const InspectBenchProgress& progress) {
  if (o.scenes < 1 || o.defects < 0) {
    throw std::invalid_argument("scenes must be at least 1 and defects not negative");
  }
  // OpenCV's own threads off: the times per frame are one core's, side by side.
  cv::setNumThreads(1);
  InspectBenchReport rep;
  const std::vector<std::string> detectors = DetectorsOf(o);
  for (const std::string& d : detectors) {
    DetectorBenchFigures f;
    f.detector = d;
    rep.detectors.push_back(std::move(f));
  }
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
    io.detector.detector = detectors.front();
    const InspectionResult r = RunInspection(scene, flight.run, io, "");
    AddDetectorFigures(r, &rep.detectors.front());
    // The other detectors on the same flight and frames (the renderer is deterministic).
    io.reconstruction.enabled = false;
    for (size_t d = 1; d < detectors.size(); ++d) {
      io.detector.detector = detectors[d];
      AddDetectorFigures(RunInspection(scene, flight.run, io, ""), &rep.detectors[d]);
    }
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
  nlohmann::ordered_json dets = nlohmann::ordered_json::array();
  for (const DetectorBenchFigures& f : r.detectors) {
    dets.push_back(
        {{"detector", f.detector},
         {"score", ScoreToJson(f.total, o.inspect.score)},
         {"classes", DetectorClassesToJson(f)},
         {"timing_ms",
          {{"detect_median", MedianOf(f.detect_ms)}, {"model_median", MedianOf(f.model_ms)}}}});
  }
  j["detectors"] = dets;
  return j;
}

std::string InspectBenchToText(const InspectBenchReport& r, const InspectBenchOptions& o) {
  std::string out = fmt::format(
      "{} scenes (config {}, seeds {}..{}), {} cracks each, LiDAR noise {} m: {} frames, render "
      "{:.1f} ms, detection {:.1f} ms per frame (median)\n",
      o.scenes, o.config, o.seed, o.seed + o.scenes - 1, o.defects, o.noise_std_m,
      r.render_ms.size(), MedianOf(r.render_ms), MedianOf(r.detect_ms));
  out += ScoreToText(r.total, o.inspect.score) + ReconstructionScoreToText(r.reconstruction);
  if (r.detectors.size() < 2) return out;
  out += fmt::format("{:<10} {:<8} {:>6} {:>5} {:>6} {:>5} {:>7} {:>9} {:>6} {:>9} {:>9} {:>8}\n",
                     "detector", "class", "cracks", "found", "recall", "dets", "matched",
                     "precision", "F1", "loc_med_m", "detect_ms", "model_ms");
  for (const DetectorBenchFigures& f : r.detectors) {
    for (const auto& c : DetectorClassesToJson(f)) {
      out += fmt::format(
          "{:<10} {:<8} {:>6} {:>5} {:>6.3f} {:>5} {:>7} {:>9.3f} {:>6.3f} {:>9.4f} {:>9.1f} "
          "{:>8.1f}\n",
          f.detector, c["class"].get<std::string>(), c["cracks"].get<int>(), c["found"].get<int>(),
          c["recall"].get<double>(), c["detections"].get<int>(), c["matched_detections"].get<int>(),
          c["precision"].get<double>(), c["f1"].get<double>(),
          c["localisation_median_m"].get<double>(), MedianOf(f.detect_ms), MedianOf(f.model_ms));
    }
  }
  return out;
}

}  // namespace asip
