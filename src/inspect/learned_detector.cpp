// The learned detector's model (see learned_detector.h).
#include "inspect/learned_detector.h"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>

#include "common/error.h"

#ifndef ASIP_SOURCE_MODEL
#define ASIP_SOURCE_MODEL "models/crack-seg.onnx"
#endif

namespace asip {
namespace {

constexpr int kMultiple = 32;  // the tiles' sides are multiples of this (the contract)
constexpr int kProbe = 64;     // side of the probe tile the model is checked on

int RoundUp(int v, int m) { return (v + m - 1) / m * m; }

std::filesystem::path ExecutableDir() {
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::filesystem::path() : exe.parent_path();
}

// The input channels of the first convolution (its weights are out x in x kh x kw); 0 when
// the network has no convolution.
int FirstConvolutionInputs(cv::dnn::Net& net) {
  for (const std::string& name : net.getLayerNames()) {
    const cv::Ptr<cv::dnn::Layer> layer = net.getLayer(name);
    if (layer->type == "Convolution" && !layer->blobs.empty() && layer->blobs[0].dims == 4) {
      return layer->blobs[0].size[1];
    }
  }
  return 0;
}

std::string ShapeText(const cv::Mat& m) {
  std::string s;
  for (int i = 0; i < m.dims; ++i) s += (i ? " x " : "") + std::to_string(m.size[i]);
  return s;
}

}  // namespace

std::string DefaultModelPath() {
  const std::filesystem::path dir = ExecutableDir();
  if (!dir.empty()) {
    for (const auto& p : {dir / ".." / ".." / "models" / "crack-seg.onnx",
                          dir / ".." / "share" / "asip" / "models" / "crack-seg.onnx"}) {
      std::error_code ec;
      if (std::filesystem::is_regular_file(p, ec)) return p.lexically_normal().string();
    }
  }
  return ASIP_SOURCE_MODEL;
}

std::vector<cv::Vec3i> TileSpans(int length, int tile, int overlap) {
  std::vector<int> origins = {0};
  const int step = std::max(1, tile - 2 * overlap);
  while (origins.back() + tile < length)
    origins.push_back(std::min(origins.back() + step, length - tile));
  std::vector<cv::Vec3i> spans;
  for (size_t i = 0; i < origins.size(); ++i) {
    const int begin = i == 0 ? 0 : (origins[i] + origins[i - 1] + tile) / 2;
    const int end = i + 1 == origins.size() ? length : (origins[i + 1] + origins[i] + tile) / 2;
    spans.emplace_back(origins[i], begin, end);
  }
  return spans;
}

LearnedModel::LearnedModel(const std::string& path, int tile_px, int overlap_px)
    : path_(path), tile_px_(tile_px), overlap_px_(overlap_px) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw FileError(fmt::format("{}: no such model file", path));
  }
  try {
    net_ = cv::dnn::readNetFromONNX(path);
  } catch (const cv::Exception&) {
    throw InputError(fmt::format("{}: cannot be read as an ONNX model", path));
  }
  if (net_.empty()) throw InputError(fmt::format("{}: cannot be read as an ONNX model", path));
  net_.setPreferableBackend(cv::dnn::DNN_BACKEND_OPENCV);
  net_.setPreferableTarget(cv::dnn::DNN_TARGET_CPU);
  const int channels = FirstConvolutionInputs(net_);
  if (channels != 0 && channels != 1) {
    throw InputError(
        fmt::format("{}: input has {} channels, the detector feeds 1", path, channels));
  }
  Forward(cv::Mat(kProbe, kProbe, CV_32F, cv::Scalar(0.5)));  // throws for a wrong output
}

cv::Mat LearnedModel::Forward(const cv::Mat& tile) {
  const int shape[] = {1, 1, tile.rows, tile.cols};
  const cv::Mat blob(4, shape, CV_32F, const_cast<uchar*>(tile.ptr()));
  cv::Mat out;
  try {
    net_.setInput(blob);
    out = net_.forward();
  } catch (const cv::Exception&) {
    throw InputError(
        fmt::format("{}: cannot run on a 1 x 1 x {} x {} input", path_, tile.rows, tile.cols));
  }
  if (out.dims != 4 || out.size[0] != 1 || out.size[1] != 1 || out.size[2] != tile.rows ||
      out.size[3] != tile.cols) {
    throw InputError(fmt::format(
        "{}: output is {} for a 1 x 1 x {} x {} input (not a per-pixel map of the input's size)",
        path_, ShapeText(out), tile.rows, tile.cols));
  }
  return cv::Mat(tile.rows, tile.cols, CV_32F, out.ptr<float>()).clone();
}

cv::Mat LearnedModel::Probabilities(const std::vector<uint8_t>& grey, int w, int h,
                                    const cv::Mat& search) {
  const int tw = std::min(tile_px_, RoundUp(w, kMultiple));
  const int th = std::min(tile_px_, RoundUp(h, kMultiple));
  const int pw = std::max(w, tw), ph = std::max(h, th);
  cv::Mat img(h, w, CV_8U, const_cast<uint8_t*>(grey.data()));
  cv::Mat padded;
  cv::copyMakeBorder(img, padded, 0, ph - h, 0, pw - w, cv::BORDER_REPLICATE);
  cv::Mat input;
  padded.convertTo(input, CV_32F, 1.0 / 255.0);
  cv::Mat prob(h, w, CV_32F, cv::Scalar(0));
  for (const cv::Vec3i& ys : TileSpans(ph, th, overlap_px_)) {
    for (const cv::Vec3i& xs : TileSpans(pw, tw, overlap_px_)) {
      // The core within the frame (the padding gives nothing).
      const cv::Rect core(cv::Point(xs[1], ys[1]),
                          cv::Point(std::min(xs[2], w), std::min(ys[2], h)));
      if (core.width <= 0 || core.height <= 0 || cv::countNonZero(search(core)) == 0) continue;
      const cv::Mat p = Forward(input(cv::Rect(xs[0], ys[0], tw, th)).clone());
      p(core - cv::Point(xs[0], ys[0])).copyTo(prob(core));
    }
  }
  return prob;
}

}  // namespace asip
