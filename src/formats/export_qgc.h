// Plans and runs as QGroundControl mission files (.plan, JSON): take-off, then one
// MAV_CMD_NAV_WAYPOINT per point in MAV_FRAME_GLOBAL_RELATIVE_ALT around a geodetic origin.
#pragma once

#include <string>
#include <vector>

#include "formats/export_csv.h"
#include "world/plan.h"

namespace asip {

struct QgcExportOptions {
  double hold_s = 0.0;               ///< s, param1: hold time at each viewpoint
  double acceptance_radius_m = 0.3;  ///< m, param2: a waypoint counts as reached within this
  double pass_radius_m = 0.0;        ///< m, param3: 0 = fly through the waypoint itself
  double run_spacing_m = 0.5;        ///< m, a run's trajectory is thinned to points this far apart
  double cruise_speed_mps = 1.0;     ///< m/s, mission cruiseSpeed and hoverSpeed (SPEC v_max)
};

/// A plan as a .plan: take-off (command 22) at the path's first point (the start), then every
/// further point of the path, viewpoints with their heading (90 - yaw_deg, clockwise from
/// north) and hold time, transit points between them with no heading (null). A plan without a
/// path gives its viewpoints in order. Home (plannedHomePosition) is the origin.
std::string PlanToQgc(const Plan& plan, const GeoOrigin& origin, const QgcExportOptions& o = {});

/// One .plan per sortie of the plan (none without sorties): take-off (22) at the sortie's home,
/// its path as in PlanToQgc (the viewpoints with heading and hold time), and a landing
/// (MAV_CMD_NAV_LAND, 21) at its landing point instead of a last waypoint there.
std::vector<std::string> SortiesToQgc(const Plan& plan, const GeoOrigin& origin,
                                      const QgcExportOptions& o = {});

/// The file of sortie k (from 0) of a mission written to `path`: "dir/name-sortie-1.plan" for
/// "dir/name.plan" and k = 0.
std::string SortieFileName(const std::string& path, int k);

/// A run as a .plan: take-off at the first sample, then samples run_spacing_m apart (and the
/// last), each with the heading flown.
std::string RunToQgc(const Run& run, const GeoOrigin& origin, const QgcExportOptions& o = {});

/// A waypoint of a .plan read back into the local frame of its home position.
struct QgcItem {
  int command = 0;
  Vec3 p = Vec3::Zero();  ///< m, x east, y north, z up from home
  bool has_yaw = false;
  double yaw = 0.0;  ///< rad from +x toward +y
};

/// Reads the SimpleItems of a .plan (QGC JSON) around its plannedHomePosition; throws
/// InputError "FILE: JSON path: what is wrong".
std::vector<QgcItem> ReadQgcPlan(const std::string& text, const std::string& file);

}  // namespace asip
