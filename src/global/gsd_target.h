// Planning to a ground sampling distance (GSD) and an overlap, as an inspector states a job:
// the standoff, the spacing of viewpoints along a wall and between rows follow from the target
// GSD G, the overlap F and the camera, for every method; the faces where G cannot be reached
// are found and reported with the reason.
//
// The GSD model is the evaluator's (eval/view_quality.h): from a camera at distance d of a
// point on a face, seen at incidence theta, GSD = 1000 k d / cos(theta) mm/px with
// k = 2 tan(hfov / 2) / image_width_px (m per px per m of range). A camera at standoff s in
// front of a plane sees a point offset by (u, w) along and up the plane at d^2 = s^2 + u^2 + w^2
// and cos(theta) = s / d, so GSD = 1000 k (s^2 + u^2 + w^2) / s. With the reach L = G / (1000 k)
// (the head-on distance at which one pixel spans G):
//   - the points at GSD <= G form the disc u^2 + w^2 <= s (L - s) on the plane;
//   - the standoff s_G = L / (1 + tan^2(hfov / 2) + tan^2(vfov / 2)) puts the corners of a level
//     image exactly at G, so the whole footprint 2 s_G tan(hfov / 2) x 2 s_G tan(vfov / 2) is
//     at GSD <= G;
//   - viewpoints are spaced by footprint x (1 - F) along the wall and between rows;
//   - a point w above the highest flight height is reachable at G from some standoff only when
//     w <= L / 2 (the least GSD over s is 1000 k 2 w, at s = w); likewise below the lowest one.
// Rows of the pattern that would lie above the highest (below the lowest) flight height are
// flown at that height with the camera pitched to the band's centre; the spacing of such a row
// is 2 u (1 - F) with u = sqrt(s (L - s) - w^2) the half-width still at G at its farthest cell
// (w up or down from the camera).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "global/planner.h"

namespace asip {

/// What GsdPlanning derives from a target GSD and overlap for one camera.
struct GsdGeometry {
  double gsd_mm = 0.0;         ///< target, mm/px
  double overlap = 0.0;        ///< share of a footprint overlapping its neighbours'
  double reach_m = 0.0;        ///< L: head-on distance at which one pixel spans the target, m
  double standoff_m = 0.0;     ///< s_G, m
  double footprint_w_m = 0.0;  ///< 2 s_G tan(hfov / 2), m
  double footprint_h_m = 0.0;  ///< 2 s_G tan(vfov / 2), m
  double spacing_m = 0.0;      ///< footprint_w_m (1 - overlap), m
  double row_spacing_m = 0.0;  ///< footprint_h_m (1 - overlap), m
};

/// The geometry of `target` (target.gsd_mm > 0) for `camera`; s_G is capped at range_max_m.
/// Throws std::invalid_argument "0.5 mm/px needs a standoff of 0.152 m, nearer than the
/// camera's range_min_m = 0.3 m" when s_G is below the camera's depth range.
GsdGeometry GsdGeometryOf(const CameraModel& camera, const GsdTarget& target);

/// Half-width [m] along the face still at GSD <= G at vertical offset w [m] from a camera at
/// standoff s [m]: sqrt(s (L - s) - w^2), or 0 when none.
double GsdHalfWidth(const GsdGeometry& g, double s, double w);

/// Options for planning to options.common.gsd, for every method: the asip pattern's standoff,
/// overlaps and GSD rows; the gap viewpoints' standoffs; the baselines' candidate distances,
/// heights, pitched edge candidates and sample spacing. The other options are kept. Returns
/// `options` unchanged when the target is off (gsd_mm = 0).
GlobalPlanOptions GsdPlanning(const GlobalPlanOptions& options, double wall_height);

/// The plan's GSD record (metrics.gsd): the target and what it gave (standoff, spacings,
/// reach), the coverage at the target in the reference map, and per target face left partly
/// unseen at the target, its ends, the area and why (too high or too low for the flight
/// heights allowed, no room for the UAV within reach, or missed by the plan).
nlohmann::ordered_json GsdReport(const PlanningContext& ctx, const GlobalPlanOptions& options,
                                 const GsdGeometry& g, const Plan& plan);

/// One line for people: the target, the standoff and spacings, the coverage at the target and
/// the shares unseen at it by kind (from GsdReport's record).
std::string FormatGsdRecord(const nlohmann::ordered_json& record);

}  // namespace asip
