// Planar polygon and polyline predicates: areas, containment, segment intersection and
// distances, self-intersection search, widening a polyline into a wall outline, arc chords.
#pragma once

#include <optional>
#include <utility>

#include "geometry/types.h"

namespace asip {

/// Signed area of a closed polygon (m^2): positive when counter-clockwise.
double SignedArea(const Polyline2& poly);

/// True when p lies strictly inside the closed polygon (even-odd rule). Points on the
/// boundary may go either way; callers that care offset the point first.
bool PointInPolygon(const Vec2& p, const Polyline2& poly);

/// Distance from point p to the segment [a, b] (m).
double PointSegmentDistance(const Vec2& p, const Vec2& a, const Vec2& b);

/// True when the closed segments [a, b] and [c, d] share at least one point.
bool SegmentsIntersect(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d);

/// Minimum distance between the closed segments [a, b] and [c, d] (m); 0 when they intersect.
double SegmentSegmentDistance(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d);

/// Edges of a polyline: n-1 for an open one, n for a closed one (last to first).
int EdgeCount(const Polyline2& pts, bool closed);

/// Length of a polyline (m), with the closing edge when closed.
double PolylineLength(const Polyline2& pts, bool closed = false);

/// Minimum distance between the edges of two polylines (m). Containment is not considered:
/// a polygon lying wholly inside another is reported at its edge distance.
double PolylineDistance(const Polyline2& a, bool a_closed, const Polyline2& b, bool b_closed);

/// First pair of non-adjacent edges (i, j), i < j, that intersect, if any. Edge i joins
/// point i and point i+1 (mod n when closed). Adjacent edges sharing a vertex are allowed to
/// touch there but not to overlap.
std::optional<std::pair<int, int>> FindSelfIntersection(const Polyline2& pts, bool closed);

/// A polyline widened into a solid outline: a counter-clockwise polygon and, per outline edge
/// (edge i joins point i and i+1 mod n), whether it is an end cap rather than a long side.
struct WidenedOutline {
  Polyline2 polygon;
  std::vector<bool> edge_is_cap;
};

/// Outline of an open polyline widened by half_width (m) on each side with mitred corners:
/// the left side from first to last point, the end cap, the right side back, the start cap.
/// On the outer side of a corner sharper than the mitre limit (mitre longer than
/// kMitreLimit * half_width) the corner is bevelled. Consecutive points must be distinct.
WidenedOutline WidenPolyline(const Polyline2& pts, double half_width);
constexpr double kMitreLimit = 4.0;

/// Points of a circular arc from angle a0 to a1 (rad, a1 > a0 counter-clockwise) with chords
/// of at most max_chord (m); includes both ends.
Polyline2 ArcPoints(const Vec2& centre, double radius, double a0, double a1, double max_chord);

/// Axis-aligned bounds of a point set: {min, max}.
std::pair<Vec2, Vec2> Bounds(const Polyline2& pts);

}  // namespace asip
