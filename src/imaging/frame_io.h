// Frames on disk: per frame a colour PNG, a 16-bit depth PNG (millimetres, 0 = no return) and
// a 16-bit surface-id PNG, with frames.json listing poses and intrinsics (docs/spec.md 10.5).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "imaging/frame_render.h"

namespace asip {

/// File names of frame i inside the output folder.
std::string FrameColorName(int index);
std::string FrameDepthName(int index);
std::string FrameSurfaceName(int index);
std::string FrameMaskName(int index);  ///< the detector's crack mask (255 = crack)

/// Writes the three images of a frame into dir (atomically, each).
void WriteFrameImages(const Frame& frame, const std::string& dir);

/// One frame's entry in frames.json: index, t, viewpoint, pose, the image file names.
nlohmann::ordered_json FrameToJson(const Frame& frame);

/// Encodes 8-bit grey, 8-bit RGB or 16-bit grey pixels as PNG bytes.
std::string EncodePng(const void* pixels, int width, int height, int channels, int depth_bits);

/// Base64 of bytes (RFC 4648, with padding), for images embedded in self-contained HTML.
std::string EncodeBase64(const std::string& bytes);

}  // namespace asip
