// SVG backend of the figure layout (see render_svg.h).
#include "render/render_svg.h"

#include <fmt/format.h>

#include "common/markup.h"

namespace asip {
namespace {

std::string Points(const Polyline2& pts) {
  std::string s;
  for (const Vec2& p : pts) s += fmt::format("{:.1f},{:.1f} ", p.x(), p.y());
  if (!s.empty()) s.pop_back();
  return s;
}

std::string FillAttr(const Paint& fill) {
  std::string s = fmt::format(" fill=\"{}\"", fill.colour);
  if (fill.opacity < 1.0) s += fmt::format(" fill-opacity=\"{:g}\"", fill.opacity);
  return s;
}

std::string PenAttr(const Pen& pen) {
  if (pen.colour == "none") return "";
  std::string s = fmt::format(" stroke=\"{}\" stroke-width=\"{:g}\"", pen.colour, pen.width);
  if (!pen.dash.empty()) {
    s += " stroke-dasharray=\"";
    for (size_t i = 0; i < pen.dash.size(); ++i)
      s += fmt::format("{}{:g}", i ? " " : "", pen.dash[i]);
    s += "\"";
  }
  return s;
}

class SvgCanvas : public FigureCanvas {
 public:
  void Begin(double w, double h) override {
    s_ += fmt::format(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{:.0f}\" height=\"{:.0f}\" "
        "viewBox=\"0 0 {:.0f} {:.0f}\" font-family=\"Helvetica, Arial, sans-serif\" "
        "font-size=\"13\">\n",
        w, h, w, h);
  }
  void Polygon(const Polyline2& pts, const Paint& fill, const Pen& pen) override {
    s_ += fmt::format("<polygon points=\"{}\"{}{}/>\n", Points(pts), FillAttr(fill), PenAttr(pen));
  }
  void Polyline(const Polyline2& pts, const Pen& pen) override {
    if (pts.size() == 2) {
      s_ += fmt::format("<line x1=\"{:.1f}\" y1=\"{:.1f}\" x2=\"{:.1f}\" y2=\"{:.1f}\"{}/>\n",
                        pts[0].x(), pts[0].y(), pts[1].x(), pts[1].y(), PenAttr(pen));
      return;
    }
    s_ += fmt::format("<polyline points=\"{}\" fill=\"none\"{}/>\n", Points(pts), PenAttr(pen));
  }
  void Circle(const Vec2& c, double r, const Paint& fill, const Pen& pen) override {
    s_ += fmt::format("<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"{:g}\"{}{}/>\n", c.x(), c.y(), r,
                      FillAttr(fill), PenAttr(pen));
  }
  void Text(const Vec2& at, const std::string& text, const TextStyle& st) override {
    std::string attr;
    if (st.size != 13.0) attr += fmt::format(" font-size=\"{:g}\"", st.size);
    if (st.bold) attr += " font-weight=\"bold\"";
    if (st.anchor == TextStyle::Anchor::kMiddle) attr += " text-anchor=\"middle\"";
    if (st.anchor == TextStyle::Anchor::kEnd) attr += " text-anchor=\"end\"";
    if (st.rotate_deg != 0.0) {
      attr +=
          fmt::format(" transform=\"rotate({:g} {:.1f} {:.1f})\"", st.rotate_deg, at.x(), at.y());
    }
    s_ += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\"{}>{}</text>\n", at.x(), at.y(), attr,
                      EscapeMarkup(text));
  }
  void End() override { s_ += "</svg>\n"; }
  std::string str() const { return s_; }

 private:
  std::string s_;
};

}  // namespace

std::string RenderSvg(const Scene& scene, const RenderLayers& layers,
                      const RenderOptions& options) {
  SvgCanvas canvas;
  DrawFigure(scene, layers, options, canvas);
  return canvas.str();
}

}  // namespace asip
