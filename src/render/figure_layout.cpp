// Top-view figure layout shared by the SVG and PNG backends (see figure_layout.h).
#include "render/figure_layout.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "world/solids.h"

namespace asip {
namespace {

using namespace figure_colours;
constexpr const char* kTargetColour = kTarget;
constexpr const char* kViewpointColour = kViewpoint;
constexpr double kLeft = 70, kTop = 50, kBottom = 60, kLegend = 290;
constexpr double kMapMargin_m = 0.5;     // free margin around the boundary's bounding box, m
constexpr double kFaceMin_px = 2.5;      // narrowest stroke of a target face, px
constexpr double kFaceWidth_m = 0.08;    // stroke of a target face at map scale, m
constexpr double kAxisTicks = 8;         // about this many ticks along the longer axis
constexpr double kSwatch_px = 26;        // width of a legend swatch, px
constexpr double kScaleBarMax_px = 200;  // longest scale bar, px

// A step of 1, 2 or 5 times a power of ten giving about `target` ticks over `span`.
double NiceStep(double span, double target) {
  const double raw = span / target;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    if (m * p >= raw) return m * p;
  }
  return 10.0 * p;
}

// Metres (map frame, y up) to pixels (y down).
class Frame {
 public:
  Frame(const Vec2& lo, const Vec2& hi, double width_px) : lo_(lo), hi_(hi) {
    scale_ = width_px / std::max(hi.x() - lo.x(), 1e-6);
    map_w_ = width_px;
    map_h_ = (hi.y() - lo.y()) * scale_;
  }
  double X(double x) const { return kLeft + (x - lo_.x()) * scale_; }
  double Y(double y) const { return kTop + (hi_.y() - y) * scale_; }
  Vec2 P(const Vec2& p) const { return {X(p.x()), Y(p.y())}; }
  Polyline2 P(const Polyline2& pts) const {
    Polyline2 out;
    out.reserve(pts.size());
    for (const Vec2& p : pts) out.push_back(P(p));
    return out;
  }
  const Vec2& lo() const { return lo_; }
  const Vec2& hi() const { return hi_; }
  double scale() const { return scale_; }
  double map_w() const { return map_w_; }
  double map_h() const { return map_h_; }

 private:
  Vec2 lo_, hi_;
  double scale_ = 1.0, map_w_ = 0, map_h_ = 0;
};

void Segment(FigureCanvas& c, const Vec2& a, const Vec2& b, const Pen& pen) {
  c.Polyline({a, b}, pen);
}

// A line from a to b (px) with a filled arrow head at b.
void Arrow(FigureCanvas& c, const Vec2& a, const Vec2& b, const std::string& colour, double width) {
  Segment(c, a, b, {colour, width, {}});
  const Vec2 d = b - a;
  if (d.norm() < 1e-9) return;
  const Vec2 u = d.normalized(), n = Perp(u);
  const double len = 5.0 * width, half = 2.5 * width;
  c.Polygon({b + 0.2 * len * u, b - 0.8 * len * u + half * n, b - 0.8 * len * u - half * n},
            {colour, 1.0}, {});
}

Polyline2 Rect(double x, double y, double w, double h) {
  return {{x, y}, {x + w, y}, {x + w, y + h}, {x, y + h}};
}

}  // namespace

// Colour ramp for the seen share of a column: red (unseen) -> amber -> green (seen).
std::string SortieColour(size_t k) {
  constexpr size_t n = sizeof(kSorties) / sizeof(kSorties[0]);
  return kSorties[k % n];
}

std::string SeenColour(double f) {
  if (f >= 0.999) return kSeen;
  if (f <= 0.001) return kUnseen;
  return f < 0.5 ? kUnderHalf : kOverHalf;
}

void ParseHexColour(const std::string& hex, double* r, double* g, double* b) {
  *r = *g = *b = 0.0;
  if (hex.size() == 4 && hex[0] == '#') {  // #rgb
    const auto nib = [&](int i) {
      return std::strtol(hex.substr(i, 1).c_str(), nullptr, 16) / 15.0;
    };
    *r = nib(1), *g = nib(2), *b = nib(3);
  } else if (hex.size() == 7 && hex[0] == '#') {
    const auto byte = [&](int i) {
      return std::strtol(hex.substr(i, 2).c_str(), nullptr, 16) / 255.0;
    };
    *r = byte(1), *g = byte(3), *b = byte(5);
  }
}

std::vector<std::string> GsdBandLabels(double reference_mm) {
  const std::vector<double> e = GsdBandEdges(reference_mm);
  return {
      fmt::format("GSD <= {:g} mm/px", e[0]),        fmt::format("{:g} to {:g} mm/px", e[0], e[1]),
      fmt::format("{:g} to {:g} mm/px", e[1], e[2]), fmt::format("{:g} to {:g} mm/px", e[2], e[3]),
      fmt::format("over {:g} mm/px", e[3]),          "unseen"};
}

GsdBand ColumnGsdBand(const std::vector<float>& gsd_mm, size_t column, int rows,
                      double reference_mm) {
  std::vector<float> g(gsd_mm.begin() + static_cast<std::ptrdiff_t>(column * rows),
                       gsd_mm.begin() + static_cast<std::ptrdiff_t>((column + 1) * rows));
  std::sort(g.begin(), g.end());  // infinity (unseen) last
  const size_t k = static_cast<size_t>(std::ceil(0.9 * static_cast<double>(rows)));
  return BandOfGsd(g[std::clamp<size_t>(k, 1, g.size()) - 1], reference_mm);
}

namespace {

// Pen of the planned path: dashed under a flown trajectory, solid alone.
Pen PlanPen(bool flown) {
  return {flown ? kPlannedFlown : kTrajectory, 1.5,
          flown ? std::vector<double>{5, 3} : std::vector<double>{}};
}
Paint ObstacleFill() { return {kObstacle, 0.55}; }
Pen ObstaclePen() { return {kObstacleEdge, 1, {4, 2}}; }

// White page, title, then solid all around (so that structure joined to the boundary reads as
// solid), the free space, then solids.
void DrawMap(const Solids& solids, const Frame& f, double W, double H, const std::string& title,
             FigureCanvas& c) {
  c.Polygon(Rect(0, 0, W, H), {"#ffffff", 1.0}, {});
  c.Text({kLeft, 22}, title.empty() ? "asip: top view" : title, {16, true});
  c.Polygon(Rect(kLeft, kTop, f.map_w(), f.map_h()), {"#dedede", 1.0}, {});
  c.Polygon(f.P(solids.boundary()), {"#f7f7f7", 1.0}, {"#333333", 2, {}});
  for (const SolidOutline& o : solids.outlines()) {
    c.Polygon(f.P(o.polygon), {kWall, 1.0}, {"#333333", 1, {}});
  }
}

// Target faces, coloured per column by the share of its cells seen.
void DrawCoverage(const RenderLayers& layers, const Frame& f, FigureCanvas& c) {
  const double face_px = std::max(kFaceMin_px, kFaceWidth_m * f.scale());
  if (!layers.coverage) return;
  const TargetSurface& ts = layers.coverage->surface;
  const int rows = ts.rows();
  for (size_t k = 0; k < ts.columns.size(); ++k) {
    int n = 0;
    for (int r = 0; r < rows; ++r) n += layers.coverage->seen[k * rows + r] ? 1 : 0;
    const CellColumn& col = ts.columns[k];
    const Face& face = ts.faces[col.face];
    const Vec2 dir = (face.b - face.a).normalized();
    const Vec2 off = face.normal * (0.5 * face_px / f.scale());
    const Vec2 a = col.xy - 0.5 * col.width * dir + off;
    const Vec2 b = col.xy + 0.5 * col.width * dir + off;
    std::string colour = layers.targets_only ? std::string(kTargetColour)
                                             : SeenColour(static_cast<double>(n) / rows);
    if (!layers.targets_only && layers.gsd_reference_mm > 0) {
      colour = kGsdBands[static_cast<int>(
          ColumnGsdBand(layers.coverage->gsd_mm, k, rows, layers.gsd_reference_mm))];
    }
    Segment(c, f.P(a), f.P(b), {colour, face_px, {}});
  }
}

// Hidden obstacles.
void DrawObstacles(const Scene& scene, const Frame& f, FigureCanvas& c) {
  for (const Box& b : scene.obstacles) {
    c.Polygon(Rect(f.X(b.min.x()), f.Y(b.max.y()), (b.max.x() - b.min.x()) * f.scale(),
                   (b.max.y() - b.min.y()) * f.scale()),
              ObstacleFill(), ObstaclePen());
  }
}

// Pen of sortie k's path: solid (dashed under a flown trajectory) in the sortie's colour.
Pen SortiePen(size_t k, bool flown) {
  return {SortieColour(k), 1.8, flown ? std::vector<double>{5, 3} : std::vector<double>{}};
}

// Sorties listed in the legend; the others are summed up in one line.
constexpr size_t kSortieLegendEntries = 8;

// Planned path (per sortie when the plan has them), executed trajectory, viewpoints with their
// yaw arrows.
void DrawFlight(const RenderLayers& layers, double arrow_m, const Frame& f, FigureCanvas& c) {
  if (layers.plan && !layers.plan->sorties.empty()) {
    for (size_t k = 0; k < layers.plan->sorties.size(); ++k) {
      Polyline2 path;
      for (const Vec3& p : layers.plan->sorties[k].path) path.push_back(Xy(p));
      c.Polyline(f.P(path), SortiePen(k, layers.trajectory != nullptr));
    }
  } else if (layers.plan) {
    Polyline2 path;
    if (!layers.plan->path.empty()) {
      for (const Vec3& p : layers.plan->path) path.push_back(Xy(p));
    } else {
      for (const Viewpoint& v : layers.plan->viewpoints) path.push_back(Xy(v.p));
    }
    c.Polyline(f.P(path), PlanPen(layers.trajectory != nullptr));
  }
  if (layers.trajectory) {
    Polyline2 path;
    for (const auto& t : *layers.trajectory) path.push_back(Xy(t.p));
    c.Polyline(f.P(path), {kTrajectory, 2, {}});
  }
  if (layers.plan) {
    for (const Viewpoint& v : layers.plan->viewpoints) {
      const Vec2 p = Xy(v.p);
      const Vec2 q = p + arrow_m * Vec2(std::cos(v.yaw), std::sin(v.yaw));
      c.Circle(f.P(p), 2.5, {kViewpointColour, 1.0}, {});
      Arrow(c, f.P(p), f.P(q), kViewpointColour, 1.2);
    }
  }
}

// The start: a cross in a circle; landing points: a square.
void DrawStart(const Scene& scene, const Frame& f, FigureCanvas& c) {
  for (const Vec3& p : scene.landing_points) {
    const Vec2 q = f.P(Xy(p));
    c.Polygon(Rect(q.x() - 5, q.y() - 5, 10, 10), {}, {"#000000", 1.5, {}});
  }
  const Vec2 s = f.P(Xy(StartOf(scene)));
  const Pen start_pen{"#000000", 2.5, {}};
  Segment(c, s - Vec2(7, 0), s + Vec2(7, 0), start_pen);
  Segment(c, s - Vec2(0, 7), s + Vec2(0, 7), start_pen);
  c.Circle(s, 5, {}, {"#000000", 1.5, {}});
}

// Axes with ticks in metres.
void DrawAxes(const Frame& f, FigureCanvas& c) {
  const Vec2& lo = f.lo();
  const Vec2& hi = f.hi();
  const Pen axis{"#000000", 1, {}};
  const double step = NiceStep(std::max(hi.x() - lo.x(), hi.y() - lo.y()), kAxisTicks);
  const double y_axis = kTop + f.map_h();
  Segment(c, {kLeft, y_axis}, {kLeft + f.map_w(), y_axis}, axis);
  Segment(c, {kLeft, kTop}, {kLeft, y_axis}, axis);
  using A = TextStyle::Anchor;
  for (double x = std::ceil(lo.x() / step) * step; x <= hi.x() + 1e-9; x += step) {
    Segment(c, {f.X(x), y_axis}, {f.X(x), y_axis + 5}, axis);
    c.Text({f.X(x), y_axis + 19}, fmt::format("{:g}", x + 0.0), {13, false, A::kMiddle});
  }
  for (double y = std::ceil(lo.y() / step) * step; y <= hi.y() + 1e-9; y += step) {
    Segment(c, {kLeft - 5, f.Y(y)}, {kLeft, f.Y(y)}, axis);
    c.Text({kLeft - 8, f.Y(y) + 4}, fmt::format("{:g}", y + 0.0), {13, false, A::kEnd});
  }
  c.Text({kLeft + 0.5 * f.map_w(), y_axis + 38}, "x [m]", {13, false, A::kMiddle});
  c.Text({18, kTop + 0.5 * f.map_h()}, "y [m]", {13, false, A::kMiddle, -90});
}

// Legend from (lx, top): a swatch and its label per entry drawn, then the notes; returns the
// y (px) below its last line.
double DrawLegend(const Scene& scene, const RenderLayers& layers, const RenderOptions& options,
                  double lx, double top, FigureCanvas& c) {
  double ly = top;
  const auto label = [&](const std::string& text) {
    c.Text({lx + 34, ly + 5}, text, {});
    ly += 24;
  };
  const auto line_entry = [&](const Pen& pen, const std::string& text) {
    Segment(c, {lx, ly}, {lx + kSwatch_px, ly}, pen);
    label(text);
  };
  c.Polygon(Rect(lx, ly - 6, kSwatch_px, 12), {kWall, 1.0}, {});
  label("wall (reference map)");
  if (layers.coverage && layers.targets_only) {
    line_entry({kTargetColour, 5, {}}, "target face (to inspect)");
  } else if (layers.coverage && layers.gsd_reference_mm > 0) {
    const std::vector<std::string> labels = GsdBandLabels(layers.gsd_reference_mm);
    for (int b = 0; b < kGsdBandCount; ++b) line_entry({kGsdBands[b], 5, {}}, labels[b]);
  } else if (layers.coverage) {
    line_entry({kSeen, 5, {}}, "target face, seen");
    line_entry({kOverHalf, 5, {}}, "partly seen (over half)");
    line_entry({kUnderHalf, 5, {}}, "partly seen (under half)");
    line_entry({kUnseen, 5, {}}, "target face, unseen");
  }
  if (options.show_obstacles && !scene.obstacles.empty()) {
    c.Polygon(Rect(lx, ly - 6, kSwatch_px, 12), ObstacleFill(), ObstaclePen());
    label("hidden obstacle (not in map)");
  }
  if (layers.plan) {
    c.Circle({lx + 6, ly}, 3, {kViewpointColour, 1.0}, {});
    Arrow(c, {lx + 6, ly}, {lx + 24, ly}, kViewpointColour, 1.2);
    label("viewpoint and yaw");
    const std::vector<Sortie>& sorties = layers.plan->sorties;
    if (sorties.empty()) line_entry(PlanPen(layers.trajectory != nullptr), "planned path");
    for (size_t k = 0; k < std::min(sorties.size(), kSortieLegendEntries); ++k) {
      line_entry(SortiePen(k, layers.trajectory != nullptr),
                 fmt::format("sortie {}: {} viewpoints, {:.0f} s", k + 1,
                             sorties[k].viewpoints.size(), sorties[k].flight_time_s));
    }
    if (sorties.size() > kSortieLegendEntries) {
      label(fmt::format("... {} sorties in all", sorties.size()));
    }
  }
  if (layers.trajectory) line_entry({kTrajectory, 2, {}}, "flown trajectory");
  c.Circle({lx + 13, ly}, 5, {}, {"#000000", 1.5, {}});
  label("start");
  if (!scene.landing_points.empty()) {
    c.Polygon(Rect(lx + 8, ly - 5, 10, 10), {}, {"#000000", 1.5, {}});
    label("landing point");
  }
  ly += 10;
  for (const std::string& note : options.notes) {
    c.Text({lx, ly}, note, {});
    ly += 18;
  }
  return ly;
}

// Scale bar at (lx, ly): the longest 1-2-5 length that fits the legend column.
void DrawScaleBar(const Frame& f, double lx, double ly, FigureCanvas& c) {
  double bar_m = 0.1;
  for (double p = 0.1; p * f.scale() <= kScaleBarMax_px; p *= 10.0) {
    for (double m : {1.0, 2.0, 5.0}) {
      if (m * p * f.scale() <= kScaleBarMax_px) bar_m = m * p;
    }
  }
  const Pen bar{"#000000", 2, {}};
  const double bx = lx + bar_m * f.scale();
  Segment(c, {lx, ly}, {bx, ly}, bar);
  Segment(c, {lx, ly - 5}, {lx, ly + 5}, bar);
  Segment(c, {bx, ly - 5}, {bx, ly + 5}, bar);
  c.Text({lx + 0.5 * bar_m * f.scale(), ly + 20}, fmt::format("{:g} m", bar_m),
         {13, false, TextStyle::Anchor::kMiddle});
}

}  // namespace

void DrawFigure(const Scene& scene, const RenderLayers& layers, const RenderOptions& options,
                FigureCanvas& c) {
  const Solids solids(scene);
  auto [lo, hi] = Bounds(solids.boundary());
  lo -= Vec2::Constant(kMapMargin_m);
  hi += Vec2::Constant(kMapMargin_m);
  const Frame f(lo, hi, options.width_px);
  const double W = kLeft + f.map_w() + kLegend;
  const double H = kTop + f.map_h() + kBottom;
  c.Begin(W, H);
  DrawMap(solids, f, W, H, options.title, c);
  DrawCoverage(layers, f, c);
  if (options.show_obstacles) DrawObstacles(scene, f, c);
  DrawFlight(layers, options.arrow_m, f, c);
  DrawStart(scene, f, c);
  DrawAxes(f, c);
  const double lx = kLeft + f.map_w() + 25;
  const double ly = DrawLegend(scene, layers, options, lx, kTop + 10, c);
  DrawScaleBar(f, lx, ly + 16, c);
  c.End();
}

}  // namespace asip
