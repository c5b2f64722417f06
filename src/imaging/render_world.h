// The true world as the frame renderer sees it: every solid edge (target faces with their
// index, end caps), the hidden boxes, floor and ceiling, and the cracks of each target face in
// the face's own frame. Rays are cast in two stages: the horizontal part against the edges and
// box footprints (shared by a whole image column when the camera is level), then the vertical
// part per pixel.
#pragma once

#include <cstdint>
#include <vector>

#include "world/scene.h"
#include "world/target_surface.h"

namespace asip {

/// Surface ids of a rendered frame (the per-pixel surface image): target face f is f + 1.
inline constexpr uint16_t kSurfaceNone = 0;
inline constexpr uint16_t kSurfaceOtherWall = 65531;  ///< a wall's end cap (not a target)
inline constexpr uint16_t kSurfaceObstacle = 65532;
inline constexpr uint16_t kSurfaceFloor = 65534;
inline constexpr uint16_t kSurfaceCeiling = 65535;
/// Target face index of a surface id, or -1.
inline int FaceOfSurface(uint16_t id) {
  return id >= 1 && id < kSurfaceOtherWall ? static_cast<int>(id) - 1 : -1;
}

/// One crack segment on a face, in face coordinates (s along the face, z), m.
struct CrackSegment {
  Vec2 a, b;
  double half_width = 0.0;  ///< m
  Vec2 lo, hi;              ///< bounding box, m
};

/// The crack segments of one face bucketed on a grid of its face coordinates: each cell lists
/// the segments whose bounding box, grown by the grid's reach, overlaps it. A pixel looks up
/// its cell instead of testing every segment of the face.
struct CrackGrid {
  static constexpr double kCellM = 0.1;    ///< cell side, m
  static constexpr double kReachM = 0.05;  ///< a segment is listed this far around its box, m
  Vec2 origin = Vec2::Zero();
  int nx = 0, ny = 0;
  std::vector<std::vector<int>> cells;  // row-major, indices into the face's segments
  /// Segments listed for face point p; nullptr when p is outside the grid (no segment near).
  const std::vector<int>* Near(const Vec2& p) const;
};

/// One edge of the solids, extruded to wall height.
struct RenderEdge {
  Vec2 a, b;
  Vec2 normal;    ///< unit, into free space
  int face = -1;  ///< index into faces(), -1 for an end cap
};

/// The horizontal part of a ray o + t d: the nearest edge crossing and the box footprints
/// crossed before it, t in units of the (unnormalised) direction d.
struct ColumnHits {
  double t_wall = 1e30;
  int edge = -1;
  struct BoxSpan {
    double t_in, t_out;
    int box;
    Vec2 normal;  ///< of the side the footprint is entered through
  };
  std::vector<BoxSpan> boxes;
};

/// What a full 3D ray met first.
struct SurfaceHit {
  double t = 0.0;  ///< along the unnormalised direction
  uint16_t surface = kSurfaceNone;
  Vec3 normal = Vec3::Zero();  ///< unit, toward the camera's side
  int edge = -1;               ///< walls: index into edges()
};

class RenderWorld {
 public:
  explicit RenderWorld(const Scene& scene);

  const std::vector<Face>& faces() const { return faces_; }
  const std::vector<RenderEdge>& edges() const { return edges_; }
  const std::vector<Box>& boxes() const { return boxes_; }
  double wall_height() const { return wall_height_; }
  /// Crack segments of target face f.
  const std::vector<CrackSegment>& cracks(int f) const { return cracks_[f]; }
  /// The grid of target face f's crack segments.
  const CrackGrid& crack_grid(int f) const { return crack_grids_[f]; }

  /// Horizontal stage from origin o (x, y) along d (x, y), both in the world frame.
  void CastColumn(const Vec2& o, const Vec2& d, ColumnHits* out) const;
  /// Vertical stage: the first surface of o + t (d_xy, dz) given the column's hits.
  SurfaceHit Resolve(const ColumnHits& col, double oz, double dz) const;

 private:
  std::vector<Face> faces_;
  std::vector<RenderEdge> edges_;
  std::vector<Box> boxes_;
  double wall_height_ = 3.0;
  std::vector<std::vector<CrackSegment>> cracks_;  // per face
  std::vector<CrackGrid> crack_grids_;             // per face
};

}  // namespace asip
