// Import of DXF floor plans (ASCII, read with dxflib) as asip scenes: LINE, LWPOLYLINE,
// POLYLINE, ARC and CIRCLE in model space, in the drawing's $INSUNITS or the given units.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "world/scene.h"

namespace asip {

struct DxfImportOptions {
  std::vector<std::string>
      layers;                      ///< only entities on these layers (case-insensitive); empty: all
  std::string units;               ///< m | mm | cm | in | ft, overrides $INSUNITS; empty: the
                                   ///< drawing's $INSUNITS, metres when it has none
  double join_tolerance_m = 0.01;  ///< m, end points closer than this are joined
  double arc_chord_m = 0.25;       ///< m, longest chord of arcs, circles and bulges (SPEC 3)
  double wall_height = 3.0;        ///< m
  double wall_thickness = 0.2;     ///< m, thickness given to open chains
  std::optional<Vec3> start;       ///< m, take-off position (none: the scene default)
};

/// What the import read and made of it.
struct DxfImportReport {
  double unit_m = 1.0;      ///< metres per drawing unit used
  std::string unit_source;  ///< "units U" (the option), "$INSUNITS N" or "default (metres)"
  int entities = 0;         ///< drawable entities read (on the chosen layers)
  int skipped = 0;          ///< entities not drawable (bad radius, too few points, ...)
  int ignored = 0;          ///< entities of other types, in blocks, or on other layers
  int footprints = 0, open_walls = 0;
  int outside = 0;            ///< pieces outside the boundary, dropped
  int self_crossing = 0;      ///< closed outlines crossing themselves, dropped
  std::string first_problem;  ///< first skipped entity, "line L: what"
};

/// Metres per unit for m, mm, cm, in, ft (also km, yd, dm); throws InputError otherwise.
double UnitToMetres(const std::string& unit);

/// Reads a DXF file into a validated scene. Throws InputError "FILE: PLACE: what is wrong",
/// e.g. "x.dxf: binary DXF is not supported" or "x.dxf: no closed outline to use as the
/// boundary (3 open chains)".
Scene ImportDxf(const std::string& path, const DxfImportOptions& options = {},
                DxfImportReport* report = nullptr);

}  // namespace asip
