// Top-view figure of a scene as SVG: walls, target faces coloured by the share of each cell
// column seen, hidden obstacles, viewpoints with yaw arrows, the path, legend, axes in metres.
#pragma once

#include <string>

#include "render/figure_layout.h"

namespace asip {

/// The figure of figure_layout.h as SVG text.
std::string RenderSvg(const Scene& scene, const RenderLayers& layers,
                      const RenderOptions& options = {});

}  // namespace asip
