// How the mission uses the view-angle planner: which viewpoints it checks for blocking, when it
// decides, when a viewpoint counts as done, and (beyond the paper) where to shift the position
// within a bounded offset when turning alone cannot see past an obstacle.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "local/collision_field.h"
#include "local/view_angle.h"
#include "world/occluders.h"
#include "world/plan.h"
#include "world/scene.h"

namespace asip {

enum class ViewAdaptation {
  kNominal,         ///< hold every viewpoint's planned yaw
  kYaw,             ///< the paper's adaptive view angle
  kYawAndPosition,  ///< the view angle, and a bounded position shift where that is not enough
};
std::string ToString(ViewAdaptation mode);
/// "nominal", "yaw" or "yaw+position"; @throws std::invalid_argument otherwise.
ViewAdaptation ParseViewAdaptation(const std::string& text);

struct ViewAdaptationOptions {
  ViewAdaptation adaptation = ViewAdaptation::kYaw;  ///< what adapts to unforeseen obstacles
  ViewAngleOptions planner;                          ///< scores, candidates, rate, thresholds
  double max_dwell_s = 4.0;    ///< longest wait at a viewpoint for the adapted views; then the
                               ///< nominal yaw is taken and the viewpoint is done [s]
  double max_offset_m = 1.0;   ///< bound on a position shift from the viewpoint [m]
  double offset_step_m = 0.5;  ///< candidate shifts on a grid of this step [m]
  double offset_clearance_m = 0.25;  ///< a shifted position keeps uav radius + this [m]
  int min_open_cells = 6;  ///< shift only while this many of the viewpoint's occluded sampled
                           ///< cells remain unscanned [-]
  /// While the view is adapted, the UAV flies its path no faster than this, so that the camera
  /// has time to turn to the occluded cells and look at them from where they are visible [m/s].
  double look_speed_m_s = 0.3;
};

/// Everything but `adaptation`, which the simulator's record keeps beside it.
nlohmann::json ViewAdaptationOptionsToJson(const ViewAdaptationOptions& o);

class ViewAdapter {
 public:
  /// Builds the planner on the reference map of `scene` (its obstacles are ignored).
  ViewAdapter(const Scene& scene, const CameraModel& camera, double cell_size_m,
              const ViewAdaptationOptions& options);

  /// One decision at the update rate while flying toward viewpoints[current]: marks what the
  /// camera sees from `pose` as scanned, checks that viewpoint and the next lookahead - 1 for
  /// blocking in `map`, and returns the yaw to command (the nominal one when nothing is gained).
  /// `map` holds what the planners avoid (occupied voxels); `observed` the sensors' log-odds
  /// map, whose free rays tell what the camera could really see through; `unexplained` only
  /// the returns the reference map does not explain. Blocking is checked in `unexplained`: the
  /// nominal views are already clear of the reference map, and its voxelized walls would
  /// otherwise block rays that pass a wall's corner within a voxel.
  ViewDecision Update(const VoxelMap& map, const VoxelMap& observed, const VoxelMap& unexplained,
                      const CameraPose& pose, const std::vector<Viewpoint>& viewpoints,
                      size_t current);

  /// A position within max_offset_m of viewpoint vp (sideways along its view, or back) from
  /// which the most of its still unscanned occluded cells are visible, keeping the clearance in
  /// `field` and a free straight segment from `from`; nullopt when none gains anything.
  std::optional<Vec3> ShiftedPosition(const VoxelMap& map, const CollisionField& field,
                                      const Viewpoint& vp, const Vec3& from, double uav_radius_m);

  int OpenOccludedCells(int viewpoint) const { return planner_.OpenOccludedCells(viewpoint); }
  const ViewAdaptationOptions& options() const { return options_; }
  int decisions() const { return decisions_; }
  int adapted_decisions() const { return adapted_; }
  double decision_time_s() const { return decision_time_s_; }  ///< total over decisions [s]

 private:
  TargetSurface surface_;
  OcclusionIndex reference_;
  ViewAdaptationOptions options_;
  ViewAnglePlanner planner_;
  int decisions_ = 0, adapted_ = 0;
  double decision_time_s_ = 0.0;
};

}  // namespace asip
