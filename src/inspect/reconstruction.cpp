// The LiDAR cloud of a flight, the reconstruction's options and the defect colouring (see
// reconstruction.h); the Open3D stages are in reconstruction_open3d.cpp.
#include "inspect/reconstruction.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <random>
#include <stdexcept>

#include "eval/evaluate.h"
#include "sensing/camera.h"
#include "sensing/depth_camera.h"
#include "sensing/lidar.h"
#include "sim/sim_options.h"

namespace asip {
namespace {

// The range noise of the regenerated scans when neither the options nor the run set one, m.
constexpr double kDefaultNoiseStd = 0.02;

const std::vector<std::string> kKeys = {"enabled",
                                        "sample_every",
                                        "depth_camera",
                                        "noise_std_m",
                                        "seed",
                                        "voxel_m",
                                        "outlier_neighbours",
                                        "outlier_std_ratio",
                                        "normal_radius_m",
                                        "normal_neighbours",
                                        "poisson_depth",
                                        "density_trim",
                                        "defect_radius_m",
                                        "viewer_triangles",
                                        "completeness_m",
                                        "completeness_cell_m"};

// Distance from p to the 3D segment [a, b], m.
double SegmentDistance3(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 d = b - a;
  const double l2 = d.squaredNorm();
  const double t = l2 > 0 ? std::clamp((p - a).dot(d) / l2, 0.0, 1.0) : 0.0;
  return (p - (a + t * d)).norm();
}

// A run's settings.sim value of key when it is a number, else fallback.
double SimSetting(const Run& run, const char* key, double fallback) {
  const auto& s = run.settings;
  if (!s.contains("sim") || !s.at("sim").is_object()) return fallback;
  const auto& sim = s.at("sim");
  if (!sim.contains(key) || !sim.at(key).is_number()) return fallback;
  return sim.at(key).get<double>();
}

double MsSince(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
}

}  // namespace

nlohmann::ordered_json ReconstructionOptionsToJson(const ReconstructionOptions& o) {
  return {{"enabled", o.enabled},
          {"sample_every", o.sample_every},
          {"depth_camera", o.depth_camera},
          {"noise_std_m", o.noise_std_m},
          {"seed", o.seed},
          {"voxel_m", o.voxel_m},
          {"outlier_neighbours", o.outlier_neighbours},
          {"outlier_std_ratio", o.outlier_std_ratio},
          {"normal_radius_m", o.normal_radius_m},
          {"normal_neighbours", o.normal_neighbours},
          {"poisson_depth", o.poisson_depth},
          {"density_trim", o.density_trim},
          {"defect_radius_m", o.defect_radius_m},
          {"viewer_triangles", o.viewer_triangles},
          {"completeness_m", o.completeness_m},
          {"completeness_cell_m", o.completeness_cell_m}};
}

ReconstructionOptions ReconstructionOptionsFromJson(const nlohmann::json& j,
                                                    const ReconstructionOptions& base) {
  if (!j.is_object()) throw std::runtime_error("(top level): not an object");
  for (const auto& [k, v] : j.items()) {
    if (std::find(kKeys.begin(), kKeys.end(), k) == kKeys.end()) {
      throw std::runtime_error(fmt::format("{}: unknown key", k));
    }
  }
  ReconstructionOptions o = base;
  using sensing_internal::ReadJsonInt;
  using sensing_internal::ReadJsonNumber;
  if (j.contains("enabled")) {
    if (!j.at("enabled").is_boolean()) throw std::runtime_error("enabled: not a boolean");
    o.enabled = j.at("enabled").get<bool>();
  }
  ReadJsonInt(j, "sample_every", 1, 1000000, &o.sample_every);
  if (j.contains("depth_camera")) {
    if (!j.at("depth_camera").is_boolean()) throw std::runtime_error("depth_camera: not a boolean");
    o.depth_camera = j.at("depth_camera").get<bool>();
  }
  ReadJsonNumber(j, "noise_std_m", -1, 1, &o.noise_std_m);
  if (j.contains("seed")) {
    if (!j.at("seed").is_number_unsigned()) {
      throw std::runtime_error("seed: not an unsigned integer");
    }
    o.seed = j.at("seed").get<uint64_t>();
  }
  ReadJsonNumber(j, "voxel_m", 0.001, 1, &o.voxel_m);
  ReadJsonInt(j, "outlier_neighbours", 1, 1000, &o.outlier_neighbours);
  ReadJsonNumber(j, "outlier_std_ratio", 0.1, 100, &o.outlier_std_ratio);
  ReadJsonNumber(j, "normal_radius_m", 0.001, 10, &o.normal_radius_m);
  ReadJsonInt(j, "normal_neighbours", 3, 1000, &o.normal_neighbours);
  ReadJsonInt(j, "poisson_depth", 4, 12, &o.poisson_depth);
  ReadJsonNumber(j, "density_trim", 0, 0.9, &o.density_trim);
  ReadJsonNumber(j, "defect_radius_m", 0, 1, &o.defect_radius_m);
  ReadJsonInt(j, "viewer_triangles", 100, 10000000, &o.viewer_triangles);
  ReadJsonNumber(j, "completeness_m", 0.001, 10, &o.completeness_m);
  ReadJsonNumber(j, "completeness_cell_m", 0.005, 10, &o.completeness_cell_m);
  return o;
}

void CheckReconstructionOptions(const ReconstructionOptions& o) {
  if (o.sample_every < 1) {
    throw std::invalid_argument(fmt::format("sample_every: {} is below 1", o.sample_every));
  }
  if (!(o.voxel_m > 0)) throw std::invalid_argument("voxel_m: not positive");
  if (o.outlier_neighbours < 1) throw std::invalid_argument("outlier_neighbours: below 1");
  if (o.normal_neighbours < 3) throw std::invalid_argument("normal_neighbours: below 3");
  if (o.poisson_depth < 4 || o.poisson_depth > 12) {
    throw std::invalid_argument(
        fmt::format("poisson_depth: {} is outside [4, 12]", o.poisson_depth));
  }
  if (!(o.density_trim >= 0 && o.density_trim < 1)) {
    throw std::invalid_argument("density_trim: outside [0, 1)");
  }
}

LidarCloud RegenerateLidar(const Scene& scene, const Run& run, const ReconstructionOptions& o) {
  const SimSensorOptions defaults;
  LidarModel model;
  model.horizontal_beams =
      static_cast<int>(SimSetting(run, "lidar_horizontal_beams", defaults.lidar_horizontal_beams));
  model.vertical_beams =
      static_cast<int>(SimSetting(run, "lidar_vertical_beams", defaults.lidar_vertical_beams));
  model.noise_std_m =
      o.noise_std_m >= 0 ? o.noise_std_m : SimSetting(run, "lidar_noise_std_m", kDefaultNoiseStd);
  DepthCameraModel depth =
      DepthFromCamera(EvalOptionsFromSettings(run.settings).camera,
                      static_cast<int>(SimSetting(run, "depth_width", defaults.depth_width)),
                      static_cast<int>(SimSetting(run, "depth_height", defaults.depth_height)));
  depth.noise_std_m = model.noise_std_m;
  const RayCaster world = BuildSensorWorld(scene, WorldKind::kTrue);
  std::mt19937_64 rng(o.seed);
  LidarCloud out;
  out.noise_std_m = model.noise_std_m;
  out.horizontal_beams = model.horizontal_beams;
  out.vertical_beams = model.vertical_beams;
  auto add = [&out](const Scan& scan) {
    for (size_t k = 0; k < scan.points.size(); ++k) {
      if (!scan.hit[k]) continue;
      out.points.push_back(scan.points[k]);
      out.origins.push_back(scan.origin);
    }
    ++out.scans;
  };
  for (size_t i = 0; i < run.trajectory.size(); i += o.sample_every) {
    const CameraPose pose{run.trajectory[i].p, run.trajectory[i].yaw, 0.0};
    add(SimulateLidar(world, pose, model, &rng));
    if (o.depth_camera) {
      add(SimulateDepth(world, pose, depth, &rng));
      ++out.depth_frames;
    }
  }
  return out;
}

Reconstruction Reconstruct(const Scene& scene, const Run& run, const std::vector<Defect>& defects,
                           const ReconstructionOptions& o) {
  CheckReconstructionOptions(o);
  auto t0 = std::chrono::steady_clock::now();
  const LidarCloud lidar = RegenerateLidar(scene, run, o);
  const double lidar_ms = MsSince(t0);
  Reconstruction r = BuildReconstruction(lidar, o);
  r.stage_ms.insert(r.stage_ms.begin(), {"lidar", lidar_ms});
  t0 = std::chrono::steady_clock::now();
  r.scans = lidar.scans;
  r.noise_std_m = lidar.noise_std_m;
  r.red_points = ColourByDefects(defects, o.defect_radius_m, &r.cloud);
  r.red_vertices = ColourByDefects(defects, o.defect_radius_m, &r.mesh);
  ColourByDefects(defects, o.defect_radius_m, &r.viewer_mesh);
  r.stage_ms.emplace_back("colour", MsSince(t0));
  return r;
}

int ColourByDefects(const std::vector<Defect>& defects, double radius_m, ColouredGeometry* g) {
  constexpr std::array<uint8_t, 3> kGrey = {180, 180, 180}, kRed = {220, 30, 30};
  g->rgb.assign(g->points.size(), kGrey);
  int red = 0;
  for (const Defect& d : defects) {
    if (d.points.empty()) continue;
    // The defect's bounding box grown by the radius rules out most points cheaply.
    Vec3 lo = d.points.front(), hi = d.points.front();
    for (const Vec3& p : d.points) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    lo.array() -= radius_m;
    hi.array() += radius_m;
    for (size_t i = 0; i < g->points.size(); ++i) {
      const Vec3& p = g->points[i];
      if (g->rgb[i] == kRed || (p.array() < lo.array()).any() || (p.array() > hi.array()).any()) {
        continue;
      }
      bool near = d.points.size() == 1 && (p - d.points.front()).norm() <= radius_m;
      for (size_t k = 1; k < d.points.size() && !near; ++k) {
        near = SegmentDistance3(p, d.points[k - 1], d.points[k]) <= radius_m;
      }
      if (near) {
        g->rgb[i] = kRed;
        ++red;
      }
    }
  }
  return red;
}

}  // namespace asip
