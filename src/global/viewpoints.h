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
};

/// A candidate viewpoint of one segment: column k along the segment and row r in z.
struct SegmentViewpoint {
  int segment = 0;
  int column = 0;  ///< position index along the segment (0 .. columns - 1)
  int row = 0;     ///< height index (0 = lowest)
  Vec3 p = Vec3::Zero();
  double yaw = 0.0;  ///< facing the segment: atan2 of -normal
  double standoff_m = 0.0;
};

struct ViewpointSet {
  std::vector<SegmentViewpoint> viewpoints;
  int moved = 0;    ///< viewpoints placed closer than the nominal standoff
  int dropped = 0;  ///< viewpoints with no collision-free standoff
  /// Where the dropped ones would have been at the standoff chosen for their segment (for
  /// reporting what dropping them costs in coverage).
  std::vector<SegmentViewpoint> dropped_viewpoints;
};

/// Whether a UAV can hover at a horizontal position (clearance, reachability).
using PositionCheck = std::function<bool(const Vec2&)>;

/// Viewpoints for every segment. Spacing along the segment is the footprint width
/// 2 d tan(hfov / 2) times (1 - overlap); rows likewise from the VFOV, between min_z_m and
/// wall_height - ceiling_margin_m. A segment some of whose viewpoints fail `usable` has its
/// standoff reduced in standoff_step_m steps down to min_standoff_m, keeping the standoff
/// that loses fewest; viewpoints still failing are dropped.
ViewpointSet GenerateViewpoints(const std::vector<SurfaceSegment>& segments,
                                const PositionCheck& usable, double wall_height,
                                const CameraModel& camera, const ViewpointOptions& options = {});

/// The usual check: at least uav_radius_m + margin_m from every solid edge, outside solids.
PositionCheck ClearanceCheck(const Solids& solids, double uav_radius_m,
                             const ViewpointOptions& options);

}  // namespace asip
