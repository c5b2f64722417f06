// Crack detection on plain photographs (`asip detect`): no scene, no run, no depth, so the
// surface-region step falls back to the whole frame; per image a crack mask PNG (same size,
// 255 = crack) and the polylines in pixels as JSON.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "inspect/crack_detector.h"

namespace asip {

/// Output names for an image: STEM_mask.png and STEM_cracks.json.
std::string MaskNameOf(const std::string& image_path);
std::string CracksNameOf(const std::string& image_path);

/// {"image", "width", "height", "detector": options, "cracks": [{"polyline": [[u, v], ...],
/// "length_px", "width_px", "contrast"}]}.
nlohmann::ordered_json DetectionToJson(const DetectionResult& r, const std::string& image,
                                       const DetectorOptions& o);

/// Reads every image (any format OpenCV reads, converted to grey) before writing anything, then
/// detects and writes mask and JSON per image into out_dir. Throws InputError "IMAGE: cannot
/// be read as an image" for an unreadable file and for two images of the same file name, and
/// the learned model's errors (learned_detector.h), before anything is written.
/// Returns the cracks found per image.
std::vector<int> DetectPhotos(const std::vector<std::string>& images, const std::string& out_dir,
                              const DetectorOptions& options);

}  // namespace asip
