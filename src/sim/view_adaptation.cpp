// The mission's use of the view-angle planner (see view_adaptation.h).
#include "sim/view_adaptation.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace asip {

std::string ToString(ViewAdaptation mode) {
  switch (mode) {
    case ViewAdaptation::kNominal:
      return "nominal";
    case ViewAdaptation::kYaw:
      return "yaw";
    case ViewAdaptation::kYawAndPosition:
      return "yaw+position";
  }
  return "?";
}

ViewAdaptation ParseViewAdaptation(const std::string& text) {
  if (text == "nominal") return ViewAdaptation::kNominal;
  if (text == "yaw") return ViewAdaptation::kYaw;
  if (text == "yaw+position") return ViewAdaptation::kYawAndPosition;
  throw std::invalid_argument("view adaptation '" + text +
                              "' is not one of nominal, yaw, yaw+position");
}

nlohmann::json ViewAdaptationOptionsToJson(const ViewAdaptationOptions& o) {
  return {{"planner", ViewAngleOptionsToJson(o.planner)},
          {"max_dwell_s", o.max_dwell_s},
          {"max_offset_m", o.max_offset_m},
          {"offset_step_m", o.offset_step_m},
          {"offset_clearance_m", o.offset_clearance_m},
          {"min_open_cells", o.min_open_cells},
          {"look_speed_m_s", o.look_speed_m_s}};
}

namespace {
Scene ReferenceOnly(const Scene& scene) {
  Scene s = scene;
  s.obstacles.clear();
  return s;
}
}  // namespace

ViewAdapter::ViewAdapter(const Scene& scene, const CameraModel& camera, double cell_size_m,
                         const ViewAdaptationOptions& options)
    : surface_(BuildTargetSurface(ReferenceOnly(scene), cell_size_m)),
      reference_(BuildOcclusion(scene, WorldKind::kReference)),
      options_(options),
      planner_(surface_, reference_, camera, options.planner) {
  if (!(options.max_dwell_s >= 0) || !(options.max_offset_m >= 0) || !(options.offset_step_m > 0) ||
      !(options.offset_clearance_m >= 0) || !(options.look_speed_m_s > 0)) {
    throw std::invalid_argument(
        "view adaptation: dwell, offset and clearance must not be negative, the step and the "
        "look speed positive");
  }
}

ViewDecision ViewAdapter::Update(const VoxelMap& map, const VoxelMap& observed,
                                 const VoxelMap& unexplained, const CameraPose& pose,
                                 const std::vector<Viewpoint>& viewpoints, size_t current) {
  const auto t0 = std::chrono::steady_clock::now();
  planner_.MarkScanned(map, pose, &observed);
  const size_t end = std::min(viewpoints.size(),
                              current + static_cast<size_t>(options_.planner.lookahead_viewpoints));
  for (size_t i = current; i < end; ++i) {
    const Viewpoint& vp = viewpoints[i];
    planner_.MarkBlocked(unexplained, vp.id, CameraPose{vp.p, vp.yaw, 0.0});
  }
  const ViewDecision d = planner_.Decide(map, pose.p, viewpoints[current].yaw);
  ++decisions_;
  adapted_ += d.adapted ? 1 : 0;
  decision_time_s_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return d;
}

std::optional<Vec3> ViewAdapter::ShiftedPosition(const VoxelMap& map, const CollisionField& field,
                                                 const Viewpoint& vp, const Vec3& from,
                                                 double uav_radius_m) {
  if (planner_.OpenOccludedCells(vp.id) < options_.min_open_cells) return std::nullopt;
  const Vec3 fwd(std::cos(vp.yaw), std::sin(vp.yaw), 0.0);
  const Vec3 side(-fwd.y(), fwd.x(), 0.0);
  const double step = options_.offset_step_m, lim = options_.max_offset_m;
  const int n = static_cast<int>(std::floor(lim / step + 1e-9));
  const double keep = uav_radius_m + options_.offset_clearance_m;
  std::vector<double> total, occluded;
  double best = options_.planner.min_score;
  std::optional<Vec3> choice;
  for (int b = 0; b <= n; ++b) {     // back from the wall
    for (int s = -n; s <= n; ++s) {  // sideways
      const double off = step * std::hypot(b, s);
      if ((b == 0 && s == 0) || off > lim + 1e-9) continue;
      const Vec3 q = vp.p - fwd * (step * b) + side * (step * s);
      if (field.Distance(q) < keep || !field.SegmentFree(from, q, uav_radius_m)) continue;
      planner_.CandidateScores(map, q, vp.yaw, &total, &occluded);
      const double score = *std::max_element(occluded.begin(), occluded.end());
      // Prefer the smaller shift on ties (within 5 %).
      if (score > best * 1.05 || (!choice && score > best)) {
        best = score;
        choice = q;
      }
    }
  }
  return choice;
}

}  // namespace asip
