// GenerateViewpoints of the paper's Algorithm 1: per segment, a linear pattern of viewpoints
// at a standoff facing the surface, spaced from the camera footprint with an overlap, in as
// many rows as the wall height needs; moved or dropped where they would collide.
#pragma once

#include <functional>
#include <vector>

#include "global/segmentation.h"
#include "sensing/camera.h"
#include "world/solids.h"  // ClearanceCheck

namespace asip {

struct ViewpointOptions {
  double standoff_m = 2.7;         ///< nominal distance from the surface (one row covers 3 m), m
  double min_standoff_m = 0.7;     ///< closest standoff tried when the nominal one collides, m
  double standoff_step_m = 0.1;    ///< standoff decrement when looking for room, m
  double overlap = 0.2;            ///< share of a footprint overlapping its neighbour's (0..0.9)
  double vertical_overlap = 0.02;  ///< the same between rows of viewpoints (0..0.9)
  /// Rows must reach the lowest and highest cell centres, this far from floor and top, m
  /// (half the coverage cell size).
  double cell_margin_m = 0.05;
  double margin_m = 0.1;          ///< clearance beyond the radius a viewpoint keeps, m
  double min_z_m = 0.5;           ///< lowest flight height, m
  double ceiling_margin_m = 0.5;  ///< highest flight height below the wall top, m
  /// Set by GsdPlanning (global/gsd_target.h), not read from a config: the reach L of the GSD
  /// target, m. > 0: the rows are GsdRowHeights, and a band of cells beyond the flight heights
  /// gets a pitched row at the edge height; 0: the rows of the camera footprint alone.
  double gsd_reach_m = 0.0;
};

/// A candidate viewpoint of one segment: column k along the segment and row r in z.
struct SegmentViewpoint {
  int segment = 0;
  int column = 0;  ///< position index along the segment (0 .. columns - 1)
  int row = 0;     ///< height index (0 = lowest)
  Vec3 p = Vec3::Zero();
  double yaw = 0.0;  ///< facing the segment: atan2 of -normal
  double standoff_m = 0.0;
  double pitch = 0.0;  ///< rad, up positive (pitched GSD rows only)
};

struct ViewpointSet {
  std::vector<SegmentViewpoint> viewpoints;
  int moved = 0;    ///< viewpoints placed closer than the nominal standoff
  int dropped = 0;  ///< viewpoints with no collision-free standoff
  /// Where the dropped ones would have been at the standoff chosen for their segment (for
  /// reporting what dropping them costs in coverage).
  std::vector<SegmentViewpoint> dropped_viewpoints;
};

/// The flight heights a viewpoint may take: [min(min_z_m, H / 2), max(that, H -
/// ceiling_margin_m)] for wall height H, m.
struct FlightHeights {
  double z_lo = 0.0, z_hi = 0.0;
};
FlightHeights FlightHeightsOf(double wall_height, const ViewpointOptions& options);

/// The level rows of the GSD pattern at standoff d (global/gsd_target.h): n = ceil((hi - lo) /
/// (2 d tan(vfov / 2) (1 - vertical_overlap))) bands over [lo, hi] = [max(cell_margin_m,
/// z_lo - d tan(vfov / 2)), min(H - cell_margin_m, z_hi + d tan(vfov / 2))], each flown at its
/// centre clamped to [z_lo, z_hi], m.
std::vector<double> GsdLevelRows(double d, double wall_height, double tan_v,
                                 const ViewpointOptions& options);

/// Whether a UAV can hover at a horizontal position (clearance, reachability).
using PositionCheck = std::function<bool(const Vec2&)>;

/// Viewpoints for every segment. Spacing along the segment is the footprint width
/// 2 d tan(hfov / 2) times (1 - overlap); rows likewise from the VFOV, between min_z_m and
/// wall_height - ceiling_margin_m. A segment some of whose viewpoints fail `usable` has its
/// standoff reduced in standoff_step_m steps down to min_standoff_m, keeping the standoff
/// that loses fewest; viewpoints still failing are dropped. With gsd_reach_m > 0 the rows and
/// spacings are those of the GSD target (global/gsd_target.h) at each standoff tried.
ViewpointSet GenerateViewpoints(const std::vector<SurfaceSegment>& segments,
                                const PositionCheck& usable, double wall_height,
                                const CameraModel& camera, const ViewpointOptions& options = {});

/// The usual check: at least uav_radius_m + margin_m from every solid edge, outside solids.
PositionCheck ClearanceCheck(const Solids& solids, double uav_radius_m,
                             const ViewpointOptions& options);

}  // namespace asip
