// Independent recomputation of plan and run metrics (see evaluate.h).
#include "eval/evaluate.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "sensing/visibility.h"
#include "world/flight_time.h"
#include "world/occluders.h"
#include "world/solids.h"

namespace asip {
namespace {

double PositiveField(const nlohmann::ordered_json& j, const char* key, double base,
                     const std::string& where) {
  if (!j.contains(key)) return base;
  const auto& v = j.at(key);
  if (!v.is_number() || !std::isfinite(v.get<double>()) || v.get<double>() <= 0) {
    throw std::runtime_error(fmt::format("{}{}: not a positive number", where, key));
  }
  return v.get<double>();
}

// Distance from p to an axis-aligned box (0 inside).
double BoxDistance(const Vec3& p, const Box& b) {
  const Vec3 d = (b.min - p).cwiseMax(p - b.max).cwiseMax(Vec3::Zero());
  return d.norm();
}

}  // namespace

EvalOptions EvalOptionsFromSettings(const nlohmann::ordered_json& settings,
                                    const EvalOptions& base) {
  EvalOptions o = base;
  if (!settings.is_object()) return o;
  if (settings.contains("camera")) {
    try {
      o.camera = CameraFromJson(nlohmann::json(settings.at("camera")), base.camera);
    } catch (const std::exception& e) {
      throw std::runtime_error(fmt::format("settings.camera.{}", e.what()));
    }
  }
  o.cell_size_m = PositiveField(settings, "cell_size_m", o.cell_size_m, "settings.");
  if (o.cell_size_m < 0.01) throw std::runtime_error("settings.cell_size_m: below 0.01 m");
  o.camera_rate_hz = PositiveField(settings, "camera_rate_hz", o.camera_rate_hz, "settings.");
  if (settings.contains("uav") && settings.at("uav").is_object()) {
    o.uav.radius_m = PositiveField(settings.at("uav"), "radius_m", o.uav.radius_m, "settings.uav.");
  }
  return o;
}

nlohmann::ordered_json EvalOptionsToJson(const EvalOptions& o) {
  return {{"camera", CameraToJson(o.camera)},
          {"cell_size_m", o.cell_size_m},
          {"camera_rate_hz", o.camera_rate_hz}};
}

CoverageMap ComputeCoverage(const Scene& scene, const std::vector<CameraPose>& poses,
                            bool true_world, const EvalOptions& options) {
  CoverageMap m;
  m.surface = BuildTargetSurface(scene, options.cell_size_m);
  const OcclusionIndex occ =
      BuildOcclusion(scene, true_world ? WorldKind::kTrue : WorldKind::kReference);
  const VisibilityEvaluator vis(m.surface, occ, options.camera);
  m.seen.assign(m.surface.cell_count(), 0);
  m.gsd_mm.assign(m.surface.cell_count(), std::numeric_limits<float>::infinity());
  m.incidence_deg.assign(m.surface.cell_count(), 0.0f);
  std::vector<uint32_t> cells;
  for (const CameraPose& pose : poses) {
    cells.clear();
    vis.SeenCells(pose, &cells);
    for (uint32_t c : cells) {
      m.seen[c] = 1;
      double incidence = 0.0;
      const double g = GroundSamplingMm(options.camera, pose.p, m.surface.CellCentre(c),
                                        m.surface.CellNormal(c), &incidence);
      if (g < m.gsd_mm[c]) {
        m.gsd_mm[c] = static_cast<float>(g);
        m.incidence_deg[c] = static_cast<float>(incidence);
      }
    }
  }
  m.target_area_m2 = m.surface.TotalArea();
  m.seen_area_m2 = m.surface.FlaggedArea(m.seen);
  return m;
}

std::vector<CameraPose> PlanPoses(const Plan& plan) {
  std::vector<CameraPose> poses;
  for (const Viewpoint& v : plan.viewpoints) poses.push_back({v.p, v.yaw, v.pitch});
  return poses;
}

std::vector<CameraPose> SampleTrajectory(const std::vector<TrajectorySample>& traj,
                                         double rate_hz) {
  std::vector<CameraPose> poses;
  if (traj.empty()) return poses;
  const double dt = 1.0 / rate_hz;
  size_t k = 0;
  const double t_end = traj.back().t;
  for (double t = traj.front().t; t <= t_end + 1e-9; t += dt) {
    while (k + 1 < traj.size() && traj[k + 1].t < t) ++k;
    const TrajectorySample& a = traj[k];
    const TrajectorySample& b = traj[std::min(k + 1, traj.size() - 1)];
    const double span = b.t - a.t;
    const double u = span > 1e-12 ? std::clamp((t - a.t) / span, 0.0, 1.0) : 0.0;
    poses.push_back({a.p + u * (b.p - a.p), a.yaw + u * WrapAngle(b.yaw - a.yaw), 0.0});
  }
  return poses;
}

double MeanAbsYawChange(const std::vector<double>& yaws) {
  if (yaws.size() < 2) return 0.0;
  double s = 0.0;
  for (size_t i = 1; i < yaws.size(); ++i) s += std::abs(WrapAngle(yaws[i] - yaws[i - 1]));
  return s / static_cast<double>(yaws.size() - 1);
}

PlanMetrics EvaluatePlan(const Scene& scene, const Plan& plan, const EvalOptions& options,
                         CoverageMap* map) {
  PlanMetrics pm;
  CoverageMap m = ComputeCoverage(scene, PlanPoses(plan), false, options);
  pm.coverage_any_gsd = m.coverage();
  pm.gsd = SummariseGsd(m.surface, m.gsd_mm, m.incidence_deg, options.gsd_max_mm);
  pm.coverage = options.gsd_max_mm > 0 ? pm.gsd.coverage_at_limit : pm.coverage_any_gsd;
  std::vector<Vec3> path = plan.path;
  if (path.empty()) {
    for (const Viewpoint& v : plan.viewpoints) path.push_back(v.p);
  }
  pm.length_m = PathLength(path);
  std::vector<double> yaws;
  for (const Viewpoint& v : plan.viewpoints) yaws.push_back(v.yaw);
  pm.mean_abs_dyaw_rad = MeanAbsYawChange(yaws);
  pm.flight_time_s = EstimateFlightTime(plan, options.uav).total_s;
  pm.camera = options.camera;
  pm.violations = CheckPlan(scene, plan, options.uav);
  pm.n_viewpoints = static_cast<int>(plan.viewpoints.size());
  if (map) *map = std::move(m);
  return pm;
}

RunMetrics EvaluateRun(const Scene& scene, const Run& run, const EvalOptions& options,
                       CoverageMap* map) {
  RunMetrics rm;
  CoverageMap m = ComputeCoverage(scene, SampleTrajectory(run.trajectory, options.camera_rate_hz),
                                  true, options);
  rm.coverage_any_gsd = m.coverage();
  rm.gsd = SummariseGsd(m.surface, m.gsd_mm, m.incidence_deg, options.gsd_max_mm);
  rm.coverage = options.gsd_max_mm > 0 ? rm.gsd.coverage_at_limit : rm.coverage_any_gsd;
  std::vector<Vec3> pts;
  for (const auto& s : run.trajectory) pts.push_back(s.p);
  rm.length_m = PathLength(pts);
  if (!run.trajectory.empty()) rm.duration_s = run.trajectory.back().t - run.trajectory.front().t;
  std::vector<double> yaws;
  for (const Visit& v : run.visits) yaws.push_back(v.yaw);
  rm.mean_abs_dyaw_rad = MeanAbsYawChange(yaws);
  rm.n_visits = static_cast<int>(run.visits.size());
  rm.camera = options.camera;
  rm.violations = CheckRun(scene, run, options.uav);

  // Clearance to the true world: walls are full-height prisms, obstacles are boxes.
  const Solids solids(scene);
  rm.min_clearance_m = std::numeric_limits<double>::infinity();
  bool in_contact = false;
  for (const Vec3& p : pts) {
    double c = solids.InsideSolid(Xy(p)) ? 0.0 : solids.Clearance(Xy(p));
    if (p.z() < 0 || p.z() > scene.wall_height) c = 0.0;
    for (const Box& b : scene.obstacles) c = std::min(c, BoxDistance(p, b));
    rm.min_clearance_m = std::min(rm.min_clearance_m, c);
    const bool contact = c < options.uav.radius_m;
    if (contact && !in_contact) ++rm.collisions;
    in_contact = contact;
  }
  if (pts.empty()) rm.min_clearance_m = 0.0;

  // Occluded regions: cells the plan's nominal poses see in the reference map but not in the
  // true world.
  if (run.plan && !scene.obstacles.empty()) {
    const std::vector<CameraPose> nominal = PlanPoses(*run.plan);
    const CoverageMap ref = ComputeCoverage(scene, nominal, false, options);
    const CoverageMap truth = ComputeCoverage(scene, nominal, true, options);
    double area = 0.0, seen = 0.0;
    for (size_t i = 0; i < ref.seen.size(); ++i) {
      if (ref.seen[i] && !truth.seen[i]) {
        area += ref.surface.CellArea(i);
        if (m.seen[i]) seen += ref.surface.CellArea(i);
      }
    }
    if (area > 0) rm.occluded_region_coverage = seen / area;
  }
  if (run.metrics.contains("unreachable_viewpoints")) {
    const auto& u = run.metrics.at("unreachable_viewpoints");
    rm.unreachable_viewpoints = u.is_array()    ? static_cast<int>(u.size())
                                : u.is_number() ? u.get<int>()
                                                : 0;
  }
  if (run.metrics.contains("wall_time_s") && run.metrics.at("wall_time_s").is_number()) {
    rm.wall_time_s = run.metrics.at("wall_time_s").get<double>();
  }
  if (map) *map = std::move(m);
  return rm;
}

}  // namespace asip
