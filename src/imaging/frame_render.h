// Rendering the inspection camera's frames in the true world: per pixel ray cast against
// walls, boxes, floor and ceiling; a procedural concrete texture; light carried by the UAV
// (falling off with the square of the range and the cosine of incidence); cracks drawn at their
// true width with the exact coverage of each pixel (anti-aliased below a pixel); sensor noise.
// Each frame carries its depth and surface-id images and the true cracks' coverage of each
// pixel (the truth of a per-pixel detector).
#pragma once

#include <cstdint>
#include <nlohmann/json_fwd.hpp>
#include <vector>

#include "imaging/pinhole.h"
#include "imaging/render_world.h"

namespace asip {

/// Appearance of the rendered frames. Intensities are fractions of the sensor's full scale.
struct FrameRenderOptions {
  double albedo = 0.5;             ///< mean reflectance of the concrete, (0, 1]
  double texture_contrast = 0.12;  ///< amplitude of the concrete's brightness variation, [0, 1)
  double texture_scale_m = 0.4;    ///< wavelength of the coarsest texture octave, m
  int texture_octaves = 4;         ///< octaves, each half the wavelength and amplitude, 1..8
  double ambient = 0.3;            ///< light that reaches every surface, fraction of full scale
  double light_gain = 0.7;         ///< the UAV's light at light_ref_m, head-on, fraction
  double exposure_level = 0.5;     ///< auto exposure: the frame's centre (on concrete of mean
                                   ///< albedo) is exposed to this fraction of full scale, (0, 1]
  double light_ref_m = 2.0;        ///< distance at which the light gives light_gain, m
  double crack_darkness = 0.8;     ///< share of the light a crack absorbs, (0, 1]
  double noise_std = 2.0;          ///< sensor noise std, grey levels of 255, >= 0
  uint64_t seed = 1;               ///< noise stream (with the frame index)
};

nlohmann::ordered_json FrameRenderOptionsToJson(const FrameRenderOptions& o);
/// Reads the keys present (others keep base's); throws std::runtime_error naming the key.
FrameRenderOptions FrameRenderOptionsFromJson(const nlohmann::json& j,
                                              const FrameRenderOptions& base = {});

/// One rendered frame. Images are row-major, width x height.
struct Frame {
  int index = 0;                  ///< frame number in its sequence (also the noise stream)
  double t = 0.0;                 ///< capture time in the run, s
  int viewpoint = -1;             ///< the plan viewpoint visited, -1 for a camera sample between
  CameraPose pose;                ///< camera pose, world frame
  Intrinsics k;                   ///< intrinsics
  std::vector<uint8_t> rgb;       ///< colour, 3 bytes per pixel (R, G, B)
  std::vector<float> depth;       ///< depth along the optical axis, m; 0 = no return
  std::vector<uint16_t> surface;  ///< surface id per pixel (render_world.h)
  std::vector<float> crack_coverage;  ///< share of each pixel the true cracks cover, [0, 1]
};

/// Renders the frame seen from `pose` (noise stream `index`).
Frame RenderFrame(const RenderWorld& world, const Intrinsics& k, const CameraPose& pose,
                  const FrameRenderOptions& options, int index);

}  // namespace asip
