// A 3D polyline parametrised by arc length: the cumulative lengths, the point at an arc
// length, and the forward projection of a position onto it, shared by the simulator's path
// followers.
#pragma once

#include <vector>

#include "geometry/types.h"

namespace asip {

/// Arc length at each vertex of pts, from 0 at the first [m].
std::vector<double> ArcLengths(const std::vector<Vec3>& pts);

/// Index of the segment [i, i + 1] that holds arc length s, clamped to the first and last
/// segment (0 for a polyline of fewer than two points).
int SegmentAt(const std::vector<double>& arc, double s);

/// The point at arc length s (clamped to [0, length]) of pts with arc lengths arc.
Vec3 PointAtArc(const std::vector<Vec3>& pts, const std::vector<double>& arc, double s);

/// The arc length in [s_from, s_max] of the point nearest p, searched over the segments from
/// the one holding s_from up to s_max; s_from when none is nearer than the point at s_from.
/// It never goes back, so a follower that passes near its own path again keeps its progress.
double ProjectForward(const std::vector<Vec3>& pts, const std::vector<double>& arc, const Vec3& p,
                      double s_from, double s_max);

}  // namespace asip
