// What every global planning method shares for one scene: the target cells, the reference
// map's occluders and solids, the camera's visibility of cells, collision-free travel, and
// the assembly of an ordered viewpoint list into a finished asip-plan/1 value.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "global/sorties.h"
#include "global/travel.h"
#include "sensing/visibility.h"
#include "world/occluders.h"
#include "world/plan.h"
#include "world/solids.h"
#include "world/uav.h"

namespace asip {

/// A ground sampling distance to plan to (global/gsd_target.h).
struct GsdTarget {
  double gsd_mm = 0.0;   ///< GSD every target cell should be seen at, mm/px; 0: off
  double overlap = 0.2;  ///< share of a footprint overlapping its neighbours' (along, rows), 0..0.9
};

/// Settings common to all methods (SPEC section 6 defaults).
struct CommonPlanOptions {
  CameraModel camera;        ///< inspection camera
  double cell_size_m = 0.1;  ///< side of the target cells used for coverage, m
  UavLimits uav;             ///< the UAV: its radius keeps travel and viewpoints clear of walls
  TravelOptions travel;      ///< clearance and raster of travel paths
  /// With gsd.gsd_mm > 0 the methods plan to that GSD (GsdPlanning) and a cell counts as seen
  /// only at that GSD or finer, in planning and in the plan's coverage.
  GsdTarget gsd;
  /// With sorties.max_flight_s > 0 the tour is split into sorties that fit it (PlanScene).
  SortieOptions sorties;
};

class PlanningContext {
 public:
  PlanningContext(const Scene& scene, const CommonPlanOptions& options);
  PlanningContext(const PlanningContext&) = delete;
  PlanningContext& operator=(const PlanningContext&) = delete;

  const Scene& scene() const { return scene_; }
  const CommonPlanOptions& options() const { return options_; }
  const TargetSurface& surface() const { return surface_; }
  const Solids& solids() const { return solids_; }
  const VisibilityEvaluator& visibility() const { return *visibility_; }
  const TravelGraph& travel() const { return travel_; }
  const Vec3& start() const { return start_; }

  /// Whether a UAV can hover at xy and fly there from the start: at least `clearance` from
  /// every solid edge, in a free travel-grid cell of the start's region.
  bool Usable(const Vec2& xy, double clearance) const;
  /// Why Usable(xy, clearance) is false ("" when it is true): inside a solid, too near one,
  /// or free but in a region the start cannot reach (a closed room, a blocked corridor).
  std::string WhyUnusable(const Vec2& xy, double clearance) const;

  /// Cells seen from each pose, in the reference map.
  std::vector<std::vector<uint32_t>> SeenSets(const std::vector<CameraPose>& poses) const;

 private:
  const Scene& scene_;
  CommonPlanOptions options_;
  TargetSurface surface_;
  Solids solids_;
  OcclusionIndex occlusion_;
  std::unique_ptr<VisibilityEvaluator> visibility_;
  TravelGraph travel_;
  Vec3 start_;
  int start_region_ = -1;  // travel-grid region of the start
};

/// A viewpoint the planner could not use, and why.
struct UnreachableViewpoint {
  Vec3 p = Vec3::Zero();
  double yaw = 0.0;
  std::string reason;
};

/// Everything a method decided, before assembly.
struct PlanDraft {
  std::string method;
  nlohmann::ordered_json settings = nlohmann::ordered_json::object();
  std::vector<SegmentInfo> segments;
  std::vector<Viewpoint> viewpoints;  ///< in visiting order; cluster ids in order of first visit
  std::vector<UnreachableViewpoint> unreachable;
  nlohmann::ordered_json extra_metrics = nlohmann::ordered_json::object();
};

/// Fills clusters from the viewpoints' cluster ids, the collision-free path from the start
/// through the viewpoints, and metrics (coverage, length_m, mean_abs_dyaw_rad, n_viewpoints,
/// plan_time_s from t0_s on SteadySeconds() to the end of assembly, unreachable viewpoints)
/// plus the common settings.
Plan AssemblePlan(const PlanningContext& context, PlanDraft draft, double t0_s);

/// Seconds on a steady clock, for plan_time_s.
double SteadySeconds();

/// camera, cell_size_m, uav, travel, gsd {target_mm, overlap} when the target is on, and
/// sorties {max_flight_s, reserve, max_rotations} when they are.
nlohmann::ordered_json CommonOptionsToJson(const CommonPlanOptions& o);

}  // namespace asip
