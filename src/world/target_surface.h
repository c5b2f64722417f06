// The inspection targets of a reference map (SPEC section 4): the target faces and their
// square cells of cell_size from z = 0 to wall_height, minus cells centred inside solids.
#pragma once

#include <vector>

#include "world/scene.h"

namespace asip {

/// A vertical target face: the segment a -> b extruded to wall height, seen from the side
/// its unit normal points to.
struct Face {
  Vec2 a = Vec2::Zero();
  Vec2 b = Vec2::Zero();
  Vec2 normal = Vec2::Zero();  ///< unit, horizontal, pointing into free space
  int wall = -1;               ///< index into Scene::walls, -1 for the boundary
  int edge = 0;                ///< edge index within its outline
};

/// A vertical strip of cells on one face: all cells of a column share x, y and normal.
struct CellColumn {
  Vec2 xy = Vec2::Zero();  ///< centre on the face, m
  double width = 0.0;      ///< m (cell_size except for a face's last column)
  int face = 0;            ///< index into TargetSurface::faces
};

/// Target cells indexed as column * rows() + row.
struct TargetSurface {
  double cell_size = 0.1;  ///< m
  double wall_height = 3.0;
  std::vector<Face> faces;
  std::vector<CellColumn> columns;  ///< target columns only (excluded ones removed)
  std::vector<double> row_z;        ///< centre height of each row, m
  std::vector<double> row_h;        ///< height of each row, m

  int rows() const { return static_cast<int>(row_z.size()); }
  size_t cell_count() const { return columns.size() * row_z.size(); }
  int ColumnOf(size_t cell) const { return static_cast<int>(cell / row_z.size()); }
  int RowOf(size_t cell) const { return static_cast<int>(cell % row_z.size()); }
  double CellArea(size_t cell) const { return columns[ColumnOf(cell)].width * row_h[RowOf(cell)]; }
  Vec3 CellCentre(size_t cell) const {
    const Vec2& xy = columns[ColumnOf(cell)].xy;
    return {xy.x(), xy.y(), row_z[RowOf(cell)]};
  }
  const Vec2& CellNormal(size_t cell) const { return faces[columns[ColumnOf(cell)].face].normal; }
  /// Total target area, m^2.
  double TotalArea() const;
  /// Area of the cells whose flag is non-zero, m^2.
  double FlaggedArea(const std::vector<uint8_t>& flags) const;
};

class Solids;

/// The target faces of the solids, in the order of TargetSurface::faces: the boundary's edges,
/// then each outline's non-cap edges of non-zero length.
std::vector<Face> TargetFaces(const Solids& solids);

/// Builds the target faces (inner faces of the boundary, long sides of open walls, outer
/// faces of closed footprints) and cuts them into cells of cell_size (m).
TargetSurface BuildTargetSurface(const Scene& scene, double cell_size);

}  // namespace asip
