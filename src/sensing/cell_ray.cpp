// The ray to a target cell (see cell_ray.h).
#include "sensing/cell_ray.h"

#include <algorithm>

namespace asip {

namespace {

// The incidence's cosine below which the margin stops growing (about 78 degrees).
constexpr double kMinCosine = 0.2;

}  // namespace

bool CellRayFree(const VoxelMap& map, const TargetSurface& surface, const Vec3& p, uint32_t cell,
                 double margin_m, UnknownAs unknown) {
  const Vec3 q = surface.CellCentre(cell);
  const Vec2& n = surface.CellNormal(cell);
  const Vec3 d = q - p;
  const double dist = d.norm();
  if (dist < 1e-9) return true;
  const double cos_inc = -(n.x() * d.x() + n.y() * d.y()) / dist;
  const double back = std::min(0.5 * dist, margin_m / std::max(cos_inc, kMinCosine));
  return map.RayFree(p, q - d * (back / dist), unknown);
}

}  // namespace asip
