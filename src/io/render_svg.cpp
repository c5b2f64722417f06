// Top-view SVG figure (see render_svg.h).
#include "io/render_svg.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "world/solids.h"

namespace asip {
namespace {

constexpr const char* kTargetColour = "#3b7dd8";

// Colour ramp for the seen share of a column: red (unseen) -> amber -> green (seen).
std::string SeenColour(double f) {
  if (f >= 0.999) return "#1a9850";
  if (f <= 0.001) return "#d73027";
  return f < 0.5 ? "#fc8d59" : "#91cf60";
}

// A step of 1, 2 or 5 times a power of ten giving about `target` ticks over `span`.
double NiceStep(double span, double target) {
  const double raw = span / target;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    if (m * p >= raw) return m * p;
  }
  return 10.0 * p;
}

class Canvas {
 public:
  Canvas(const Vec2& lo, const Vec2& hi, double width_px) : lo_(lo), hi_(hi) {
    scale_ = width_px / std::max(hi.x() - lo.x(), 1e-6);
    map_w_ = width_px;
    map_h_ = (hi.y() - lo.y()) * scale_;
  }
  double X(double x) const { return kLeft + (x - lo_.x()) * scale_; }
  double Y(double y) const { return kTop + (hi_.y() - y) * scale_; }
  std::string Pt(const Vec2& p) const { return fmt::format("{:.1f},{:.1f}", X(p.x()), Y(p.y())); }
  std::string Points(const Polyline2& pts) const {
    std::string s;
    for (const Vec2& p : pts) s += Pt(p) + " ";
    return s;
  }
  double scale() const { return scale_; }
  double map_w() const { return map_w_; }
  double map_h() const { return map_h_; }
  static constexpr double kLeft = 70, kTop = 50, kBottom = 60, kLegend = 290;

 private:
  Vec2 lo_, hi_;
  double scale_ = 1.0, map_w_ = 0, map_h_ = 0;
};

}  // namespace

std::string RenderSvg(const Scene& scene, const RenderLayers& layers,
                      const RenderOptions& options) {
  const Solids solids(scene);
  auto [lo, hi] = Bounds(solids.boundary());
  const double margin = 0.5;
  lo -= Vec2::Constant(margin);
  hi += Vec2::Constant(margin);
  const Canvas cv(lo, hi, options.width_px);
  const double W = Canvas::kLeft + cv.map_w() + Canvas::kLegend;
  const double H = Canvas::kTop + cv.map_h() + Canvas::kBottom;
  std::string s;
  s += fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{:.0f}\" height=\"{:.0f}\" "
      "viewBox=\"0 0 {:.0f} {:.0f}\" font-family=\"Helvetica, Arial, sans-serif\" "
      "font-size=\"13\">\n",
      W, H, W, H);
  s += "<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n";
  // Caption.
  s += fmt::format("<text x=\"{}\" y=\"22\" font-size=\"16\" font-weight=\"bold\">{}</text>\n",
                   Canvas::kLeft, options.title.empty() ? "asip: top view" : options.title);

  // Free space, then solids.
  s += fmt::format("<polygon points=\"{}\" fill=\"#f7f7f7\" stroke=\"#333\" stroke-width=\"2\"/>\n",
                   cv.Points(solids.boundary()));
  for (const SolidOutline& o : solids.outlines()) {
    s += fmt::format("<polygon points=\"{}\" fill=\"#555\" stroke=\"#333\" stroke-width=\"1\"/>\n",
                     cv.Points(o.polygon));
  }
  // Target faces, coloured per column by the share of its cells seen.
  const double face_px = std::max(2.5, 0.08 * cv.scale());
  if (layers.coverage) {
    const TargetSurface& ts = layers.coverage->surface;
    const int rows = ts.rows();
    for (size_t c = 0; c < ts.columns.size(); ++c) {
      int n = 0;
      for (int r = 0; r < rows; ++r) n += layers.coverage->seen[c * rows + r] ? 1 : 0;
      const CellColumn& col = ts.columns[c];
      const Face& f = ts.faces[col.face];
      const Vec2 dir = (f.b - f.a).normalized();
      const Vec2 off = f.normal * (0.5 * face_px / cv.scale());
      const Vec2 a = col.xy - 0.5 * col.width * dir + off, b = col.xy + 0.5 * col.width * dir + off;
      s += fmt::format("<line x1=\"{:.1f}\" y1=\"{:.1f}\" x2=\"{:.1f}\" y2=\"{:.1f}\" "
                       "stroke=\"{}\" stroke-width=\"{:.1f}\"/>\n",
                       cv.X(a.x()), cv.Y(a.y()), cv.X(b.x()), cv.Y(b.y()),
                       layers.targets_only ? std::string(kTargetColour)
                                           : SeenColour(static_cast<double>(n) / rows),
                       face_px);
    }
  }
  // Hidden obstacles.
  if (options.show_obstacles) {
    for (const Box& b : scene.obstacles) {
      s += fmt::format("<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" "
                       "fill=\"#ff9f1c\" fill-opacity=\"0.55\" stroke=\"#b35c00\" "
                       "stroke-dasharray=\"4 2\"/>\n",
                       cv.X(b.min.x()), cv.Y(b.max.y()), (b.max.x() - b.min.x()) * cv.scale(),
                       (b.max.y() - b.min.y()) * cv.scale());
    }
  }
  // Planned path, executed trajectory, viewpoints.
  if (layers.plan) {
    Polyline2 path;
    if (!layers.plan->path.empty()) {
      for (const Vec3& p : layers.plan->path) path.push_back(Xy(p));
    } else {
      for (const Viewpoint& v : layers.plan->viewpoints) path.push_back(Xy(v.p));
    }
    const bool flown = layers.trajectory != nullptr;
    s += fmt::format("<polyline points=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"1.5\" "
                     "{}/>\n",
                     cv.Points(path), flown ? "#7aa6c2" : "#2ca02c",
                     flown ? "stroke-dasharray=\"5 3\"" : "");
  }
  if (layers.trajectory) {
    Polyline2 path;
    for (const auto& t : *layers.trajectory) path.push_back(Xy(t.p));
    s += fmt::format("<polyline points=\"{}\" fill=\"none\" stroke=\"#2ca02c\" "
                     "stroke-width=\"2\"/>\n",
                     cv.Points(path));
  }
  if (layers.plan) {
    for (const Viewpoint& v : layers.plan->viewpoints) {
      const Vec2 p = Xy(v.p);
      const Vec2 q = p + options.arrow_m * Vec2(std::cos(v.yaw), std::sin(v.yaw));
      s += fmt::format("<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"2.5\" fill=\"#1f4e9c\"/>"
                       "<line x1=\"{:.1f}\" y1=\"{:.1f}\" x2=\"{:.1f}\" y2=\"{:.1f}\" "
                       "stroke=\"#1f4e9c\" stroke-width=\"1.2\" marker-end=\"url(#arr)\"/>\n",
                       cv.X(p.x()), cv.Y(p.y()), cv.X(p.x()), cv.Y(p.y()), cv.X(q.x()), cv.Y(q.y()));
    }
  }
  s += "<defs><marker id=\"arr\" viewBox=\"0 0 10 10\" refX=\"8\" refY=\"5\" markerWidth=\"5\" "
       "markerHeight=\"5\" orient=\"auto\"><path d=\"M0,0 L10,5 L0,10 z\" fill=\"#1f4e9c\"/>"
       "</marker></defs>\n";
  // Start.
  const Vec3 start = StartOf(scene);
  s += fmt::format("<path d=\"M{0:.1f},{1:.1f} m-7,0 l14,0 m-7,-7 l0,14\" stroke=\"#000\" "
                   "stroke-width=\"2.5\"/><circle cx=\"{0:.1f}\" cy=\"{1:.1f}\" r=\"5\" "
                   "fill=\"none\" stroke=\"#000\" stroke-width=\"1.5\"/>\n",
                   cv.X(start.x()), cv.Y(start.y()));

  // Axes with ticks in metres.
  const double step = NiceStep(std::max(hi.x() - lo.x(), hi.y() - lo.y()), 8);
  const double y_axis = Canvas::kTop + cv.map_h();
  s += fmt::format("<g stroke=\"#000\" stroke-width=\"1\"><line x1=\"{0}\" y1=\"{1:.1f}\" "
                   "x2=\"{2:.1f}\" y2=\"{1:.1f}\"/><line x1=\"{0}\" y1=\"{3}\" x2=\"{0}\" "
                   "y2=\"{1:.1f}\"/></g>\n",
                   Canvas::kLeft, y_axis, Canvas::kLeft + cv.map_w(), Canvas::kTop);
  for (double x = std::ceil(lo.x() / step) * step; x <= hi.x() + 1e-9; x += step) {
    s += fmt::format("<line x1=\"{0:.1f}\" y1=\"{1:.1f}\" x2=\"{0:.1f}\" y2=\"{2:.1f}\" "
                     "stroke=\"#000\"/><text x=\"{0:.1f}\" y=\"{3:.1f}\" "
                     "text-anchor=\"middle\">{4:g}</text>\n",
                     cv.X(x), y_axis, y_axis + 5, y_axis + 19, x + 0.0);
  }
  for (double y = std::ceil(lo.y() / step) * step; y <= hi.y() + 1e-9; y += step) {
    s += fmt::format("<line x1=\"{0}\" y1=\"{1:.1f}\" x2=\"{2}\" y2=\"{1:.1f}\" stroke=\"#000\"/>"
                     "<text x=\"{3}\" y=\"{4:.1f}\" text-anchor=\"end\">{5:g}</text>\n",
                     Canvas::kLeft - 5, cv.Y(y), Canvas::kLeft, Canvas::kLeft - 8, cv.Y(y) + 4,
                     y + 0.0);
  }
  s += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"middle\">x [m]</text>\n",
                   Canvas::kLeft + 0.5 * cv.map_w(), y_axis + 38);
  s += fmt::format("<text x=\"18\" y=\"{:.1f}\" text-anchor=\"middle\" "
                   "transform=\"rotate(-90 18 {:.1f})\">y [m]</text>\n",
                   Canvas::kTop + 0.5 * cv.map_h(), Canvas::kTop + 0.5 * cv.map_h());

  // Legend and scale bar.
  const double lx = Canvas::kLeft + cv.map_w() + 25;
  double ly = Canvas::kTop + 10;
  auto legend = [&](const std::string& swatch, const std::string& label) {
    s += fmt::format("<g transform=\"translate({:.1f},{:.1f})\">{}<text x=\"34\" y=\"5\">{}</text></g>\n",
                     lx, ly, swatch, label);
    ly += 24;
  };
  legend("<rect x=\"0\" y=\"-6\" width=\"26\" height=\"12\" fill=\"#555\"/>", "wall (reference map)");
  if (layers.coverage && layers.targets_only) {
    legend(fmt::format("<line x1=\"0\" y1=\"0\" x2=\"26\" y2=\"0\" stroke=\"{}\" "
                       "stroke-width=\"5\"/>", kTargetColour),
           "target face (to inspect)");
  } else if (layers.coverage) {
    legend("<line x1=\"0\" y1=\"0\" x2=\"26\" y2=\"0\" stroke=\"#1a9850\" stroke-width=\"5\"/>",
           "target face, seen");
    legend("<line x1=\"0\" y1=\"0\" x2=\"26\" y2=\"0\" stroke=\"#91cf60\" stroke-width=\"5\"/>",
           "partly seen (over half)");
    legend("<line x1=\"0\" y1=\"0\" x2=\"26\" y2=\"0\" stroke=\"#fc8d59\" stroke-width=\"5\"/>",
           "partly seen (under half)");
    legend("<line x1=\"0\" y1=\"0\" x2=\"26\" y2=\"0\" stroke=\"#d73027\" stroke-width=\"5\"/>",
           "target face, unseen");
  }
  if (options.show_obstacles && !scene.obstacles.empty()) {
    legend("<rect x=\"0\" y=\"-6\" width=\"26\" height=\"12\" fill=\"#ff9f1c\" "
           "fill-opacity=\"0.55\" stroke=\"#b35c00\" stroke-dasharray=\"4 2\"/>",
           "hidden obstacle (not in map)");
  }
  if (layers.plan) {
    legend("<circle cx=\"6\" cy=\"0\" r=\"3\" fill=\"#1f4e9c\"/><line x1=\"6\" y1=\"0\" x2=\"24\" "
           "y2=\"0\" stroke=\"#1f4e9c\" stroke-width=\"1.2\" marker-end=\"url(#arr)\"/>",
           "viewpoint and yaw");
    legend(fmt::format("<line x1=\"0\" y1=\"0\" x2=\"26\" y2=\"0\" stroke=\"{}\" "
                       "stroke-width=\"1.5\" {}/>",
                       layers.trajectory ? "#7aa6c2" : "#2ca02c",
                       layers.trajectory ? "stroke-dasharray=\"5 3\"" : ""),
           "planned path");
  }
  if (layers.trajectory) {
    legend("<line x1=\"0\" y1=\"0\" x2=\"26\" y2=\"0\" stroke=\"#2ca02c\" stroke-width=\"2\"/>",
           "flown trajectory");
  }
  legend("<circle cx=\"13\" cy=\"0\" r=\"5\" fill=\"none\" stroke=\"#000\" stroke-width=\"1.5\"/>",
         "start");
  ly += 10;
  for (const std::string& note : options.notes) {
    s += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\">{}</text>\n", lx, ly, note);
    ly += 18;
  }
  // The longest 1-2-5 length that fits the legend column.
  double bar_m = 0.1;
  for (double p = 0.1; p * cv.scale() <= 200.0; p *= 10.0) {
    for (double m : {1.0, 2.0, 5.0}) {
      if (m * p * cv.scale() <= 200.0) bar_m = m * p;
    }
  }
  ly += 16;
  s += fmt::format("<g stroke=\"#000\" stroke-width=\"2\"><line x1=\"{0:.1f}\" y1=\"{1:.1f}\" "
                   "x2=\"{2:.1f}\" y2=\"{1:.1f}\"/><line x1=\"{0:.1f}\" y1=\"{3:.1f}\" x2=\"{0:.1f}\" "
                   "y2=\"{4:.1f}\"/><line x1=\"{2:.1f}\" y1=\"{3:.1f}\" x2=\"{2:.1f}\" "
                   "y2=\"{4:.1f}\"/></g><text x=\"{5:.1f}\" y=\"{6:.1f}\" "
                   "text-anchor=\"middle\">{7:g} m</text>\n",
                   lx, ly, lx + bar_m * cv.scale(), ly - 5, ly + 5,
                   lx + 0.5 * bar_m * cv.scale(), ly + 20, bar_m);
  s += "</svg>\n";
  return s;
}

}  // namespace asip
