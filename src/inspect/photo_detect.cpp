// Detection on photographs (see photo_detect.h).
#include "inspect/photo_detect.h"

#include <fmt/format.h>

#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <set>

#include "common/error.h"
#include "common/files.h"
#include "formats/json_util.h"
#include "imaging/frame_io.h"

namespace asip {

std::string MaskNameOf(const std::string& image_path) {
  return std::filesystem::path(image_path).stem().string() + "_mask.png";
}

std::string CracksNameOf(const std::string& image_path) {
  return std::filesystem::path(image_path).stem().string() + "_cracks.json";
}

nlohmann::ordered_json DetectionToJson(const DetectionResult& r, const std::string& image,
                                       const DetectorOptions& o) {
  nlohmann::ordered_json cracks = nlohmann::ordered_json::array();
  for (const CrackDetection& c : r.cracks) {
    nlohmann::ordered_json pts = nlohmann::ordered_json::array();
    for (const Vec2& p : c.polyline) pts.push_back({p.x(), p.y()});
    cracks.push_back({{"polyline", pts},
                      {"length_px", c.length_px},
                      {"width_px", c.width_px},
                      {"contrast", c.contrast}});
  }
  return {{"image", image},
          {"width", r.width},
          {"height", r.height},
          {"detector", DetectorOptionsToJson(o)},
          {"cracks", cracks}};
}

std::vector<int> DetectPhotos(const std::vector<std::string>& images, const std::string& out_dir,
                              const DetectorOptions& o) {
  CrackDetector detector(o);
  std::vector<cv::Mat> grey;
  std::set<std::string> stems;
  for (const std::string& path : images) {
    cv::Mat m = cv::imread(path, cv::IMREAD_GRAYSCALE);
    if (m.empty()) {
      throw InputError(fmt::format("{}: cannot be read as an image", path));
    }
    if (!stems.insert(std::filesystem::path(path).stem().string()).second) {
      throw InputError(
          fmt::format("{}: another image has the same file name; its outputs "
                      "would overwrite each other",
                      path));
    }
    grey.push_back(m.isContinuous() ? m : m.clone());
  }
  std::filesystem::create_directories(out_dir);
  std::vector<int> found;
  const std::filesystem::path d(out_dir);
  for (size_t i = 0; i < images.size(); ++i) {
    const cv::Mat& m = grey[i];
    const std::vector<uint8_t> pixels(m.data, m.data + m.total());
    const DetectionResult r = detector.Detect(pixels, m.cols, m.rows, {});
    WriteFileAtomic((d / MaskNameOf(images[i])).string(),
                    EncodePng(r.mask.data(), r.width, r.height, 1, 8));
    WriteFileAtomic((d / CracksNameOf(images[i])).string(),
                    DumpPretty(DetectionToJson(r, images[i], o)));
    found.push_back(static_cast<int>(r.cracks.size()));
  }
  return found;
}

}  // namespace asip
