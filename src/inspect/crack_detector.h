// Crack detection in one image (classical: OpenCV image processing, no learning): within each
// surface region, a morphological black-hat picks dark structures narrower than its kernel,
// their contrast relative to the surrounding brightness is thresholded with hysteresis at a
// level that adapts to the image's noise, connected components are kept by their skeleton
// length and elongation, and each skeleton becomes polylines. The learned detector
// (learned_detector.h) gives a crack probability per pixel instead, thresholded; `both` takes
// the union of the two masks. Every detector's mask goes through the same tracing
// (crack_trace.h).
#pragma once

#include <cstdint>
#include <memory>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "geometry/types.h"

namespace asip {

/// Every parameter of the detector, with its unit.
struct DetectorOptions {
  std::string detector = "classical";  ///< detector used: classical | learned | both (union)
  std::string model;                   ///< ONNX model of learned and both (empty: the default,
                                       ///< DefaultModelPath in learned_detector.h)
  double probability_threshold = 0.5;  ///< a pixel is a learned crack candidate from this
                                       ///< probability on, (0, 1)
  int tile_px = 736;                   ///< longest side of the model's input tiles, px, a
                                       ///< multiple of 32 in [32, 4096]
  int tile_overlap_px = 16;            ///< tiles overlap by at least twice this, px, [0, tile/4]
  double blur_sigma_px = 0.8;          ///< Gaussian smoothing before the filter, px (0: none)
  int blackhat_kernel_px = 15;         ///< black-hat kernel (ellipse) diameter, px, odd, 3..99
  double strong_contrast = 0.10;       ///< relative darkening that seeds a crack, (0, 1)
  double weak_contrast = 0.05;         ///< relative darkening that extends a seeded crack, (0, 1)
  double noise_factor = 4.0;           ///< black-hat at least this many robust stds (MAD) above
                                       ///< its median over the searched pixels (half to extend)
  double min_length_px = 30.0;         ///< shortest skeleton kept, px
  double min_elongation = 6.0;         ///< smallest skeleton length / mean width kept
  double max_width_px = 12.0;          ///< widest mean width kept (area / length), px
  double simplify_px = 1.0;            ///< Douglas-Peucker tolerance of the polylines, px
  double crack_absorption = 0.8;       ///< light a crack absorbs (width from its darkening)
  int region_erode_px = 14;            ///< pixels removed along each region's border, px (at
                                       ///< least the black-hat kernel's diameter less one: the
                                       ///< closing at a pixel reaches that far, so a surface
                                       ///< across the border gives no response)
  int min_region_px = 2000;            ///< smallest surface region searched, px
};

nlohmann::ordered_json DetectorOptionsToJson(const DetectorOptions& o);
/// Reads the keys present (others keep base's); throws std::runtime_error "key: what is wrong"
/// for an unknown detector, a wrong type or a value out of range.
DetectorOptions DetectorOptionsFromJson(const nlohmann::json& j, const DetectorOptions& base = {});
/// Throws std::runtime_error naming the first option out of range.
void CheckDetectorOptions(const DetectorOptions& o);

/// A crack found in one image.
struct CrackDetection {
  std::vector<Vec2> polyline;  ///< pixel coordinates (u, v), centres at +0.5
  int region = -1;             ///< the surface region (label of the region image) it lies in
  int pixels = 0;              ///< pixels of its mask
  double length_px = 0.0;      ///< skeleton length, px
  double width_px = 0.0;       ///< estimated opening width, px (from the integrated darkening)
  double contrast = 0.0;       ///< mean relative darkening of its pixels, (0, 1]
};

/// The result for one image: crack mask (255 = crack) and the cracks.
struct DetectionResult {
  int width = 0, height = 0;
  std::vector<uint8_t> mask;
  std::vector<CrackDetection> cracks;
  double model_ms = 0.0;  ///< the learned model's inference over the tiles, wall clock, ms
};

class LearnedModel;

/// A detector set up once (the learned model loaded and checked) for many images.
class CrackDetector {
 public:
  /// Checks the options; for learned and both loads the model (throws InputError "MODEL: what
  /// is wrong").
  explicit CrackDetector(const DetectorOptions& options);
  ~CrackDetector();
  CrackDetector(const CrackDetector&) = delete;
  CrackDetector& operator=(const CrackDetector&) = delete;

  /// Detects cracks in a grey image (row-major, width x height). `regions` labels each pixel's
  /// surface region (0: not searched; empty: the whole frame is one region, label 1).
  DetectionResult Detect(const std::vector<uint8_t>& grey, int width, int height,
                         const std::vector<int>& regions);

  const DetectorOptions& options() const { return options_; }

 private:
  DetectorOptions options_;
  std::unique_ptr<LearnedModel> model_;
};

/// CrackDetector(options).Detect(grey, width, height, regions): for one image.
DetectionResult DetectCracks(const std::vector<uint8_t>& grey, int width, int height,
                             const std::vector<int>& regions, const DetectorOptions& options);

/// Polylines of a binary skeleton image (row-major, non-zero = skeleton): the longest path of
/// each piece, then the longest path of what remains, while at least min_length_px long;
/// simplified with tolerance simplify_px.
std::vector<std::vector<Vec2>> SkeletonPolylines(std::vector<uint8_t> skeleton, int width,
                                                 int height, double min_length_px,
                                                 double simplify_px);

/// Thins a binary image (non-zero = set) to a one-pixel skeleton (Zhang-Suen), in place.
void ThinBinary(std::vector<uint8_t>* image, int width, int height);

}  // namespace asip
