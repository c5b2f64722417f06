// Top-view figure of a scene as SVG: walls, target faces coloured by the share of each cell
// column seen, hidden obstacles, viewpoints with yaw arrows, the path, legend, axes in metres.
#pragma once

#include <string>
#include <vector>

#include "eval/evaluate.h"
#include "world/plan.h"
#include "world/scene.h"

namespace asip {

struct RenderOptions {
  double width_px = 1100.0;     ///< drawing width of the map area, px
  double arrow_m = 0.45;        ///< length of a viewpoint's yaw arrow, m
  bool show_obstacles = true;   ///< draw the scene's hidden obstacles
  std::string title;            ///< first line of the caption
  std::vector<std::string> notes;  ///< further caption lines (metrics)
};

/// What to draw on top of the scene; every pointer may be null.
struct RenderLayers {
  const CoverageMap* coverage = nullptr;   ///< colours target faces seen / unseen
  bool targets_only = false;               ///< draw coverage's faces in one colour (no plan)
  const Plan* plan = nullptr;              ///< viewpoints and planned path
  const std::vector<TrajectorySample>* trajectory = nullptr;  ///< executed path
};

std::string RenderSvg(const Scene& scene, const RenderLayers& layers,
                      const RenderOptions& options = {});

}  // namespace asip
