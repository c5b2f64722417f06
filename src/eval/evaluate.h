// The metrics of SPEC section 4, recomputed from a scene and a plan or run alone: coverage
// by cell area, path length, mean |dyaw|, and for runs clearance, collisions, occluded regions.
#pragma once

#include <cstdint>
#include <vector>

#include "eval/conformity.h"
#include "eval/view_quality.h"
#include "sensing/camera.h"
#include "world/plan.h"
#include "world/scene.h"
#include "world/target_surface.h"
#include "world/uav.h"

namespace asip {

struct EvalOptions {
  CameraModel camera;            ///< camera model (SPEC section 6 defaults)
  double cell_size_m = 0.1;      ///< side of the square target cells, m
  double camera_rate_hz = 10.0;  ///< rate at which a run's camera poses are sampled, Hz
  UavLimits uav;                 ///< the UAV: a run sample nearer than its radius is a collision
  /// Coverage counts a cell only where it is seen at a ground sampling distance of at most
  /// this (eval/view_quality.h); 0: off, every seen cell counts (SPEC section 4) [mm/px].
  double gsd_max_mm = 0.0;
};

/// Options as recorded in a plan's or run's settings (settings.camera, settings.cell_size_m,
/// settings.camera_rate_hz, settings.uav.radius_m), over base for what is absent. Throws
/// std::runtime_error naming the settings field when one is malformed.
EvalOptions EvalOptionsFromSettings(const nlohmann::ordered_json& settings,
                                    const EvalOptions& base = {});
nlohmann::ordered_json EvalOptionsToJson(const EvalOptions& o);

/// The target cells and which of them were seen.
struct CoverageMap {
  TargetSurface surface;
  std::vector<uint8_t> seen;         ///< per cell
  std::vector<float> gsd_mm;         ///< per cell, GSD of its best view; infinity: unseen
  std::vector<float> incidence_deg;  ///< per cell, incidence of that view
  double target_area_m2 = 0.0;
  double seen_area_m2 = 0.0;
  double coverage() const { return target_area_m2 > 0 ? seen_area_m2 / target_area_m2 : 0.0; }
};

/// Coverage of the given camera poses in the reference map or the true world.
CoverageMap ComputeCoverage(const Scene& scene, const std::vector<CameraPose>& poses,
                            bool true_world, const EvalOptions& options);

struct PlanMetrics {
  double coverage = 0.0;              ///< fraction of target area seen, in the reference map
                                      ///< (at GSD <= gsd_max_mm when that is set)
  double coverage_any_gsd = 0.0;      ///< the same at any GSD (SPEC section 4)
  GsdSummary gsd;                     ///< best-view GSD and incidence of the covered cells
  CameraModel camera;                 ///< the camera the coverage was computed with
  std::vector<Violation> violations;  ///< CheckPlan: start, viewpoint order, collisions
  double length_m = 0.0;              ///< length of the plan's path (start -> viewpoints if none)
  double mean_abs_dyaw_rad = 0.0;     ///< mean |wrap(yaw[i+1] - yaw[i])| over viewpoints
  double flight_time_s = 0.0;         ///< EstimateFlightTime in stop mode under options.uav [s]
  int n_viewpoints = 0;
};

struct RunMetrics {
  double coverage = 0.0;  ///< true world, poses sampled at camera_rate_hz (GSD as for a plan)
  double coverage_any_gsd = 0.0;      ///< the same at any GSD
  GsdSummary gsd;                     ///< best-view GSD and incidence of the covered cells
  CameraModel camera;                 ///< the camera the coverage was computed with
  std::vector<Violation> violations;  ///< CheckRun: segment collisions, teleports, acceleration
  double length_m = 0.0;              ///< executed trajectory
  double duration_s = 0.0;
  double mean_abs_dyaw_rad = 0.0;  ///< yaw held at each visit (0 when no visits)
  int n_visits = 0;
  int replacement_viewpoints = 0;          ///< viewpoints coverage repair inserted (simulated runs)
  double min_clearance_m = 0.0;            ///< to true walls and obstacles over all samples
  int collisions = 0;                      ///< entries into clearance < the UAV radius
  double occluded_region_coverage = -1.0;  ///< -1 when the run has no plan or no such region
  int unreachable_viewpoints = 0;          ///< as reported by the run (not recomputable)
  double wall_time_s = 0.0;                ///< as reported by the run
};

/// Camera poses of a plan: its viewpoints.
std::vector<CameraPose> PlanPoses(const Plan& plan);
/// Camera poses along a trajectory at rate_hz (linear in position, shortest-arc in yaw).
std::vector<CameraPose> SampleTrajectory(const std::vector<TrajectorySample>& traj, double rate_hz);
/// Mean |wrap(a[i+1] - a[i])|, 0 for fewer than two angles.
double MeanAbsYawChange(const std::vector<double>& yaws);

PlanMetrics EvaluatePlan(const Scene& scene, const Plan& plan, const EvalOptions& options,
                         CoverageMap* map = nullptr);
RunMetrics EvaluateRun(const Scene& scene, const Run& run, const EvalOptions& options,
                       CoverageMap* map = nullptr);

}  // namespace asip
