// Collision-free travel in the reference map for the global planners: straight where a UAV of
// the given radius fits, otherwise the shortest path around walls through a visibility graph
// of inflated wall corners. Distances feed the TSP; paths become the plan's polyline.
#pragma once

#include <memory>
#include <vector>

#include "world/free_grid.h"
#include "world/scene.h"

namespace asip {

struct TravelOptions {
  double uav_radius_m = 0.3;    ///< body radius kept clear of every wall, m
  double margin_m = 0.1;        ///< extra clearance of corner nodes beyond the radius, m
  double grid_m = 0.1;          ///< resolution of the clearance raster, m
  double merge_nodes_m = 0.25;  ///< corner nodes closer than this are merged, m
};

/// Travel lengths and paths between points of the free space of one scene's reference map.
/// Points given to it should be free (FreeGrid at the UAV radius); others are reported as
/// unreachable (infinite distance, empty path). Where no route through the corners exists
/// (corner nodes squeezed out of a narrow passage), the grid's A* path is used.
class TravelGraph {
 public:
  TravelGraph(const Scene& scene, const TravelOptions& options = {});

  /// True when the straight segment keeps the UAV radius from every wall.
  bool Visible(const Vec2& a, const Vec2& b) const;
  bool IsFree(const Vec2& p) const { return grid_.IsFree(p); }

  /// Horizontal shortest-path length a -> b (m), +inf when unreachable.
  double Distance2(const Vec2& a, const Vec2& b) const;
  /// 3D travel length: the horizontal path flown while climbing linearly, sqrt(L^2 + dz^2).
  double Distance(const Vec3& a, const Vec3& b) const;
  /// The path a -> b as a polyline (both ends included, z interpolated by horizontal length);
  /// empty when unreachable.
  std::vector<Vec3> Path(const Vec3& a, const Vec3& b) const;

  /// Dense matrix of Distance() between all pairs of pts, row-major (n * n), computed in
  /// O(n^2 + n k m) with k visible corners per point and m corners.
  std::vector<double> DistanceMatrix(const std::vector<Vec3>& pts) const;

  const FreeGrid& grid() const { return grid_; }
  int num_nodes() const { return static_cast<int>(nodes_.size()); }
  const std::vector<Vec2>& nodes() const { return nodes_; }

 private:
  /// Distances from a to every corner node through at most one visible corner first.
  std::vector<double> NodeDistancesFrom(const Vec2& a, std::vector<int>* first_hop) const;
  std::vector<int> VisibleNodes(const Vec2& a) const;
  /// Grid (octile) shortest-path length, the fallback when no corner route exists.
  double GridDistance(const Vec2& a, const Vec2& b) const;
  /// Distance to b read from a GridField.
  double FieldDistance(const std::vector<double>& field, const Vec2& b) const;
  /// Dijkstra distances (8-connected, no corner cutting) from `from` to every grid cell.
  std::vector<double> GridField(const Vec2& from) const;

  TravelOptions options_;
  FreeGrid grid_;
  std::vector<Vec2> nodes_;
  std::vector<double> apsp_;  // m * m shortest corner-to-corner lengths
  std::vector<int> next_;     // m * m first hop for path reconstruction, -1 if none
};

}  // namespace asip
