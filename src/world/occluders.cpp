// Occluders of a world (see occluders.h).
#include "world/occluders.h"

#include "world/solids.h"

namespace asip {

OcclusionIndex BuildOcclusion(const Scene& scene, WorldKind kind) {
  const Solids solids(scene);
  std::vector<Segment2> segs;
  auto add_ring = [&](const Polyline2& poly) {
    for (size_t i = 0; i < poly.size(); ++i) segs.push_back({poly[i], poly[(i + 1) % poly.size()]});
  };
  add_ring(solids.boundary());
  for (const SolidOutline& o : solids.outlines()) add_ring(o.polygon);
  std::vector<Aabb3> boxes;
  if (kind == WorldKind::kTrue) {
    for (const Box& b : scene.obstacles) boxes.push_back({b.min, b.max});
  }
  return OcclusionIndex(std::move(segs), std::move(boxes));
}

}  // namespace asip
