// The classical crack detector (see crack_detector.h).
#include "inspect/crack_detector.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "sensing/camera.h"

namespace asip {
namespace {

// Pixels of each region away from its border and from the image's edge, as a mask (255 =
// searched); regions smaller than min_region_px are left out.
cv::Mat SearchMask(const std::vector<int>& regions, int w, int h, const DetectorOptions& o) {
  cv::Mat labels(h, w, CV_32F);
  if (regions.empty()) {
    labels.setTo(1.0f);
  } else {
    std::vector<int> count;
    for (int r : regions) {
      if (r >= static_cast<int>(count.size())) count.resize(r + 1, 0);
      if (r > 0) ++count[r];
    }
    for (int i = 0; i < w * h; ++i) {
      const int r = regions[i];
      labels.at<float>(i / w, i % w) = (r > 0 && count[r] >= o.min_region_px) ? r : 0.0f;
    }
  }
  // The smallest and largest label within region_erode_px: they differ near a border. Both
  // get their own buffers (eroding into a shallow copy of labels would erode labels itself).
  cv::Mat lo = labels, hi = labels;
  if (o.region_erode_px > 0) {
    const cv::Mat k = cv::getStructuringElement(
        cv::MORPH_RECT, cv::Size(2 * o.region_erode_px + 1, 2 * o.region_erode_px + 1));
    lo = cv::Mat();
    hi = cv::Mat();
    cv::erode(labels, lo, k, cv::Point(-1, -1), 1, cv::BORDER_REPLICATE);
    cv::dilate(labels, hi, k, cv::Point(-1, -1), 1, cv::BORDER_REPLICATE);
  }
  cv::Mat mask = (lo == hi) & (labels > 0);
  // The image's edge bounds every region too: the closing pads the image there, so a dark
  // row or column at the edge (a floor or ceiling line) reads as a valley.
  const int e = std::min({o.region_erode_px, w / 2, h / 2});
  if (e > 0) {
    mask.rowRange(0, e).setTo(0);
    mask.rowRange(h - e, h).setTo(0);
    mask.colRange(0, e).setTo(0);
    mask.colRange(w - e, w).setTo(0);
  }
  return mask;
}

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

// Black-hat (closing minus image, grey levels) of thin dark structures and its value relative
// to the closing (the surrounding brightness).
void BlackHat(const std::vector<uint8_t>& grey, int w, int h, const DetectorOptions& o,
              cv::Mat* abs, cv::Mat* rel) {
  cv::Mat img(h, w, CV_8U, const_cast<uint8_t*>(grey.data()));
  cv::Mat f;
  img.convertTo(f, CV_32F);
  if (o.blur_sigma_px > 0) cv::GaussianBlur(f, f, cv::Size(0, 0), o.blur_sigma_px);
  const cv::Mat k = cv::getStructuringElement(cv::MORPH_ELLIPSE,
                                              cv::Size(o.blackhat_kernel_px, o.blackhat_kernel_px));
  cv::Mat closed;
  cv::morphologyEx(f, closed, cv::MORPH_CLOSE, k, cv::Point(-1, -1), 1, cv::BORDER_REPLICATE);
  *abs = closed - f;
  *rel = *abs / cv::max(closed, 1.0f);
}

// The cracks of one connected component (its pixels in the bounding box `box` of `labels`).
void AddComponent(const cv::Mat& labels, int label, const cv::Rect& box, const cv::Mat& rel,
                  const std::vector<int>& regions, int w, const DetectorOptions& o,
                  DetectionResult* out) {
  std::vector<uint8_t> skel(static_cast<size_t>(box.width + 2) * (box.height + 2), 0);
  double sum_rel = 0.0;
  int area = 0;
  std::vector<int> region_votes;
  for (int y = 0; y < box.height; ++y) {
    for (int x = 0; x < box.width; ++x) {
      const int gx = box.x + x, gy = box.y + y;
      if (labels.at<int>(gy, gx) != label) continue;
      skel[static_cast<size_t>(y + 1) * (box.width + 2) + x + 1] = 1;
      sum_rel += rel.at<float>(gy, gx);
      ++area;
      const int r = regions.empty() ? 1 : regions[static_cast<size_t>(gy) * w + gx];
      if (r >= static_cast<int>(region_votes.size())) region_votes.resize(r + 1, 0);
      ++region_votes[r];
    }
  }
  std::vector<uint8_t> thin = skel;
  ThinBinary(&thin, box.width + 2, box.height + 2);
  const auto lines =
      SkeletonPolylines(thin, box.width + 2, box.height + 2, o.min_length_px, o.simplify_px);
  double length = 0.0;
  for (const auto& l : lines) {
    for (size_t i = 1; i < l.size(); ++i) length += (l[i] - l[i - 1]).norm();
  }
  if (lines.empty() || length < o.min_length_px) return;
  const double mean_width = area / length;
  if (mean_width > o.max_width_px || length / mean_width < o.min_elongation) return;
  const int region = static_cast<int>(std::max_element(region_votes.begin(), region_votes.end()) -
                                      region_votes.begin());
  for (const auto& l : lines) {
    CrackDetection d;
    for (const Vec2& p : l) d.polyline.emplace_back(p.x() - 1 + box.x, p.y() - 1 + box.y);
    for (size_t i = 1; i < l.size(); ++i) d.length_px += (l[i] - l[i - 1]).norm();
    d.region = region;
    d.pixels = area;
    d.width_px = sum_rel / o.crack_absorption / length;
    d.contrast = sum_rel / area;
    out->cracks.push_back(std::move(d));
  }
  for (int y = 0; y < box.height; ++y) {
    for (int x = 0; x < box.width; ++x) {
      if (labels.at<int>(box.y + y, box.x + x) == label) {
        out->mask[static_cast<size_t>(box.y + y) * w + box.x + x] = 255;
      }
    }
  }
}

}  // namespace

void CheckDetectorOptions(const DetectorOptions& o) {
  auto range = [](const char* key, double v, double lo, double hi) {
    if (!(v >= lo && v <= hi)) {
      throw std::runtime_error(fmt::format("{}: {} is not in [{}, {}]", key, v, lo, hi));
    }
  };
  if (o.detector != "classical") {
    throw std::runtime_error(
        fmt::format("detector: unknown detector '{}' (one of: classical)", o.detector));
  }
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

DetectionResult DetectCracks(const std::vector<uint8_t>& grey, int w, int h,
                             const std::vector<int>& regions, const DetectorOptions& o) {
  CheckDetectorOptions(o);
  DetectionResult out;
  out.width = w;
  out.height = h;
  out.mask.assign(static_cast<size_t>(w) * h, 0);
  const cv::Mat search = SearchMask(regions, w, h, o);
  cv::Mat abs, rel;
  BlackHat(grey, w, h, o, &abs, &rel);
  // A crack is darker than its surroundings by a share of their brightness (contrast) and by
  // more than the noise: noise_factor robust stds of the black-hat above its median.
  const auto [med, sigma] = RobustStats(abs, search);
  const float strong_abs = static_cast<float>(med + o.noise_factor * sigma);
  const float weak_abs = static_cast<float>(med + 0.5 * o.noise_factor * sigma);
  const cv::Mat weak_mask = (rel >= o.weak_contrast) & (abs >= weak_abs) & search;
  const cv::Mat strong_mask = (rel >= o.strong_contrast) & (abs >= strong_abs) & search;
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(weak_mask, labels, stats, centroids, 8, CV_32S);
  std::vector<uint8_t> seeded(n, 0);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      if (strong_mask.at<uint8_t>(y, x)) seeded[labels.at<int>(y, x)] = 1;
    }
  }
  for (int l = 1; l < n; ++l) {
    if (!seeded[l]) continue;
    const cv::Rect box(stats.at<int>(l, cv::CC_STAT_LEFT), stats.at<int>(l, cv::CC_STAT_TOP),
                       stats.at<int>(l, cv::CC_STAT_WIDTH), stats.at<int>(l, cv::CC_STAT_HEIGHT));
    if (std::max(box.width, box.height) < o.min_length_px * 0.7) continue;  // too short anyway
    AddComponent(labels, l, box, rel, regions, w, o, &out);
  }
  return out;
}

}  // namespace asip
