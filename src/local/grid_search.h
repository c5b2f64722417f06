// A* over a 3D lattice queried through an occupancy callback (the live map), shortened by
// line-of-sight pruning: the collision-free initial path of the static planner.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "geometry/types.h"

namespace asip {

struct GridSearchOptions {
  double resolution = 0.2;           ///< lattice spacing [m]
  double bounds_margin = 3.0;        ///< search box = bounding box of start and goal + this [m]
  double z_min = 0.3;                ///< lowest lattice height [m] (floor clearance)
  double z_max = 1e9;                ///< highest lattice height [m]
  int64_t max_expansions = 400'000;  ///< node expansions before giving up
  int64_t max_lattice_nodes = 8'000'000;  ///< a larger search box gets a coarser lattice
  double snap_radius = 0.6;  ///< an occupied start / goal moves to a free node this near [m]
  double line_step = 0.05;   ///< sampling step of line-of-sight checks [m]
  bool shorten = true;       ///< prune nodes that have line of sight past them
};

enum class GridSearchStatus {
  kFound,         ///< path from start to goal
  kStartBlocked,  ///< no free lattice node within snap_radius of the start
  kGoalBlocked,   ///< no free lattice node within snap_radius of the goal
  kNoPath,        ///< the free nodes of the search box do not connect them
  kLimit,         ///< max_expansions reached
};
std::string ToString(GridSearchStatus status);

struct GridSearchResult {
  GridSearchStatus status = GridSearchStatus::kNoPath;
  /// Polyline from start to goal [m] (start and goal themselves as the ends) when found.
  std::vector<Vec3> path;
  int64_t expansions = 0;
};

/// `occupied(p)` says whether a UAV centred at p would collide (the caller inflates by its
/// radius). 26-connected A* with Euclidean costs and heuristic. The segments from start and
/// goal to their lattice nodes and the pruned shortcuts are checked with `occupied` every
/// line_step. @throws std::invalid_argument for a non-positive resolution or line step.
GridSearchResult GridSearch(const Vec3& start, const Vec3& goal,
                            const std::function<bool(const Vec3&)>& occupied,
                            const GridSearchOptions& options = {});

/// True when `occupied` is false at every sample (every `step` m) of the segment [a, b].
bool LineFree(const Vec3& a, const Vec3& b, const std::function<bool(const Vec3&)>& occupied,
              double step);

}  // namespace asip
