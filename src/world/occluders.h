// The occluders of a world for line-of-sight queries: the reference map alone (what a plan is
// scored against) or the true world, reference map plus hidden obstacles (what a run meets).
#pragma once

#include "geometry/occlusion_index.h"
#include "world/scene.h"

namespace asip {

enum class WorldKind {
  kReference,  ///< boundary and walls only
  kTrue,       ///< boundary, walls and the scene's obstacles
};

/// Every edge of the boundary and of each wall outline (end caps included) as a full-height
/// occluder, and for kTrue the obstacles as boxes.
OcclusionIndex BuildOcclusion(const Scene& scene, WorldKind kind);

}  // namespace asip
