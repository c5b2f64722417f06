// Drawing geometry to scene walls: end points joined within a tolerance into chains and
// loops, the outermost loop as the boundary, inner loops as footprints, open chains as walls.
#pragma once

#include <string>
#include <vector>

#include "world/scene.h"

namespace asip {

/// One drawn polyline in metres; `line` is where it starts in the source (0: unknown).
struct DrawnPiece {
  Polyline2 points;
  bool closed = false;
  int line = 0;
};

/// Points of the arc from p to q with bulge b (tan of a quarter of the included angle,
/// positive counter-clockwise), excluding p and including q; chords at most max_chord_m and
/// at most 22.5 degrees.
Polyline2 BulgeArc(const Vec2& p, const Vec2& q, double bulge, double max_chord_m);

/// Points of a circular arc from a0 to a1 (rad, counter-clockwise, a1 > a0), both ends
/// included, with chords of at most max_chord_m and at most 22.5 degrees.
Polyline2 SampleArc(const Vec2& centre, double radius, double a0, double a1, double max_chord_m);

/// Open pieces whose end points lie within tol_m of each other are joined (end points snapped
/// together); a chain that comes back to its start becomes closed. Chains split at junctions
/// of three or more pieces.
std::vector<DrawnPiece> JoinPieces(const std::vector<DrawnPiece>& pieces, double tol_m);

struct ChainSceneOptions {
  double wall_height = 3.0;     ///< m
  double wall_thickness = 0.2;  ///< m, for open chains
  double snap_m = 0.01;         ///< m, wall ends this close outside the boundary move inside
  SceneLimits limits;           ///< a drawing or boundary beyond them is refused up front
};

/// What became of the joined pieces.
struct ChainSceneReport {
  int footprints = 0, open_walls = 0;
  int outside = 0;        ///< pieces not inside the boundary, dropped
  int self_crossing = 0;  ///< closed loops that cross themselves, dropped
};

/// The scene of joined pieces: the largest simple closed loop is the boundary, the other
/// closed loops inside it closed footprints, open chains inside it open walls; coordinates
/// rounded to 1 mm. Throws std::runtime_error "no closed outline to use as the boundary ..."
/// when there is no simple closed loop, and when the drawing has more points than
/// limits.max_points or the boundary a larger extent than limits.max_extent_m.
Scene SceneFromChains(const std::vector<DrawnPiece>& joined, const ChainSceneOptions& options,
                      ChainSceneReport* report);

}  // namespace asip
