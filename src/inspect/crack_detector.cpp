// The crack detectors: classical, learned, both (see crack_detector.h).
#include "inspect/crack_detector.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "inspect/crack_trace.h"
#include "inspect/learned_detector.h"
#include "sensing/camera.h"

namespace asip {
namespace {

// Median and robust std (1.4826 MAD) of the searched pixels' values, every 3rd pixel.
std::pair<double, double> RobustStats(const cv::Mat& v, const cv::Mat& mask) {
  std::vector<float> s;
  for (int y = 0; y < v.rows; y += 3) {
    for (int x = 0; x < v.cols; x += 3) {
      if (mask.at<uint8_t>(y, x)) s.push_back(v.at<float>(y, x));
    }
  }
  if (s.empty()) return {0.0, 0.0};
  auto median = [](std::vector<float>& a) {
    std::nth_element(a.begin(), a.begin() + a.size() / 2, a.end());
    return static_cast<double>(a[a.size() / 2]);
  };
  const double med = median(s);
  for (float& x : s) x = static_cast<float>(std::abs(x - med));
  return {med, 1.4826 * median(s)};
}

}  // namespace

void CheckDetectorOptions(const DetectorOptions& o) {
  auto range = [](const char* key, double v, double lo, double hi) {
    if (!(v >= lo && v <= hi)) {
      throw std::runtime_error(fmt::format("{}: {} is not in [{}, {}]", key, v, lo, hi));
    }
  };
  if (o.detector != "classical" && o.detector != "learned" && o.detector != "both") {
    throw std::runtime_error(fmt::format(
        "detector: unknown detector '{}' (one of: classical, learned, both)", o.detector));
  }
  if (!(o.probability_threshold > 0 && o.probability_threshold < 1)) {
    throw std::runtime_error(
        fmt::format("probability_threshold: {} is not in (0, 1)", o.probability_threshold));
  }
  range("tile_px", o.tile_px, 32, 4096);
  if (o.tile_px % 32 != 0) {
    throw std::runtime_error(fmt::format("tile_px: {} is not a multiple of 32", o.tile_px));
  }
  range("tile_overlap_px", o.tile_overlap_px, 0, o.tile_px / 4);
  range("blur_sigma_px", o.blur_sigma_px, 0, 20);
  range("blackhat_kernel_px", o.blackhat_kernel_px, 3, 99);
  if (o.blackhat_kernel_px % 2 == 0) {
    throw std::runtime_error(
        fmt::format("blackhat_kernel_px: {} is not odd", o.blackhat_kernel_px));
  }
  range("strong_contrast", o.strong_contrast, 1e-4, 1);
  range("weak_contrast", o.weak_contrast, 1e-4, o.strong_contrast);
  range("noise_factor", o.noise_factor, 0, 100);
  range("min_length_px", o.min_length_px, 1, 1e5);
  range("min_elongation", o.min_elongation, 0, 1e5);
  range("max_width_px", o.max_width_px, 0.1, 1e4);
  range("simplify_px", o.simplify_px, 0, 100);
  range("crack_absorption", o.crack_absorption, 1e-3, 1);
  range("region_erode_px", o.region_erode_px, 0, 100);
  range("min_region_px", o.min_region_px, 0, 1e9);
}

nlohmann::ordered_json DetectorOptionsToJson(const DetectorOptions& o) {
  return {{"detector", o.detector},
          {"model", o.model},
          {"probability_threshold", o.probability_threshold},
          {"tile_px", o.tile_px},
          {"tile_overlap_px", o.tile_overlap_px},
          {"blur_sigma_px", o.blur_sigma_px},
          {"blackhat_kernel_px", o.blackhat_kernel_px},
          {"strong_contrast", o.strong_contrast},
          {"weak_contrast", o.weak_contrast},
          {"noise_factor", o.noise_factor},
          {"min_length_px", o.min_length_px},
          {"min_elongation", o.min_elongation},
          {"max_width_px", o.max_width_px},
          {"simplify_px", o.simplify_px},
          {"crack_absorption", o.crack_absorption},
          {"region_erode_px", o.region_erode_px},
          {"min_region_px", o.min_region_px}};
}

DetectorOptions DetectorOptionsFromJson(const nlohmann::json& j, const DetectorOptions& base) {
  using sensing_internal::ReadJsonInt;
  using sensing_internal::ReadJsonNumber;
  DetectorOptions o = base;
  if (j.contains("detector")) {
    if (!j.at("detector").is_string()) throw std::runtime_error("detector: not a string");
    o.detector = j.at("detector").get<std::string>();
  }
  if (j.contains("model")) {
    if (!j.at("model").is_string()) throw std::runtime_error("model: not a string");
    o.model = j.at("model").get<std::string>();
  }
  ReadJsonNumber(j, "probability_threshold", 0, 1, &o.probability_threshold);
  ReadJsonInt(j, "tile_px", 32, 4096, &o.tile_px);
  ReadJsonInt(j, "tile_overlap_px", 0, 1024, &o.tile_overlap_px);
  ReadJsonNumber(j, "blur_sigma_px", 0, 20, &o.blur_sigma_px);
  ReadJsonInt(j, "blackhat_kernel_px", 3, 99, &o.blackhat_kernel_px);
  ReadJsonNumber(j, "strong_contrast", 1e-4, 1, &o.strong_contrast);
  ReadJsonNumber(j, "weak_contrast", 1e-4, 1, &o.weak_contrast);
  ReadJsonNumber(j, "noise_factor", 0, 100, &o.noise_factor);
  ReadJsonNumber(j, "min_length_px", 1, 1e5, &o.min_length_px);
  ReadJsonNumber(j, "min_elongation", 0, 1e5, &o.min_elongation);
  ReadJsonNumber(j, "max_width_px", 0.1, 1e4, &o.max_width_px);
  ReadJsonNumber(j, "simplify_px", 0, 100, &o.simplify_px);
  ReadJsonNumber(j, "crack_absorption", 1e-3, 1, &o.crack_absorption);
  ReadJsonInt(j, "region_erode_px", 0, 100, &o.region_erode_px);
  ReadJsonInt(j, "min_region_px", 0, 1000000000, &o.min_region_px);
  CheckDetectorOptions(o);
  return o;
}

CrackDetector::CrackDetector(const DetectorOptions& o) : options_(o) {
  CheckDetectorOptions(o);
  if (o.detector != "classical") {
    model_ = std::make_unique<LearnedModel>(o.model.empty() ? DefaultModelPath() : o.model,
                                            o.tile_px, o.tile_overlap_px);
  }
}

CrackDetector::~CrackDetector() = default;

DetectionResult CrackDetector::Detect(const std::vector<uint8_t>& grey, int w, int h,
                                      const std::vector<int>& regions) {
  const DetectorOptions& o = options_;
  DetectionResult out;
  out.width = w;
  out.height = h;
  out.mask.assign(static_cast<size_t>(w) * h, 0);
  const cv::Mat search = SearchMask(regions, w, h, o);
  cv::Mat abs, rel;
  BlackHat(grey, w, h, o, &abs, &rel);
  cv::Mat candidates = cv::Mat::zeros(h, w, CV_8U), seeds = cv::Mat::zeros(h, w, CV_8U);
  if (o.detector != "learned") {
    // A crack is darker than its surroundings by a share of their brightness (contrast) and
    // by more than the noise: noise_factor robust stds of the black-hat above its median.
    const auto [med, sigma] = RobustStats(abs, search);
    const float strong_abs = static_cast<float>(med + o.noise_factor * sigma);
    const float weak_abs = static_cast<float>(med + 0.5 * o.noise_factor * sigma);
    candidates = (rel >= o.weak_contrast) & (abs >= weak_abs) & search;
    seeds = (rel >= o.strong_contrast) & (abs >= strong_abs) & search;
  }
  if (model_) {
    const auto t0 = std::chrono::steady_clock::now();
    const cv::Mat prob = model_->Probabilities(grey, w, h, search);
    out.model_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    // The learned mask is its own seed: every component above the threshold may be a crack.
    const cv::Mat learned = (prob >= o.probability_threshold) & search;
    candidates |= learned;
    seeds |= learned;
  }
  TraceCracks(candidates, seeds, rel, regions, o, &out);
  return out;
}

DetectionResult DetectCracks(const std::vector<uint8_t>& grey, int w, int h,
                             const std::vector<int>& regions, const DetectorOptions& o) {
  CrackDetector detector(o);
  return detector.Detect(grey, w, h, regions);
}

}  // namespace asip
