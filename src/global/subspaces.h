// Sub-spaces for the baseline planners (fc-style, hcpp-style): square tiles of the free raster
// split where walls cut them, small pieces merged; and the hierarchical tour over them.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <vector>

#include "global/travel.h"
#include "world/free_grid.h"

namespace asip {

struct SubspaceOptions {
  double tile_m = 10.0;  ///< target side of the square tiles (stretched to divide the extent), m
  double min_area_m2 = 6.0;  ///< a piece smaller than this joins the neighbour it borders most, m^2
};

/// A labelling of every free cell of a FreeGrid with one sub-space. Each sub-space is
/// 4-connected: a tile's free cells split into their connected pieces, and small pieces are
/// merged into an adjacent one.
struct Subspaces {
  int nx = 0, ny = 0;          ///< raster size, as the FreeGrid
  double resolution_m = 0.1;   ///< raster cell side, m
  Vec2 origin = Vec2::Zero();  ///< world position of the corner of cell (0, 0), m
  std::vector<int32_t> label;  ///< per cell (iy * nx + ix): sub-space, -1 for solid
  std::vector<int64_t> cells;  ///< free cells per sub-space
  std::vector<Vec2> centre;    ///< per sub-space: its free cell nearest the mean, m
  std::vector<int> component;  ///< per sub-space: its FreeGrid component

  int count() const { return static_cast<int>(cells.size()); }
  /// Sub-space of the cell holding p, -1 for solid or outside cells.
  int Of(const Vec2& p) const;
};

/// Cuts the free cells of `grid` into sub-spaces: tiles of about tile_m (the extent divided
/// evenly), each tile's cells split into 4-connected pieces, then pieces below min_area_m2
/// merged, smallest first, into the adjacent piece sharing the most cell edges (a piece with
/// no neighbour stays). Labels are numbered in raster order of their first cell, so the result
/// is deterministic. @throws std::invalid_argument for a non-positive tile_m or negative area.
Subspaces DecomposeFreeSpace(const FreeGrid& grid, const SubspaceOptions& options = {});

nlohmann::ordered_json SubspaceOptionsToJson(const SubspaceOptions& o);

struct SubspaceTourOptions {
  int64_t global_iterations = 2000;        ///< ILS rounds of the order over sub-space centres
  int64_t local_iterations_per_node = 40;  ///< ILS rounds per viewpoint of a sub-space tour
  int64_t local_min_iterations = 200;      ///< floor of a sub-space tour's ILS rounds
  bool exit_toward_next = true;  ///< a sub-space tour ends where the next centre is cheapest
  double time_limit_s = 10.0;    ///< safety budget of each TSP solve (iterations bind first), s
  uint64_t seed = 1;             ///< TSP seed (the tour is deterministic for a seed)
};

nlohmann::ordered_json SubspaceTourOptionsToJson(const SubspaceTourOptions& o);

/// Viewpoints grouped and ordered sub-space by sub-space.
struct SubspaceTour {
  std::vector<int> subspaces;                ///< visited sub-spaces in order
  std::vector<std::vector<int>> viewpoints;  ///< per visited sub-space: viewpoints in order
};

/// Travel lengths (m, TravelGraph::Distance, +inf when unreachable) between 1 + V + K nodes,
/// row-major: the start, the V viewpoints, and the K sub-space centres flown at the start's
/// height: the node layout SequenceBySubspace expects.
std::vector<double> SubspaceTravelMatrix(const TravelGraph& travel, const Vec3& start,
                                         const std::vector<Vec3>& viewpoints,
                                         const Subspaces& subspaces);

/// The order of `subspaces` as an open path from the start: `cost` is a row-major
/// (1 + K)^2 matrix over the start (node 0) and the K centres (node k + 1).
std::vector<int> OrderSubspaces(const std::vector<double>& cost, int n_subspaces,
                                const std::vector<int>& subspaces,
                                const SubspaceTourOptions& options = {});

/// Hierarchical sequencing. `cost` is a dense row-major matrix over 1 + V + K nodes: 0 = the
/// start, 1..V = the viewpoints (viewpoint v is node v + 1, in sub-space subspace_of[v]),
/// V + 1 .. V + K = the centres of the K sub-spaces. First an open path from the start over
/// the centres of the sub-spaces holding viewpoints fixes their order; then each sub-space is
/// toured from the previous one's last viewpoint (the start for the first) by an ATSP whose
/// arcs back to that entry cost the way to the next sub-space's centre (exit_toward_next; 0
/// otherwise and for the last), so the tour is an open path ending toward the next sub-space.
/// A non-empty `order` is kept instead (sub-spaces without viewpoints are skipped).
/// @throws std::invalid_argument for a matrix of the wrong size, a sub-space out of range or
/// an `order` that misses a sub-space holding viewpoints.
SubspaceTour SequenceBySubspace(const std::vector<double>& cost,
                                const std::vector<int>& subspace_of, int n_subspaces,
                                const SubspaceTourOptions& options = {},
                                const std::vector<int>& order = {});

}  // namespace asip
