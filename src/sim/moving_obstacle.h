// A person walking through the true world: a box of faults.person_size_m on the floor, back and
// forth along faults.person_path at person_speed_m_s. The range sensors see it, the true
// clearance counts it; it waits while the true UAV is within person_yield_m of it.
#pragma once

#include <limits>
#include <vector>

#include "geometry/occlusion_index.h"
#include "sensing/lidar.h"
#include "sim/faults.h"

namespace asip {

class MovingObstacle {
 public:
  /// Starts at the path's first point; inactive without a speed or a path of two points.
  explicit MovingObstacle(const FaultOptions& f);

  bool active() const { return active_; }
  /// Walks dt along the path (or waits: the true UAV at `uav` is within the yield distance).
  void Step(double dt, const Vec3& uav);
  /// The box now.
  Aabb3 box() const;
  /// Distance from p to the box (negative inside) [m]; infinity when inactive.
  double Clearance(const Vec3& p) const;
  /// Shortens the rays of `scan` that enter the box to returns on it.
  void Occlude(Scan* scan) const;
  const Vec2& position() const { return at_; }  ///< the box's floor centre [m]
  double walked_m() const { return walked_; }   ///< distance walked so far [m]

 private:
  // The floor point at arc length s of the back-and-forth walk.
  Vec2 PointAt(double s) const;

  const FaultOptions& f_;
  bool active_ = false;
  std::vector<double> arc_;  // cumulative arc length per path point [m]
  double walked_ = 0.0;
  Vec2 at_ = Vec2::Zero();
};

}  // namespace asip
