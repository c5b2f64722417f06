// The top-view figure drawn once onto a small canvas interface, so that the SVG and the PNG
// (cairo) backends share the layout: walls, coverage, paths, viewpoints, legend, scale, axes.
#pragma once

#include <string>
#include <vector>

#include "eval/evaluate.h"
#include "world/plan.h"
#include "world/scene.h"

namespace asip {

struct RenderOptions {
  double width_px = 1100.0;        ///< drawing width of the map area, px
  double arrow_m = 0.45;           ///< length of a viewpoint's yaw arrow, m
  bool show_obstacles = true;      ///< draw the scene's hidden obstacles
  std::string title;               ///< first line of the caption
  std::vector<std::string> notes;  ///< further caption lines (metrics)
};

/// What to draw on top of the scene; every pointer may be null.
struct RenderLayers {
  const CoverageMap* coverage = nullptr;  ///< colours target faces seen / unseen
  bool targets_only = false;              ///< draw coverage's faces in one colour (no plan)
  const Plan* plan = nullptr;             ///< viewpoints and planned path
  const std::vector<TrajectorySample>* trajectory = nullptr;  ///< executed path
  /// > 0: target faces coloured by the GSD band (eval/view_quality.h) of each column's cell at
  /// the 90th percentile of best GSD (nearest rank, unseen cells last) against this [mm/px];
  /// 0: by the share of cells seen.
  double gsd_reference_mm = 0.0;
};

/// Fill of a shape: a "#rrggbb" colour ("none": no fill) and its opacity in [0, 1].
struct Paint {
  std::string colour = "none";
  double opacity = 1.0;
};

/// Outline of a shape: colour ("none": no outline), width in px, dash pattern in px.
struct Pen {
  std::string colour = "none";
  double width = 1.0;
  std::vector<double> dash;
};

/// Text in px: size, weight, horizontal anchor, rotation about the anchor point.
struct TextStyle {
  double size = 13.0;
  bool bold = false;
  enum class Anchor { kStart, kMiddle, kEnd } anchor = Anchor::kStart;
  double rotate_deg = 0.0;  ///< clockwise on screen, as SVG rotate()
};

/// Drawing primitives in pixel coordinates (x right, y down), origin at the top-left corner.
class FigureCanvas {
 public:
  virtual ~FigureCanvas() = default;
  /// Called first, once, with the figure's size in px.
  virtual void Begin(double width, double height) = 0;
  virtual void Polygon(const Polyline2& pts, const Paint& fill, const Pen& pen) = 0;
  virtual void Polyline(const Polyline2& pts, const Pen& pen) = 0;
  virtual void Circle(const Vec2& centre, double radius, const Paint& fill, const Pen& pen) = 0;
  virtual void Text(const Vec2& at, const std::string& text, const TextStyle& style) = 0;
  /// Called last, once.
  virtual void End() = 0;
};

/// Colours of the figures ("#rrggbb"), shared with the 3D viewer so that both read alike.
namespace figure_colours {
inline constexpr const char* kSeen = "#1a9850";       ///< target face, every cell seen
inline constexpr const char* kOverHalf = "#91cf60";   ///< partly seen, over half of the cells
inline constexpr const char* kUnderHalf = "#fc8d59";  ///< partly seen, under half
inline constexpr const char* kUnseen = "#d73027";     ///< no cell seen
inline constexpr const char* kTarget = "#3b7dd8";     ///< target face when no plan is drawn
inline constexpr const char* kWall = "#555555";       ///< solid of the reference map
inline constexpr const char* kObstacle = "#ff9f1c";   ///< hidden obstacle (fill)
inline constexpr const char* kObstacleEdge = "#b35c00";
inline constexpr const char* kViewpoint = "#1f4e9c";
inline constexpr const char* kTrajectory = "#2ca02c";    ///< the flown path, or the plan's path
inline constexpr const char* kPlannedFlown = "#7aa6c2";  ///< the plan's path under a flight
/// Sortie paths, in flying order (repeating after the last).
inline constexpr const char* kSorties[] = {"#1f77b4", "#ff7f0e", "#9467bd", "#8c564b",
                                           "#e377c2", "#17becf", "#bcbd22", "#7f7f7f"};
/// Per GsdBand (fine, within, near, coarse, too coarse, unseen).
inline constexpr const char* kGsdBands[] = {"#1a9850", "#91cf60", "#fee08b",
                                            "#fc8d59", "#d73027", "#7b3294"};
}  // namespace figure_colours

/// Legend labels of the GSD bands against reference_mm, per GsdBand: "<= 1 mm/px", ...
std::vector<std::string> GsdBandLabels(double reference_mm);

/// The band of a column of cells (cells k * rows .. k * rows + rows - 1 of `gsd_mm`): that of
/// the 90th percentile of their best GSD, nearest rank, unseen cells counted as the largest.
GsdBand ColumnGsdBand(const std::vector<float>& gsd_mm, size_t column, int rows,
                      double reference_mm);

/// Colour of sortie k's path (from 0): figure_colours::kSorties in turn.
std::string SortieColour(size_t k);

/// Colour of a target face whose cells are seen in the share f in [0, 1]: seen (f = 1),
/// over half, under half, unseen (f = 0).
std::string SeenColour(double f);

/// Draws the whole figure onto the canvas.
void DrawFigure(const Scene& scene, const RenderLayers& layers, const RenderOptions& options,
                FigureCanvas& canvas);

/// "#rrggbb" as components in [0, 1]; black for anything else.
void ParseHexColour(const std::string& hex, double* r, double* g, double* b);

}  // namespace asip
