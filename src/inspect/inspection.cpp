// The inspection pipeline (see inspection.h).
#include "inspect/inspection.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <filesystem>

#include "common/error.h"
#include "common/files.h"
#include "eval/evaluate.h"
#include "formats/json_util.h"
#include "imaging/frame_io.h"
#include "inspect/face_regions.h"
#include "inspect/recon_ply.h"
#include "inspect/report_html.h"
#include "world/solids.h"

namespace asip {
namespace {

// Position at time t along the trajectory (linear between samples, clamped at the ends).
Vec3 PositionAt(const std::vector<TrajectorySample>& traj, double t) {
  if (t <= traj.front().t) return traj.front().p;
  if (t >= traj.back().t) return traj.back().p;
  const auto it = std::lower_bound(traj.begin(), traj.end(), t,
                                   [](const TrajectorySample& s, double x) { return s.t < x; });
  const TrajectorySample& b = *it;
  const TrajectorySample& a = *(it - 1);
  const double f = b.t > a.t ? (t - a.t) / (b.t - a.t) : 0.0;
  return a.p + f * (b.p - a.p);
}

void CheckKeys(const nlohmann::json& j, const std::vector<std::string>& keys) {
  if (!j.is_object()) throw std::runtime_error("(top level): not an object");
  for (const auto& [k, v] : j.items()) {
    if (std::find(keys.begin(), keys.end(), k) == keys.end()) {
      throw std::runtime_error(fmt::format("{}: unknown key", Printable(k)));
    }
  }
}

template <typename Fn>
auto Section(const nlohmann::json& j, const char* key, Fn&& read) {
  try {
    return read(j.contains(key) ? j.at(key) : nlohmann::json::object());
  } catch (const std::exception& e) {
    throw std::runtime_error(fmt::format("{}.{}", key, e.what()));
  }
}

double Millis(std::chrono::steady_clock::time_point a) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - a).count();
}

}  // namespace

nlohmann::ordered_json InspectOptionsToJson(const InspectOptions& o) {
  return {{"visits", o.visits},
          {"sample_every", o.sample_every},
          {"render", FrameRenderOptionsToJson(o.render)},
          {"detector", DetectorOptionsToJson(o.detector)},
          {"fusion", FusionOptionsToJson(o.fusion)},
          {"score",
           {{"match_distance_m", o.score.match_distance_m},
            {"min_overlap", o.score.min_overlap},
            {"sample_m", o.score.sample_m},
            {"visible_depth_m", o.score.visible_depth_m},
            {"target_gsd_mm", o.score.target_gsd_mm}}},
          {"reconstruction", ReconstructionOptionsToJson(o.reconstruction)}};
}

InspectOptions InspectOptionsFromJson(const nlohmann::json& j, const InspectOptions& base) {
  CheckKeys(j,
            {"visits", "sample_every", "render", "detector", "fusion", "score", "reconstruction"});
  InspectOptions o = base;
  if (j.contains("visits")) {
    if (!j.at("visits").is_boolean()) throw std::runtime_error("visits: not a boolean");
    o.visits = j.at("visits").get<bool>();
  }
  sensing_internal::ReadJsonInt(j, "sample_every", 0, 1000000, &o.sample_every);
  o.render = Section(j, "render", [&](const nlohmann::json& s) {
    return FrameRenderOptionsFromJson(s, o.render);
  });
  o.detector = Section(j, "detector", [&](const nlohmann::json& s) {
    return DetectorOptionsFromJson(s, o.detector);
  });
  o.fusion = Section(j, "fusion",
                     [&](const nlohmann::json& s) { return FusionOptionsFromJson(s, o.fusion); });
  o.score = Section(j, "score", [&](const nlohmann::json& s) {
    ScoreOptions r = o.score;
    sensing_internal::ReadJsonNumber(s, "match_distance_m", 1e-4, 10, &r.match_distance_m);
    sensing_internal::ReadJsonNumber(s, "min_overlap", 0, 1, &r.min_overlap);
    sensing_internal::ReadJsonNumber(s, "sample_m", 1e-4, 1, &r.sample_m);
    sensing_internal::ReadJsonNumber(s, "visible_depth_m", 1e-4, 1, &r.visible_depth_m);
    sensing_internal::ReadJsonNumber(s, "target_gsd_mm", 1e-3, 1000, &r.target_gsd_mm);
    return r;
  });
  o.reconstruction = Section(j, "reconstruction", [&](const nlohmann::json& s) {
    return ReconstructionOptionsFromJson(s, o.reconstruction);
  });
  return o;
}

InspectOptions LoadInspectOptions(const std::string& path) {
  if (path.empty()) return {};
  const nlohmann::ordered_json j = ParseJson(ReadFileText(path), path);
  try {
    return InspectOptionsFromJson(nlohmann::json::parse(j.dump()));
  } catch (const std::exception& e) {
    throw InputError(fmt::format("{}: {}", path, e.what()));
  }
}

std::vector<Capture> CapturePoints(const Run& run, double rate_hz, const InspectOptions& o) {
  std::vector<Capture> out;
  if (run.trajectory.empty()) return out;
  if (o.visits) {
    for (const Visit& v : run.visits) {
      Capture c;
      c.t = v.t;
      c.viewpoint = v.viewpoint;
      c.pose.p = PositionAt(run.trajectory, v.t);
      c.pose.yaw = v.yaw;
      if (run.plan) {
        for (const Viewpoint& vp : run.plan->viewpoints) {
          if (vp.id == v.viewpoint) c.pose.pitch = vp.pitch;
        }
      }
      out.push_back(c);
    }
  }
  if (o.sample_every > 0) {
    const std::vector<CameraPose> poses = SampleTrajectory(run.trajectory, rate_hz);
    for (size_t i = 0; i < poses.size(); i += o.sample_every) {
      out.push_back({run.trajectory.front().t + i / rate_hz, -1, poses[i]});
    }
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const Capture& a, const Capture& b) { return a.t < b.t; });
  return out;
}

void CheckRunInScene(const Scene& scene, const Run& run, const std::string& run_file,
                     const std::string& scene_file) {
  if (run.trajectory.empty()) {
    throw InputError(fmt::format("{}: trajectory: empty, no frames to take", run_file));
  }
  const Solids solids(scene);
  for (size_t i = 0; i < run.trajectory.size(); ++i) {
    const Vec3& p = run.trajectory[i].p;
    if (solids.InsideSolid(Xy(p)) || p.z() < 0 || p.z() > scene.wall_height) {
      throw InputError(fmt::format(
          "{}: trajectory[{}]: ({:.3f}, {:.3f}, {:.3f}) is outside the free space of {}: the "
          "run is not of this scene",
          run_file, i, p.x(), p.y(), p.z(), scene_file));
    }
  }
}

std::string FrameTruthName(int index) { return fmt::format("frame_{:04d}_truth.png", index); }

std::vector<uint8_t> TruthMaskOf(const Frame& frame) {
  std::vector<uint8_t> m(frame.crack_coverage.size());
  for (size_t i = 0; i < m.size(); ++i) {
    m[i] = static_cast<uint8_t>(255.0f * std::clamp(frame.crack_coverage[i], 0.0f, 1.0f) + 0.5f);
  }
  return m;
}

std::vector<uint8_t> GreyOf(const std::vector<uint8_t>& rgb) {
  std::vector<uint8_t> g(rgb.size() / 3);
  for (size_t i = 0; i < g.size(); ++i) {
    g[i] =
        static_cast<uint8_t>((77 * rgb[3 * i] + 150 * rgb[3 * i + 1] + 29 * rgb[3 * i + 2]) >> 8);
  }
  return g;
}

InspectionResult RunInspection(const Scene& scene, const Run& run, const InspectOptions& o,
                               const std::string& out_dir, const InspectProgress& progress,
                               const std::string& scene_name, const std::string& run_name) {
  CheckReconstructionOptions(o.reconstruction);
  CrackDetector detector(o.detector);
  const EvalOptions eo = EvalOptionsFromSettings(run.settings);
  const Intrinsics k = IntrinsicsOf(eo.camera);
  const RenderWorld world(scene);
  const FaceIndex faces(world.faces(), scene.wall_height);
  InspectionResult res;
  res.captures = CapturePoints(run, eo.camera_rate_hz, o);
  std::vector<std::vector<Vec3>> truth_samples;
  for (const Crack& c : scene.defects)
    truth_samples.push_back(SamplePolyline(c.points, o.score.sample_m));
  std::vector<CrackSighting> sightings(scene.defects.size());
  std::vector<FrameCrack> lifted;
  nlohmann::ordered_json frames_json = nlohmann::ordered_json::array();
  if (!out_dir.empty()) std::filesystem::create_directories(out_dir);
  for (size_t i = 0; i < res.captures.size(); ++i) {
    const Capture& cap = res.captures[i];
    auto t0 = std::chrono::steady_clock::now();
    Frame f = RenderFrame(world, k, cap.pose, o.render, static_cast<int>(i));
    f.t = cap.t;
    f.viewpoint = cap.viewpoint;
    res.render_ms.push_back(Millis(t0));
    t0 = std::chrono::steady_clock::now();
    const std::vector<int> regions = FaceRegions(
        faces, k, cap.pose, f.depth, o.fusion.region_tolerance_m, eo.camera.range_max_m);
    const DetectionResult det = detector.Detect(GreyOf(f.rgb), k.width, k.height, regions);
    res.model_ms.push_back(det.model_ms);
    const std::vector<FrameCrack> fc = LiftCracks(det, f.depth, k, cap.pose, faces, f.index);
    lifted.insert(lifted.end(), fc.begin(), fc.end());
    res.detect_ms.push_back(Millis(t0));
    AddSightings(truth_samples, k, cap.pose, f.depth, o.score, &sightings);
    if (!out_dir.empty() && o.write_images) {
      WriteFrameImages(f, out_dir);
      WriteFileAtomic((std::filesystem::path(out_dir) / FrameMaskName(f.index)).string(),
                      EncodePng(det.mask.data(), k.width, k.height, 1, 8));
    }
    nlohmann::ordered_json fj = FrameToJson(f);
    fj["mask"] = FrameMaskName(f.index);
    if (!out_dir.empty() && o.truth_masks) {
      WriteFileAtomic((std::filesystem::path(out_dir) / FrameTruthName(f.index)).string(),
                      EncodePng(TruthMaskOf(f).data(), k.width, k.height, 1, 8));
      fj["truth"] = FrameTruthName(f.index);
    }
    fj["cracks"] = fc.size();
    frames_json.push_back(fj);
    if (progress) progress(static_cast<int>(i + 1), static_cast<int>(res.captures.size()));
  }
  res.defects = FuseCracks(lifted, faces, o.fusion);
  res.score = ScoreDefects(scene.defects, sightings, res.defects, o.score);
  if (o.reconstruction.enabled) {
    const auto t0 = std::chrono::steady_clock::now();
    res.reconstruction = Reconstruct(scene, run, res.defects, o.reconstruction);
    res.reconstruction_ms = Millis(t0);
    res.reconstruction_score = ScoreReconstruction(scene, res.reconstruction, o.reconstruction);
  }
  if (out_dir.empty()) return res;
  const std::filesystem::path d(out_dir);
  nlohmann::ordered_json fr;
  fr["format"] = "asip-frames/1";
  fr["intrinsics"] = IntrinsicsToJson(k);
  fr["settings"] = InspectOptionsToJson(o);
  fr["frames"] = frames_json;
  WriteFileAtomic((d / "frames.json").string(), DumpPretty(fr));
  WriteFileAtomic((d / "defects.json").string(), DumpPretty(DefectsToJson(res.defects)));
  if (o.reconstruction.enabled) WriteReconstructionPly(res.reconstruction, out_dir);
  WriteFileAtomic((d / "inspection.json").string(), DumpPretty(InspectionToJson(res, o)));
  WriteFileAtomic((d / "report.html").string(),
                  InspectionReportHtml(scene, world, k, res, o, {scene_name, run_name}));
  return res;
}

double MedianOf(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

nlohmann::ordered_json InspectionToJson(const InspectionResult& r, const InspectOptions& o) {
  nlohmann::ordered_json j;
  j["format"] = "asip-inspection/1";
  j["settings"] = InspectOptionsToJson(o);
  j["frames"] = r.captures.size();
  j["defects"] = r.defects.size();
  j["score"] = ScoreToJson(r.score, o.score);
  j["reconstruction"] = ReconstructionScoreToJson(r.reconstruction_score);
  if (r.reconstruction_score.present) {
    const Reconstruction& rec = r.reconstruction;
    j["reconstruction"]["scans"] = rec.scans;
    j["reconstruction"]["raw_points"] = rec.raw_points;
    j["reconstruction"]["noise_std_m"] = rec.noise_std_m;
    j["reconstruction"]["red_points"] = rec.red_points;
    j["reconstruction"]["red_vertices"] = rec.red_vertices;
    j["reconstruction"]["viewer_triangles"] = rec.viewer_mesh.triangles.size();
  }
  nlohmann::ordered_json stages = nlohmann::ordered_json::object();
  for (const auto& [name, ms] : r.reconstruction.stage_ms) stages[name] = ms;
  j["timing_ms"] = {{"render_median", MedianOf(r.render_ms)},
                    {"detect_median", MedianOf(r.detect_ms)},
                    {"model_median", MedianOf(r.model_ms)},
                    {"reconstruction", r.reconstruction_ms},
                    {"reconstruction_stages", stages}};
  return j;
}

}  // namespace asip
