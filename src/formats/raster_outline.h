// Outlines of a free region in an occupancy raster: pick the free component holding a seed
// (or the largest), clean noise, trace its outer contour and its holes, simplify them.
#pragma once

#include <opencv2/core.hpp>
#include <optional>
#include <vector>

#include "geometry/types.h"

namespace asip {

struct RasterOutlineOptions {
  double simplify_tolerance_px = 1.0;  ///< px, largest distance of a simplified outline from
                                       ///< the traced one (Douglas-Peucker)
  int min_blob_area_px = 9;            ///< px, solid specks of fewer pixels become free (noise)
  int min_passage_px = 3;              ///< px, free passages narrower than this are filled solid
                                       ///< (opening with a square of this side; < 2: none)
};

/// The chosen free region: its outer outline and the solid blobs inside it, in pixel
/// coordinates (x = column, y = row, pixel centres at integers), each a simple closed polygon
/// without a repeated closing point.
struct RasterRegion {
  Polyline2 outer;
  std::vector<Polyline2> holes;
  cv::Point deepest;       ///< a pixel of the region farthest from any solid pixel
  int free_pixels = 0;     ///< pixels of the chosen region after cleaning
  int dropped_specks = 0;  ///< solid blobs removed as noise
  int dropped_holes = 0;   ///< holes whose outline could not be made simple (left free)
};

/// Traces the free region of `free_mask` (CV_8U, non-zero = free) that holds `seed` (x =
/// column, y = row), or the largest free region when there is no seed. Pixels outside the
/// raster count as solid. Throws std::runtime_error when the seed is not in free space after
/// cleaning or when there is no free region at all.
RasterRegion TraceFreeRegion(const cv::Mat& free_mask, std::optional<cv::Point> seed,
                             const RasterOutlineOptions& options = {});

/// Douglas-Peucker simplification of a closed polygon (no repeated closing point) with the
/// given tolerance; keeps at least three points.
Polyline2 SimplifyClosed(const Polyline2& poly, double tolerance);

}  // namespace asip
