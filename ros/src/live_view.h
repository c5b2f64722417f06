// What the onboard node shows of a mission in flight: the coverage of the camera samples so
// far (added incrementally), and RViz markers of it, of the plan's viewpoints with their
// frustums, and of the live map's occupied voxels.
#pragma once

#include <visualization_msgs/MarkerArray.h>

#include <set>
#include <string>
#include <vector>

#include "eval/evaluate.h"
#include "world/plan.h"
#include "world/scene.h"

namespace asip::ros1 {

/// Coverage (docs/spec.md section 4, in the reference map) of the camera poses added so far:
/// each batch's seen cells are added to those before.
class CoverageSoFar {
 public:
  CoverageSoFar(const Scene& reference, const EvalOptions& options);
  void Add(const std::vector<CameraPose>& poses);
  double coverage() const;
  const TargetSurface& surface() const { return surface_; }
  const std::vector<uint8_t>& seen() const { return seen_; }

 private:
  const Scene& reference_;
  EvalOptions options_;
  TargetSurface surface_;
  std::vector<uint8_t> seen_;
};

/// An occupied voxel of the live map, for the markers.
struct VoxelMark {
  Vec3 centre;
  bool unexplained = false;  ///< not explained by the reference map (an obstacle it lacks)
};

/// The markers (namespaces "coverage", "viewpoints", "frustums", "voxels"): target cells green
/// where seen and red where not; viewpoints grey ahead, green visited, orange skipped, with
/// their camera frustums 0.5 m deep; voxels of `voxel_size` grey, unexplained ones orange.
visualization_msgs::MarkerArray LiveMarkers(const CoverageSoFar& coverage, const Plan& plan,
                                            const CameraModel& camera, const std::set<int>& visited,
                                            const std::set<int>& skipped,
                                            const std::vector<VoxelMark>& voxels, double voxel_size,
                                            const std::string& frame, double stamp_s);

}  // namespace asip::ros1
