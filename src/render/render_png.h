// Top-view figure of a scene as PNG, drawn with cairo from the same layout as the SVG figure
// (figure_layout.h): walls, coverage, paths, viewpoints, legend, scale bar, axes.
#pragma once

#include <string>

#include "render/figure_layout.h"

namespace asip {

/// PNG file contents (bytes) of the figure. `scale` multiplies the pixel size (2: sharper).
std::string RenderPng(const Scene& scene, const RenderLayers& layers,
                      const RenderOptions& options = {}, double scale = 1.0);

}  // namespace asip
