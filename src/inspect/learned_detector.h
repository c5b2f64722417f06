// The learned crack detector's model: a segmentation network in ONNX, run through OpenCV's DNN
// module over tiles of the frame. The contract a model meets (models/README.md): input
// N x 1 x H x W float, grey / 255, H and W multiples of 32; output N x 1 x H x W, the crack
// probability of each pixel in [0, 1].
#pragma once

#include <opencv2/core.hpp>
#include <opencv2/dnn.hpp>
#include <string>
#include <vector>

namespace asip {

/// The model's file when the options name none: the first that exists of
/// <executable's folder>/../../models/crack-seg.onnx (the build tree inside the source tree),
/// <executable's folder>/../share/asip/models/crack-seg.onnx (an installed tree) and the
/// models/crack-seg.onnx of the source tree the program was built from (also returned when
/// none exists).
std::string DefaultModelPath();

/// The origins of tiles `tile` long covering [0, length) (length >= tile), neighbours
/// overlapping by at least 2 x overlap, and each tile's core [begin, end): the pixels it gives,
/// split at the middle of each overlap. Returns (origin, begin, end) per tile.
std::vector<cv::Vec3i> TileSpans(int length, int tile, int overlap);

/// A loaded, checked model. Not thread-safe (the network keeps its buffers).
class LearnedModel {
 public:
  /// Reads the ONNX file and checks it on a probe tile; throws InputError "MODEL: what is
  /// wrong" (cannot be read, input channels, not a per-pixel map of the input's size).
  LearnedModel(const std::string& path, int tile_px, int overlap_px);

  /// Crack probability of each pixel (CV_32F, height x width) from the tiles whose core holds
  /// a pixel of `search` (CV_8U, non-zero = searched); 0 in the tiles skipped. Frames smaller
  /// than a tile are padded by replicating their edge.
  cv::Mat Probabilities(const std::vector<uint8_t>& grey, int width, int height,
                        const cv::Mat& search);

  const std::string& path() const { return path_; }

 private:
  cv::Mat Forward(const cv::Mat& tile);  // CV_32F grey / 255 -> CV_32F probabilities

  std::string path_;
  cv::dnn::Net net_;
  int tile_px_, overlap_px_;
};

}  // namespace asip
