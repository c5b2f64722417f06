// cairo backend of the figure layout (see render_png.h).
#include "render/render_png.h"

#include <cairo.h>

#include <cmath>
#include <memory>
#include <stdexcept>

namespace asip {
namespace {

class CairoCanvas : public FigureCanvas {
 public:
  explicit CairoCanvas(double scale) : scale_(scale) {}
  ~CairoCanvas() override {
    if (cr_) cairo_destroy(cr_);
    if (surface_) cairo_surface_destroy(surface_);
  }
  CairoCanvas(const CairoCanvas&) = delete;
  CairoCanvas& operator=(const CairoCanvas&) = delete;

  void Begin(double w, double h) override {
    const int wi = static_cast<int>(std::ceil(w * scale_));
    const int hi = static_cast<int>(std::ceil(h * scale_));
    if (wi <= 0 || hi <= 0 || wi > 32767 || hi > 32767) {
      throw std::runtime_error("figure of " + std::to_string(wi) + " x " + std::to_string(hi) +
                               " px is beyond cairo's limits");
    }
    surface_ = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, wi, hi);
    cr_ = cairo_create(surface_);
    cairo_scale(cr_, scale_, scale_);
    cairo_set_line_join(cr_, CAIRO_LINE_JOIN_MITER);
  }
  void Polygon(const Polyline2& pts, const Paint& fill, const Pen& pen) override {
    if (pts.size() < 2) return;
    Path(pts);
    cairo_close_path(cr_);
    FillAndStroke(fill, pen);
  }
  void Polyline(const Polyline2& pts, const Pen& pen) override {
    if (pts.size() < 2) return;
    Path(pts);
    FillAndStroke({}, pen);
  }
  void Circle(const Vec2& c, double r, const Paint& fill, const Pen& pen) override {
    cairo_new_path(cr_);
    cairo_arc(cr_, c.x(), c.y(), r, 0, 2 * kPi);
    FillAndStroke(fill, pen);
  }
  void Text(const Vec2& at, const std::string& text, const TextStyle& st) override {
    cairo_save(cr_);
    cairo_select_font_face(cr_, "sans-serif", CAIRO_FONT_SLANT_NORMAL,
                           st.bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cr_, st.size);
    cairo_text_extents_t ext;
    cairo_text_extents(cr_, text.c_str(), &ext);
    cairo_translate(cr_, at.x(), at.y());
    cairo_rotate(cr_, st.rotate_deg * kPi / 180.0);
    double dx = 0.0;
    if (st.anchor == TextStyle::Anchor::kMiddle) dx = -0.5 * ext.x_advance;
    if (st.anchor == TextStyle::Anchor::kEnd) dx = -ext.x_advance;
    cairo_move_to(cr_, dx, 0.0);
    cairo_set_source_rgb(cr_, 0, 0, 0);
    cairo_show_text(cr_, text.c_str());
    cairo_restore(cr_);
  }
  void End() override { cairo_surface_flush(surface_); }

  std::string Png() const {
    std::string out;
    const auto write = [](void* closure, const unsigned char* data, unsigned int n) {
      static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), n);
      return CAIRO_STATUS_SUCCESS;
    };
    if (cairo_surface_write_to_png_stream(surface_, write, &out) != CAIRO_STATUS_SUCCESS) {
      throw std::runtime_error("cairo could not encode the PNG");
    }
    return out;
  }

 private:
  void Path(const Polyline2& pts) {
    cairo_new_path(cr_);
    cairo_move_to(cr_, pts[0].x(), pts[0].y());
    for (size_t i = 1; i < pts.size(); ++i) cairo_line_to(cr_, pts[i].x(), pts[i].y());
  }
  void Source(const std::string& colour, double opacity) {
    double r, g, b;
    ParseHexColour(colour, &r, &g, &b);
    cairo_set_source_rgba(cr_, r, g, b, opacity);
  }
  void FillAndStroke(const Paint& fill, const Pen& pen) {
    if (fill.colour != "none") {
      Source(fill.colour, fill.opacity);
      if (pen.colour != "none") {
        cairo_fill_preserve(cr_);
      } else {
        cairo_fill(cr_);
        return;
      }
    }
    if (pen.colour == "none") {
      cairo_new_path(cr_);
      return;
    }
    Source(pen.colour, 1.0);
    cairo_set_line_width(cr_, pen.width);
    cairo_set_dash(cr_, pen.dash.empty() ? nullptr : pen.dash.data(),
                   static_cast<int>(pen.dash.size()), 0.0);
    cairo_stroke(cr_);
  }

  double scale_;
  cairo_surface_t* surface_ = nullptr;
  cairo_t* cr_ = nullptr;
};

}  // namespace

std::string RenderPng(const Scene& scene, const RenderLayers& layers, const RenderOptions& options,
                      double scale) {
  CairoCanvas canvas(scale);
  DrawFigure(scene, layers, options, canvas);
  return canvas.Png();
}

}  // namespace asip
