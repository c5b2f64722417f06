// View quality of covered cells (what an inspector gets from the images): the ground sampling
// distance (GSD) of the best view of each cell and the incidence of that view.
//
// GSD of a pinhole camera along its image width: one pixel spans 2 d tan(hfov / 2) / width at
// distance d (the length of the ray from the camera to the cell centre), and a face seen at
// incidence theta (the angle between that ray and the face normal) stretches it by
// 1 / cos(theta). The best view of a cell is the one of least GSD among the poses that see it
// (SPEC section 4 "seen").
#pragma once

#include <vector>

#include "sensing/camera.h"
#include "world/target_surface.h"

namespace asip {

/// GSD [mm/px] of the point q on a face of unit horizontal normal n seen from p, and the
/// incidence [deg] of that view in *incidence_deg.
double GroundSamplingMm(const CameraModel& camera, const Vec3& p, const Vec3& q, const Vec2& n,
                        double* incidence_deg);

/// The figures of the best views over the seen cells.
struct GsdSummary {
  double limit_mm = 0.0;            ///< the limit counted against; 0: none
  double coverage_at_limit = 0.0;   ///< area seen at GSD <= limit_mm / target area
  double median_mm = 0.0;           ///< median best GSD of the seen cells (by cell count)
  double p95_mm = 0.0;              ///< its 95th percentile
  double mean_incidence_deg = 0.0;  ///< mean incidence of the best views of the covered cells
};

/// Summary of per-cell best GSDs (`gsd_mm`, infinity where unseen) and their incidences,
/// counting as covered the cells at GSD <= limit_mm (every seen cell when limit_mm <= 0).
GsdSummary SummariseGsd(const TargetSurface& surface, const std::vector<float>& gsd_mm,
                        const std::vector<float>& incidence_deg, double limit_mm);

}  // namespace asip
