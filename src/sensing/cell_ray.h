// Whether a target cell is in the clear from a point, on a voxel map: the test that the
// view-angle planner (what the live map hides) and coverage repair (what was seen, what a
// replacement will see) both make.
#pragma once

#include <cstdint>

#include "sensing/voxel_map.h"
#include "world/target_surface.h"

namespace asip {

/// The ray from p toward the cell's centre crosses no occupied voxel of `map` (unknown voxels
/// count as `unknown` says). The ray stops margin_m / cos(incidence) in front of the face
/// (at most half way; the cosine at least 0.2), so that the face's own wall voxels do not
/// block it. A point at the cell's centre sees it.
bool CellRayFree(const VoxelMap& map, const TargetSurface& surface, const Vec3& p, uint32_t cell,
                 double margin_m, UnknownAs unknown);

}  // namespace asip
