// Collision-free travel in the reference map for the global planners: straight where a UAV of
// the given radius fits, otherwise the shortest path around walls through a visibility graph
// of inflated wall corners. Distances feed the TSP; paths become the plan's polyline.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "world/free_grid.h"
#include "world/scene.h"

namespace asip {

struct TravelOptions {
  double margin_m = 0.1;        ///< extra clearance of corner nodes beyond the radius, m
  double grid_m = 0.1;          ///< resolution of the clearance raster, m
  double merge_nodes_m = 0.25;  ///< corner nodes closer than this are merged, m
  /// Scenes larger than this (largest side, m) use bounded, local exact travel: corners are
  /// linked within link_radius_m, routes searched up to route_radius_m, and point pairs
  /// farther apart than pair_radius_m get their straight distance (a lower bound) in
  /// DistanceMatrix. Smaller scenes are exact everywhere.
  double exact_extent_m = 60.0;
  double link_radius_m = 15.0;   ///< corner-to-corner and point-to-corner links, m (large scenes)
  double route_radius_m = 40.0;  ///< longest corner route searched, m (large scenes)
  double pair_radius_m = 25.0;   ///< exact travel only between points this close, m (large scenes)
  int max_grid_fields = 64;      ///< grid Dijkstra fallbacks per matrix; beyond: 1.5 x straight
  /// Corner routes kept in all (24 bytes each). With m corners, each corner's Dijkstra stops
  /// after settling max_routes / m of them (at least 64), its nearest by route length: exact
  /// for scenes of up to sqrt(max_routes) corners (about 2,200; a 16x config-5 scene has
  /// 4,500 within 40 m route radii), bounded in memory and time beyond (2,000 short walls
  /// make 21,000 corners). Pairs left without a corner route fall back to the grid.
  int64_t max_routes = 5'000'000;
  /// Threads computing DistanceMatrix's rows (each at least 64 rows); 0: the machine's
  /// hardware threads, at most 8. The result does not depend on it (not recorded).
  int threads = 0;
};

/// Travel lengths and paths between points of the free space of one scene's reference map.
/// Corner routes come from Dijkstra over the corner visibility graph (bounded for large
/// scenes, see TravelOptions), so building it costs O(m * k log m) for m corners with k links.
/// Points given to it should be free (FreeGrid at the UAV radius); others are reported as
/// unreachable (infinite distance, empty path). Where no route through the corners exists
/// (corner nodes squeezed out of a narrow passage), the grid's A* path is used.
class TravelGraph {
 public:
  /// Travel for a UAV of body radius `uav_radius_m`, kept clear of every wall [m].
  TravelGraph(const Scene& scene, double uav_radius_m, const TravelOptions& options = {});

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
  struct Route {
    int node;     ///< destination corner
    double dist;  ///< shortest corner-graph length, m
    int pred;     ///< previous corner on the route (the source for a direct link)
  };
  /// Horizontal travel lengths among pts for the ordered pairs (i, j) with need[i * n + j],
  /// from i's side; the others +inf (row-major n * n). The rows are computed on several
  /// threads; the result does not depend on their number.
  std::vector<double> HorizontalMatrix(const std::vector<Vec2>& pts,
                                       const std::vector<char>& need) const;
  /// Threads for a matrix of `rows` rows: TravelOptions::threads (0: the hardware's, at most
  /// 8), each with at least 64 rows.
  int MatrixWorkers(int rows) const;
  /// What every row of HorizontalMatrix reads: the points, the pairs needed, whether each
  /// point is free, and the corners each sees.
  struct MatrixRows {
    const std::vector<Vec2>& pts;
    const std::vector<char>& need;
    std::vector<std::vector<int>> vis;
    std::vector<char> free;
  };
  /// Row i of HorizontalMatrix into row[0, n): straight, through the corners, or marked for
  /// the grid's distance; di and touched are the row's corner distances (all +inf on entry
  /// but for the entries listed in *touched).
  void RowDistances(const MatrixRows& rows, int i, std::vector<double>* di,
                    std::vector<int>* touched, double* row) const;
  /// Corners linked to point a (visible, within the link radius).
  std::vector<int> VisibleNodes(const Vec2& a) const;
  /// Distances from a to the corners reachable through its visible ones; first_hop (when
  /// given) gets the corner a starts toward. Touched entries are listed in *touched.
  void NodeDistancesFrom(const Vec2& a, std::vector<double>* d, std::vector<int>* first_hop,
                         std::vector<int>* touched) const;
  /// The corner sequence of the route src -> dst (both included).
  std::vector<int> RouteNodes(int src, int dst) const;
  /// Grid (octile) shortest-path length, the fallback when no corner route exists.
  double GridDistance(const Vec2& a, const Vec2& b) const;
  /// Distance to b read from a GridField.
  double FieldDistance(const std::vector<double>& field, const Vec2& b) const;
  /// Dijkstra distances (8-connected, no corner cutting) from `from` to every grid cell.
  std::vector<double> GridField(const Vec2& from) const;
  std::vector<int> NodesNear(const Vec2& p, double radius) const;

  TravelOptions options_;
  FreeGrid grid_;
  bool bounded_ = false;  // large scene: local exact travel only
  double link_radius_ = 0.0, route_radius_ = 0.0, pair_radius_ = 0.0;
  std::vector<Vec2> nodes_;
  std::vector<std::vector<Route>> routes_;  // per source corner, sorted by destination
  // Corner buckets for radius queries.
  double bucket_m_ = 5.0;
  int bnx_ = 1, bny_ = 1;
  std::vector<std::vector<int>> buckets_;
};

}  // namespace asip
