// Frame images and their index (see frame_io.h).
#include "imaging/frame_io.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "common/files.h"

namespace asip {

std::string FrameColorName(int index) { return fmt::format("frame_{:04d}.png", index); }
std::string FrameDepthName(int index) { return fmt::format("frame_{:04d}_depth.png", index); }
std::string FrameSurfaceName(int index) { return fmt::format("frame_{:04d}_surface.png", index); }
std::string FrameMaskName(int index) { return fmt::format("frame_{:04d}_cracks.png", index); }

std::string EncodeBase64(const std::string& bytes) {
  static constexpr char kAlphabet[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (size_t i = 0; i < bytes.size(); i += 3) {
    const size_t n = std::min<size_t>(3, bytes.size() - i);
    uint32_t v = 0;
    for (size_t k = 0; k < 3; ++k) {
      v = (v << 8) | (k < n ? static_cast<uint8_t>(bytes[i + k]) : 0u);
    }
    for (size_t k = 0; k < 4; ++k) {
      out += k <= n ? kAlphabet[(v >> (18 - 6 * k)) & 63] : '=';
    }
  }
  return out;
}

std::string EncodePng(const void* pixels, int width, int height, int channels, int depth_bits) {
  const int type = depth_bits == 16 ? CV_MAKETYPE(CV_16U, channels) : CV_MAKETYPE(CV_8U, channels);
  cv::Mat m(height, width, type, const_cast<void*>(pixels));
  cv::Mat out = m;
  if (channels == 3) cv::cvtColor(m, out, cv::COLOR_RGB2BGR);  // OpenCV writes BGR order
  std::vector<uchar> buf;
  if (!cv::imencode(".png", out, buf)) throw std::runtime_error("PNG encoding failed");
  return std::string(buf.begin(), buf.end());
}

void WriteFrameImages(const Frame& f, const std::string& dir) {
  const std::filesystem::path d(dir);
  WriteFileAtomic((d / FrameColorName(f.index)).string(),
                  EncodePng(f.rgb.data(), f.k.width, f.k.height, 3, 8));
  std::vector<uint16_t> mm(f.depth.size());
  for (size_t i = 0; i < mm.size(); ++i) {
    mm[i] = static_cast<uint16_t>(std::clamp(std::lround(f.depth[i] * 1000.0), 0l, 65535l));
  }
  WriteFileAtomic((d / FrameDepthName(f.index)).string(),
                  EncodePng(mm.data(), f.k.width, f.k.height, 1, 16));
  WriteFileAtomic((d / FrameSurfaceName(f.index)).string(),
                  EncodePng(f.surface.data(), f.k.width, f.k.height, 1, 16));
}

nlohmann::ordered_json FrameToJson(const Frame& f) {
  nlohmann::ordered_json j;
  j["index"] = f.index;
  j["t"] = f.t;
  j["viewpoint"] = f.viewpoint;
  j["pose"] = {{"p", {f.pose.p.x(), f.pose.p.y(), f.pose.p.z()}},
               {"yaw", f.pose.yaw},
               {"pitch", f.pose.pitch}};
  j["color"] = FrameColorName(f.index);
  j["depth"] = FrameDepthName(f.index);
  j["surface"] = FrameSurfaceName(f.index);
  return j;
}

}  // namespace asip
