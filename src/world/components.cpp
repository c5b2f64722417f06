// Random stream and shape builders of the benchmark-scene generator (see components.h).
#include "world/components.h"

#include <algorithm>

#include "geometry/polygon.h"

namespace asip {

int Rng::UniformInt(int n) {
  // Uniform01() * n is an exact IEEE product, so the result is the same everywhere.
  const int k = static_cast<int>(Uniform01() * n);
  return std::min(k, n - 1);
}

uint64_t DeriveSeed(uint64_t seed, uint64_t stream) {
  uint64_t z = seed + 0x9E3779B97F4A7C15ull * (stream + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

Polyline2 RoundMm(const Polyline2& pts) {
  Polyline2 out;
  out.reserve(pts.size());
  for (const Vec2& p : pts) out.emplace_back(RoundMm(p.x()), RoundMm(p.y()));
  return out;
}

std::string KindName(ComponentKind kind) {
  switch (kind) {
    case ComponentKind::kLine:
      return "line";
    case ComponentKind::kL:
      return "L";
    case ComponentKind::kT:
      return "T";
    case ComponentKind::kCross:
      return "cross";
    case ComponentKind::kArc:
      return "arc";
    case ComponentKind::kCircle:
      return "circle";
  }
  return "unknown";
}

Polyline2 LineCentreline(double length) { return {{-0.5 * length, 0.0}, {0.5 * length, 0.0}}; }

Polyline2 LCentreline(double a, double b) { return {{a, 0.0}, {0.0, 0.0}, {0.0, b}}; }

Polyline2 TOutline(double left, double right, double stem, double half_width) {
  const double h = half_width;
  return {{-left, -h}, {-h, -h},    {-h, -stem}, {h, -stem},
          {h, -h},     {right, -h}, {right, h},  {-left, h}};
}

Polyline2 CrossOutline(double east, double north, double west, double south, double half_width) {
  const double h = half_width;
  return {{east, -h}, {east, h},   {h, h},   {h, north},   {-h, north}, {-h, h},
          {-west, h}, {-west, -h}, {-h, -h}, {-h, -south}, {h, -south}, {h, -h}};
}

Polyline2 ArcCentreline(double radius, double span, double max_chord) {
  return ArcPoints(Vec2::Zero(), radius, -0.5 * span, 0.5 * span, max_chord);
}

Polyline2 CircleOutline(double radius, double max_chord) {
  Polyline2 pts = ArcPoints(Vec2::Zero(), radius, 0.0, 2.0 * kPi, max_chord);
  pts.pop_back();  // the same point as the first
  return pts;
}

Polyline2 Transform(const Polyline2& pts, double angle, const Vec2& offset) {
  const double c = std::cos(angle), s = std::sin(angle);
  Polyline2 out;
  out.reserve(pts.size());
  for (const Vec2& p : pts) {
    out.emplace_back(c * p.x() - s * p.y() + offset.x(), s * p.x() + c * p.y() + offset.y());
  }
  return out;
}

namespace {

double Draw(const SizeRange& r, Rng& rng) { return rng.Uniform(r.min, r.max); }

// Moves pts so that their bounding box is centred on the origin.
Polyline2 CentreOnBounds(const Polyline2& pts) {
  const auto [lo, hi] = Bounds(pts);
  const Vec2 c = 0.5 * (lo + hi);
  Polyline2 out;
  out.reserve(pts.size());
  for (const Vec2& p : pts) out.push_back(p - c);
  return out;
}

}  // namespace

ComponentShape DrawShape(ComponentKind kind, const ComponentSizes& sizes, double thickness,
                         double max_chord, Rng& rng) {
  const double h = 0.5 * thickness;
  ComponentShape shape;
  shape.kind = kind;
  switch (kind) {
    case ComponentKind::kLine:
      shape.points = LineCentreline(Draw(sizes.line_length_m, rng));
      break;
    case ComponentKind::kL: {
      const double a = Draw(sizes.l_arm_m, rng);
      const double b = Draw(sizes.l_arm_m, rng);
      shape.points = LCentreline(a, b);
      break;
    }
    case ComponentKind::kT: {
      const double bar = Draw(sizes.t_bar_m, rng);
      const double stem = Draw(sizes.t_stem_m, rng);
      const double at = bar * rng.Uniform(-sizes.t_stem_offset, sizes.t_stem_offset);
      shape.points = TOutline(0.5 * bar + at, 0.5 * bar - at, stem, h);
      shape.closed = true;
      break;
    }
    case ComponentKind::kCross: {
      const double a = Draw(sizes.cross_bar_m, rng);
      const double b = Draw(sizes.cross_bar_m, rng);
      shape.points = CrossOutline(0.5 * a, 0.5 * b, 0.5 * a, 0.5 * b, h);
      shape.closed = true;
      break;
    }
    case ComponentKind::kArc: {
      const double r = Draw(sizes.arc_radius_m, rng);
      const double span = DegToRad(Draw(sizes.arc_span_deg, rng));
      shape.points = ArcCentreline(r, span, max_chord);
      break;
    }
    case ComponentKind::kCircle:
      shape.points = CircleOutline(Draw(sizes.circle_radius_m, rng), max_chord);
      shape.closed = true;
      break;
  }
  shape.points = CentreOnBounds(shape.points);
  return shape;
}

Polyline2 SolidOutlineOf(const Polyline2& points, bool closed, double thickness) {
  if (closed) {
    Polyline2 out = points;
    if (SignedArea(out) < 0) std::reverse(out.begin(), out.end());
    return out;
  }
  return WidenPolyline(points, 0.5 * thickness).polygon;
}

}  // namespace asip
