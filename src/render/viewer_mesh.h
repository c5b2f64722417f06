// The 3D viewer's coverage surfaces: the target cells merged into few vertical rectangles per
// face, either cell by cell (seen / unseen) or column by column (the share of cells seen).
#pragma once

#include <vector>

#include "eval/evaluate.h"

namespace asip {

/// How a rectangle of target surface is coloured (figure_colours in figure_layout.h).
enum class QuadState : int {
  kUnseen = 0,     ///< no cell seen
  kUnderHalf = 1,  ///< a column with some but under half of its cells seen
  kOverHalf = 2,   ///< a column with at least half but not all of its cells seen
  kSeen = 3,       ///< every cell seen
  kTarget = 4,     ///< a target face drawn without coverage (scene alone)
};

/// A vertical rectangle above the segment a -> b of the floor plan, from z0 to z1, facing the
/// right of a -> b (the target face's normal is (b - a) turned by -90 degrees).
struct WallQuad {
  Vec2 a = Vec2::Zero();  ///< m
  Vec2 b = Vec2::Zero();  ///< m
  double z0 = 0.0;        ///< m
  double z1 = 0.0;        ///< m
  QuadState state = QuadState::kUnseen;
  int band = -1;  ///< the GsdBand of GsdQuads' rectangles; -1 for the others
};

struct WallQuadOptions {
  double offset_m = 0.02;     ///< rectangles drawn this far in front of their face, m
  bool targets_only = false;  ///< every cell kTarget (no coverage to show)
};

/// Cell by cell: each column's vertical runs of equal seen state (kSeen / kUnseen), and a run
/// merged with the same run (rows and state) of the next column when the two columns touch on
/// the same face. Together the rectangles cover every target cell exactly once.
std::vector<WallQuad> CellQuads(const CoverageMap& map, const WallQuadOptions& options = {});

/// Column by column: the whole height of each column in the state of the share of its cells
/// seen (as the top-view figure colours it), touching columns of one face in one state merged.
std::vector<WallQuad> ColumnQuads(const CoverageMap& map, const WallQuadOptions& options = {});

/// Cell by cell as CellQuads, in runs of equal GSD band (eval/view_quality.h) against
/// reference_mm instead of seen state; `state` is kSeen, or kUnseen for the unseen band.
std::vector<WallQuad> GsdQuads(const CoverageMap& map, double reference_mm,
                               const WallQuadOptions& options = {});

/// The state of a column whose cells are seen in the share f in [0, 1] (as SeenColour).
QuadState StateOfShare(double f);

}  // namespace asip
