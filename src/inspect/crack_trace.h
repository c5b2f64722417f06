// The post-processing every crack detector shares: the pixels it may search (the surface
// regions away from their borders), the black-hat darkening that gives a crack's width, and the
// tracing of a candidate mask into cracks (connected components seeded by a stronger mask, kept
// by skeleton length, width and elongation, each skeleton turned into polylines).
#pragma once

#include <opencv2/core.hpp>
#include <vector>

#include "inspect/crack_detector.h"

namespace asip {

/// Pixels of each region away from its border and from the image's edge (CV_8U, 255 =
/// searched); regions smaller than min_region_px are left out. Empty regions: one region.
cv::Mat SearchMask(const std::vector<int>& regions, int width, int height,
                   const DetectorOptions& options);

/// Black-hat (closing minus the blurred image, grey levels, CV_32F) of thin dark structures
/// and its value relative to the closing (the surrounding brightness).
void BlackHat(const std::vector<uint8_t>& grey, int width, int height,
              const DetectorOptions& options, cv::Mat* abs, cv::Mat* rel);

/// Adds to out (mask and cracks, sized width x height) the cracks of the connected components
/// (8-connected) of `candidates` (CV_8U, non-zero = candidate) that hold a pixel of `seeds`:
/// skeleton at least min_length_px long, mean width at most max_width_px, elongation at least
/// min_elongation; width from the integrated relative darkening `rel` (CV_32F).
void TraceCracks(const cv::Mat& candidates, const cv::Mat& seeds, const cv::Mat& rel,
                 const std::vector<int>& regions, const DetectorOptions& options,
                 DetectionResult* out);

}  // namespace asip
