// Building blocks of the benchmark-scene generator: a portable random stream, the six
// structural component kinds of SPEC section 5 and their shape builders in a local frame.
#pragma once

#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "geometry/types.h"

namespace asip {

/// A random stream whose output is the same on every platform: std::mt19937_64's sequence is
/// fixed by the standard, and the conversions below are written out (the standard library's
/// distributions and std::shuffle are implementation-defined).
class Rng {
 public:
  explicit Rng(uint64_t seed) : engine_(seed) {}

  uint64_t Next() { return engine_(); }
  /// Uniform in [0, 1) with 53 random bits.
  double Uniform01() { return static_cast<double>(Next() >> 11) * 0x1.0p-53; }
  /// Uniform in [lo, hi).
  double Uniform(double lo, double hi) { return lo + (hi - lo) * Uniform01(); }
  /// Uniform integer in [0, n), n > 0.
  int UniformInt(int n);
  /// Fisher-Yates shuffle driven by this stream.
  template <typename T>
  void Shuffle(std::vector<T>& v) {
    for (int i = static_cast<int>(v.size()) - 1; i > 0; --i) std::swap(v[i], v[UniformInt(i + 1)]);
  }

 private:
  std::mt19937_64 engine_;
};

/// A seed for an independent stream `stream` derived from `seed` (SplitMix64 finaliser).
uint64_t DeriveSeed(uint64_t seed, uint64_t stream);

/// Rounds to the nearest millimetre so that generated files print cleanly.
inline double RoundMm(double x) { return std::round(x * 1000.0) / 1000.0 + 0.0; }  // no -0
Polyline2 RoundMm(const Polyline2& pts);

/// The six structural components of SPEC section 5.
enum class ComponentKind { kLine, kL, kT, kCross, kArc, kCircle };

/// The label stored in Wall::kind: "line", "L", "T", "cross", "arc", "circle".
std::string KindName(ComponentKind kind);

/// A closed interval [min, max].
struct SizeRange {
  double min = 0.0;
  double max = 0.0;
};

/// Size ranges of the components (defaults fit 15 components into a 30 m x 30 m room with
/// 1.5 m passages). Every size is drawn uniformly from its range.
struct ComponentSizes {
  SizeRange line_length_m{2.0, 8.0};    ///< straight wall length, m
  SizeRange l_arm_m{2.0, 6.0};          ///< each arm of an L (right angle), m
  SizeRange t_bar_m{3.0, 8.0};          ///< the bar of a T, m
  SizeRange t_stem_m{1.5, 4.0};         ///< the stem of a T, from the bar's centreline, m
  double t_stem_offset = 0.25;          ///< stem position: centre +- this fraction of the bar
  SizeRange cross_bar_m{2.5, 7.0};      ///< each of the two bars of a cross, m
  SizeRange arc_radius_m{1.5, 4.0};     ///< radius of an arc wall's centreline, m
  SizeRange arc_span_deg{60.0, 180.0};  ///< angle an arc wall subtends, deg
  SizeRange circle_radius_m{0.3, 1.2};  ///< radius of a round column, m
};

/// The drawn shape of one component before placement.
struct ComponentShape {
  ComponentKind kind = ComponentKind::kLine;
  Polyline2 points;     ///< centreline (open) or footprint outline (closed, CCW), m
  bool closed = false;  ///< T, cross and circle are closed footprints
};

// Shape builders in a local frame. Open shapes return a centreline, closed ones a
// counter-clockwise outline; `half_width` is half the wall thickness (m).

/// A straight wall of the given length along +x, centred on the origin.
Polyline2 LineCentreline(double length);
/// An L: arm a along +x and arm b along +y from the corner at the origin (3 points).
Polyline2 LCentreline(double a, double b);
/// Outline of a T: a bar along x from -left to +right and a stem down to y = -stem, all of
/// width 2 * half_width, the stem at x = 0 (8 vertices, CCW).
Polyline2 TOutline(double left, double right, double stem, double half_width);
/// Outline of a cross: arms from the origin to +east, +north, -west, -south (12 vertices).
Polyline2 CrossOutline(double east, double north, double west, double south, double half_width);
/// Centreline of an arc of `radius` about the origin, symmetric about +x, chords <= max_chord.
Polyline2 ArcCentreline(double radius, double span, double max_chord);
/// Outline of a round column, chords <= max_chord (the closing point is not repeated).
Polyline2 CircleOutline(double radius, double max_chord);

/// Rotates pts by `angle` (rad) about the origin and then translates them by `offset`.
Polyline2 Transform(const Polyline2& pts, double angle, const Vec2& offset);

/// Draws a component of `kind` with random sizes (shape only: centred on its bounding box,
/// not yet rotated or placed).
ComponentShape DrawShape(ComponentKind kind, const ComponentSizes& sizes, double thickness,
                         double max_chord, Rng& rng);

/// The solid outline a component occupies, as Solids builds it: the outline itself for a
/// closed footprint, the centreline widened by thickness / 2 (mitred corners) for an open wall.
Polyline2 SolidOutlineOf(const Polyline2& points, bool closed, double thickness);

}  // namespace asip
