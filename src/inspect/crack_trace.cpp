// Post-processing shared by the crack detectors (see crack_trace.h).
#include "inspect/crack_trace.h"

#include <algorithm>
#include <opencv2/imgproc.hpp>

namespace asip {
namespace {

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

void TraceCracks(const cv::Mat& candidates, const cv::Mat& seeds, const cv::Mat& rel,
                 const std::vector<int>& regions, const DetectorOptions& o, DetectionResult* out) {
  const int w = candidates.cols, h = candidates.rows;
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(candidates, labels, stats, centroids, 8, CV_32S);
  std::vector<uint8_t> seeded(n, 0);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      if (seeds.at<uint8_t>(y, x)) seeded[labels.at<int>(y, x)] = 1;
    }
  }
  for (int l = 1; l < n; ++l) {
    if (!seeded[l]) continue;
    const cv::Rect box(stats.at<int>(l, cv::CC_STAT_LEFT), stats.at<int>(l, cv::CC_STAT_TOP),
                       stats.at<int>(l, cv::CC_STAT_WIDTH), stats.at<int>(l, cv::CC_STAT_HEIGHT));
    if (std::max(box.width, box.height) < o.min_length_px * 0.7) continue;  // too short anyway
    AddComponent(labels, l, box, rel, regions, w, o, out);
  }
}

}  // namespace asip
