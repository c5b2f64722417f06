// Free-region tracing and outline simplification on occupancy rasters (see raster_outline.h).
#include "formats/raster_outline.h"

#include <fmt/format.h>

#include <algorithm>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "geometry/polygon.h"

namespace asip {
namespace {

Polyline2 ToPolyline(const std::vector<cv::Point>& c) {
  Polyline2 p;
  p.reserve(c.size());
  for (const cv::Point& q : c) p.emplace_back(q.x, q.y);
  return p;
}

struct Box2 {
  Vec2 lo, hi;
  bool Overlaps(const Box2& o) const {
    return lo.x() <= o.hi.x() && o.lo.x() <= hi.x() && lo.y() <= o.hi.y() && o.lo.y() <= hi.y();
  }
};

Box2 BoxOf(const Polyline2& p) {
  const auto [lo, hi] = Bounds(p);
  return {lo, hi};
}

// True when an edge of a crosses or touches an edge of b (both closed polygons).
bool EdgesMeet(const Polyline2& a, const Polyline2& b) {
  for (size_t i = 0; i < a.size(); ++i) {
    const Vec2& p = a[i];
    const Vec2& q = a[(i + 1) % a.size()];
    const Box2 e{p.cwiseMin(q), p.cwiseMax(q)};
    for (size_t j = 0; j < b.size(); ++j) {
      const Vec2& r = b[j];
      const Vec2& s = b[(j + 1) % b.size()];
      if (!e.Overlaps({r.cwiseMin(s), r.cwiseMax(s)})) continue;
      if (SegmentsIntersect(p, q, r, s)) return true;
    }
  }
  return false;
}

// Fewest pixels of a free region whose outline is traced.
constexpr int kMinRegionPixels = 4;

bool IsSimple(const Polyline2& p) {
  return p.size() >= 3 && std::abs(SignedArea(p)) > 1e-9 && !FindSelfIntersection(p, true);
}

// Simplifications from coarse to exact; the first that passes `ok` wins.
std::optional<Polyline2> FirstValid(const Polyline2& raw, double tolerance, const auto& ok) {
  for (double t : {tolerance, 0.5 * tolerance, 0.25 * tolerance, 0.01}) {
    Polyline2 s = SimplifyClosed(raw, t);
    if (IsSimple(s) && ok(s)) return s;
    if (t <= 0.01) break;
  }
  return std::nullopt;
}

// Solid specks of fewer than min_area_px pixels become free, unless they touch the frame of
// `free`; returns how many it removed.
int FillSpecks(int min_area_px, cv::Mat& free) {
  cv::Mat solid = free == 0, labels, stats, centroids;
  const int n_solid = cv::connectedComponentsWithStats(solid, labels, stats, centroids, 8, CV_32S);
  std::vector<uint8_t> speck(n_solid, 0);
  int dropped = 0;
  for (int k = 1; k < n_solid; ++k) {
    const int x = stats.at<int>(k, cv::CC_STAT_LEFT), y = stats.at<int>(k, cv::CC_STAT_TOP);
    const int w = stats.at<int>(k, cv::CC_STAT_WIDTH), h = stats.at<int>(k, cv::CC_STAT_HEIGHT);
    const bool frame = x == 0 || y == 0 || x + w == free.cols || y + h == free.rows;
    if (!frame && stats.at<int>(k, cv::CC_STAT_AREA) < min_area_px) {
      speck[k] = 1;
      ++dropped;
    }
  }
  for (int r = 0; r < free.rows; ++r) {
    for (int c = 0; c < free.cols; ++c) {
      if (speck[labels.at<int>(r, c)]) free.at<uint8_t>(r, c) = 255;
    }
  }
  return dropped;
}

// Passages narrower than min_passage_px are filled (a square keeps axis-aligned corners).
void FillPassages(int min_passage_px, cv::Mat& free) {
  if (min_passage_px < 2) return;
  const cv::Mat kernel =
      cv::getStructuringElement(cv::MORPH_RECT, cv::Size(min_passage_px, min_passage_px));
  cv::morphologyEx(free, free, cv::MORPH_OPEN, kernel, cv::Point(-1, -1), 1, cv::BORDER_CONSTANT,
                   cv::Scalar(0));
}

// The free component of `free` holding the seed (given in unframed pixels), or the largest
// one: its mask and its pixel count. Throws std::runtime_error when there is none.
cv::Mat PickFreeComponent(const cv::Mat& free, std::optional<cv::Point> seed,
                          const cv::Point& shift, int* pixels) {
  cv::Mat labels, stats, centroids;
  const int n_free = cv::connectedComponentsWithStats(free, labels, stats, centroids, 8, CV_32S);
  int pick = -1;
  if (seed) {
    const cv::Point s = *seed + shift;
    if (s.x < 0 || s.y < 0 || s.x >= free.cols || s.y >= free.rows) {
      throw std::runtime_error("outside the map image");
    }
    pick = labels.at<int>(s);
    if (pick == 0) throw std::runtime_error("not in free space of the map");
  } else {
    int best = 0;
    for (int k = 1; k < n_free; ++k) {
      if (stats.at<int>(k, cv::CC_STAT_AREA) > best) {
        best = stats.at<int>(k, cv::CC_STAT_AREA);
        pick = k;
      }
    }
    if (pick < 0) throw std::runtime_error("the map has no free cells");
  }
  *pixels = stats.at<int>(pick, cv::CC_STAT_AREA);
  return labels == pick;
}

// Index of the longest outer contour, throwing std::runtime_error when there is none.
int OuterContour(const std::vector<std::vector<cv::Point>>& contours,
                 const std::vector<cv::Vec4i>& hierarchy) {
  int outer = -1;
  for (size_t i = 0; i < contours.size(); ++i) {
    if (hierarchy[i][3] < 0 && (outer < 0 || contours[i].size() > contours[outer].size())) {
      outer = static_cast<int>(i);
    }
  }
  if (outer < 0) throw std::runtime_error("the free region has no outline");
  return outer;
}

// Holes: the child contours of `outer`, biggest first so that they win any conflict, each
// simplified as far as it stays simple, inside region->outer and apart from the holes kept.
void AddHoles(const std::vector<std::vector<cv::Point>>& contours,
              const std::vector<cv::Vec4i>& hierarchy, int outer, double tol,
              RasterRegion* region) {
  const Box2 outer_box = BoxOf(region->outer);
  std::vector<int> hole_ids;
  for (int h = hierarchy[outer][2]; h >= 0; h = hierarchy[h][0]) hole_ids.push_back(h);
  std::sort(hole_ids.begin(), hole_ids.end(), [&](int a, int b) {
    return std::abs(cv::contourArea(contours[a])) > std::abs(cv::contourArea(contours[b]));
  });
  std::vector<Box2> boxes;
  for (int h : hole_ids) {
    const auto ok = [&](const Polyline2& p) {
      const Box2 box = BoxOf(p);
      if (!outer_box.Overlaps(box) || !PointInPolygon(p.front(), region->outer)) return false;
      if (EdgesMeet(p, region->outer)) return false;
      for (size_t k = 0; k < region->holes.size(); ++k) {
        if (box.Overlaps(boxes[k]) &&
            (EdgesMeet(p, region->holes[k]) || PointInPolygon(p.front(), region->holes[k]) ||
             PointInPolygon(region->holes[k].front(), p))) {
          return false;
        }
      }
      return true;
    };
    // A blob wholly inside an outline already kept is solid anyway.
    const Polyline2 raw = ToPolyline(contours[h]);
    bool covered = false;
    for (size_t k = 0; k < region->holes.size() && !covered; ++k) {
      covered = BoxOf(raw).Overlaps(boxes[k]) && !EdgesMeet(raw, region->holes[k]) &&
                PointInPolygon(raw.front(), region->holes[k]);
    }
    if (covered) continue;
    if (auto hole = FirstValid(raw, tol, ok)) {
      boxes.push_back(BoxOf(*hole));
      region->holes.push_back(std::move(*hole));
    } else {
      ++region->dropped_holes;
    }
  }
}

}  // namespace

Polyline2 SimplifyClosed(const Polyline2& poly, double tolerance) {
  if (poly.size() <= 3) return poly;
  std::vector<cv::Point2f> in, out;
  in.reserve(poly.size());
  for (const Vec2& p : poly) in.emplace_back(static_cast<float>(p.x()), static_cast<float>(p.y()));
  cv::approxPolyDP(in, out, std::max(tolerance, 1e-6), true);
  if (out.size() < 3) return poly;
  Polyline2 r;
  r.reserve(out.size());
  for (const cv::Point2f& p : out) r.emplace_back(p.x, p.y);
  return r;
}

RasterRegion TraceFreeRegion(const cv::Mat& free_mask, std::optional<cv::Point> seed,
                             const RasterOutlineOptions& options) {
  CV_Assert(free_mask.type() == CV_8U);
  RasterRegion region;
  // One pixel of solid frame so that the region never touches the raster's edge.
  cv::Mat free;
  cv::copyMakeBorder(free_mask != 0, free, 1, 1, 1, 1, cv::BORDER_CONSTANT, cv::Scalar(0));
  const cv::Point shift(1, 1);
  region.dropped_specks = FillSpecks(options.min_blob_area_px, free);
  FillPassages(options.min_passage_px, free);
  const cv::Mat mask = PickFreeComponent(free, seed, shift, &region.free_pixels);
  cv::Mat dist;
  cv::distanceTransform(mask, dist, cv::DIST_L2, 3);
  cv::minMaxLoc(dist, nullptr, nullptr, nullptr, &region.deepest);
  region.deepest -= shift;
  std::vector<std::vector<cv::Point>> contours;
  std::vector<cv::Vec4i> hierarchy;
  cv::findContours(mask, contours, hierarchy, cv::RETR_CCOMP, cv::CHAIN_APPROX_NONE, -shift);
  const int outer = OuterContour(contours, hierarchy);
  const double tol = options.simplify_tolerance_px;
  const auto outline =
      FirstValid(ToPolyline(contours[outer]), tol, [](const Polyline2&) { return true; });
  if (!outline || region.free_pixels < kMinRegionPixels) {
    throw std::runtime_error("the free region is too thin to give a simple outline");
  }
  region.outer = *outline;
  AddHoles(contours, hierarchy, outer, tol, &region);
  return region;
}

}  // namespace asip
