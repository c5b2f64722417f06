// A 2D occupancy raster of the reference map (optionally with the hidden boxes): free / solid
// cells, connected free regions, line of sight and shortest grid paths around walls.
#pragma once

#include <cstdint>
#include <vector>

#include "geometry/types.h"
#include "world/scene.h"

namespace asip {

struct FreeGridOptions {
  double resolution_m = 0.1;       ///< cell side, m
  double inflation_m = 0.0;        ///< extra clearance every free cell keeps from solids, m
  bool include_obstacles = false;  ///< also rasterize Scene::obstacles (the true world)
  int64_t max_cells = 25'000'000;  ///< refuse larger grids instead of exhausting memory
};

enum class CellState : uint8_t { kFree, kSolid };

/// Integer cell coordinates: column ix along x, row iy along y.
struct Cell {
  int ix = 0;
  int iy = 0;
  bool operator==(const Cell&) const = default;
};

/// The raster covers the boundary's bounding box; cell (ix, iy) is the square
/// [origin + ix * res, origin + (ix + 1) * res) x [...] along y. A cell is free only when every
/// point of it is inside the boundary, outside every wall outline (and box), and at least
/// inflation_m from all of them: a cell is solid when its centre is in solid space or within
/// inflation_m + res * sqrt(2) / 2 of a solid edge. Free space is therefore under-estimated by
/// up to one cell, never over-estimated.
///
/// Connectivity: regions are 4-connected; paths move to the 8 neighbours but never cut a
/// corner (a diagonal step needs both side cells free), so two points have a path exactly
/// when they are in the same region.
class FreeGrid {
 public:
  /// Throws std::invalid_argument for a non-positive resolution, a negative inflation or a
  /// grid of more than max_cells cells.
  explicit FreeGrid(const Scene& scene, const FreeGridOptions& opts = {});

  const FreeGridOptions& options() const { return opts_; }
  double resolution() const { return opts_.resolution_m; }
  int nx() const { return nx_; }
  int ny() const { return ny_; }
  /// World position of the corner of cell (0, 0), m.
  const Vec2& origin() const { return origin_; }

  bool InGrid(const Cell& c) const { return c.ix >= 0 && c.iy >= 0 && c.ix < nx_ && c.iy < ny_; }
  /// The cell holding p (possibly outside the grid).
  Cell CellOf(const Vec2& p) const;
  /// Centre of a cell, m.
  Vec2 CentreOf(const Cell& c) const;
  /// kSolid for cells outside the grid.
  CellState State(const Cell& c) const;
  bool IsFree(const Cell& c) const { return State(c) == CellState::kFree; }
  /// True when the cell holding p is free.
  bool IsFree(const Vec2& p) const { return IsFree(CellOf(p)); }

  /// Number of connected free regions.
  int num_components() const { return num_components_; }
  /// Region of a cell (0 .. num_components() - 1), or -1 for solid or outside cells.
  int ComponentOf(const Cell& c) const;
  int ComponentOf(const Vec2& p) const { return ComponentOf(CellOf(p)); }
  /// Free cells in a region.
  int64_t ComponentSize(int component) const { return component_size_.at(component); }
  /// Free cells in the grid.
  int64_t num_free() const { return num_free_; }

  /// True when every cell the segment [a, b] touches is free (both cells at an exact corner
  /// crossing), so that the segment keeps inflation_m from every solid.
  bool LineOfSight(const Vec2& a, const Vec2& b) const;

  /// Shortest 8-connected grid path (A* with octile costs, no corner cutting) from `from` to
  /// `to`, shortened by line-of-sight string pulling: a polyline starting at `from` and ending
  /// at `to` (m) whose segments all pass LineOfSight. Empty when either end is not free or
  /// they lie in different regions.
  Polyline2 ShortestPath(const Vec2& from, const Vec2& to) const;

 private:
  int64_t Index(const Cell& c) const { return static_cast<int64_t>(c.iy) * nx_ + c.ix; }
  void FillPolygon(const Polyline2& poly, CellState inside);
  void StampEdges(const Polyline2& poly, double radius);
  void LabelComponents();

  FreeGridOptions opts_;
  Vec2 origin_ = Vec2::Zero();
  int nx_ = 0, ny_ = 0;
  std::vector<CellState> cells_;
  std::vector<int32_t> component_;  // per cell, -1 for solid
  std::vector<int64_t> component_size_;
  int num_components_ = 0;
  int64_t num_free_ = 0;
};

}  // namespace asip
