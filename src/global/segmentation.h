// MapSegmentation of the paper's Algorithm 1: region growing over the target surface's cell
// columns by surface normal and curvature, giving segments of near-constant normal.
#pragma once

#include <vector>

#include "world/target_surface.h"

namespace asip {

struct SegmentationOptions {
  /// Largest angle between two normals of one segment (degrees): a column joins a region when
  /// its normal is within half of it of the seed's, so every normal stays within it of the
  /// segment's mean.
  double smoothness_deg = 30.0;
  /// Columns whose curvature (largest turn of the normal to a neighbouring column, per metre)
  /// exceeds this are borders: they join a region but do not grow it (1/m).
  double curvature_max_per_m = 5.0;
  /// Columns are neighbours when their centres are closer than this times cell_size.
  double neighbour_factor = 1.2;
};

/// A run of target columns with near-constant normal, ordered along its principal direction.
struct SurfaceSegment {
  int id = 0;
  int wall = -1;                   ///< Scene wall of its faces, -1 for the boundary
  std::vector<int> columns;        ///< TargetSurface column indices, in order along `dir`
  Vec2 normal = Vec2::Zero();      ///< mean unit normal (pointing into free space)
  Vec2 dir = Vec2::Zero();         ///< unit direction along the surface, normal on its left
  Vec2 a = Vec2::Zero();           ///< first end on the surface, m
  Vec2 b = Vec2::Zero();           ///< last end on the surface, m
  double length_m = 0.0;           ///< summed width of its columns, m
  double max_deviation_rad = 0.0;  ///< largest angle between a column normal and `normal`
};

/// Region growing (seeds in order of increasing curvature, then index, so deterministic).
std::vector<SurfaceSegment> SegmentSurface(const TargetSurface& surface,
                                           const SegmentationOptions& options = {});

}  // namespace asip
