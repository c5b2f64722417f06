// Reading an occupancy-map image (PGM / PPM / PBM, PNG, BMP: the map_server formats) through
// OpenCV with the size checked from the header before decoding and nothing left on stderr.
#pragma once

#include <opencv2/core.hpp>
#include <string>

namespace asip {

/// Largest map image accepted: pixels (10,000 x 10,000, a 500 m map at 5 cm; importing a
/// 5,000 x 5,000 map peaks at 0.73 GB in the ASan build) and decoded bytes (pixels x channels
/// x bytes per sample).
constexpr double kMaxMapPixels = 1e8;
constexpr double kMaxMapImageBytes = 4e8;

/// Reads the image at `path` as stored (8 or 16 bit, channels kept); `shown` names it in
/// errors. Throws InputError "SHOWN: what" for another format (by its first bytes), a header
/// beyond the limits, or data the decoder cannot read (with the decoder's reason). The
/// decoders' own messages (OpenCV, libpng, GDAL) are caught while it runs, on file
/// descriptor 2: call it from one thread at a time.
cv::Mat ReadMapImage(const std::string& path, const std::string& shown);

}  // namespace asip
