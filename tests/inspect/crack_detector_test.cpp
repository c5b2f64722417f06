// The classical detector on synthetic images of known content: a dark line of known width on a
// noisy grey background is found where it is, as long as it is, about as wide; noise alone and
// a brightness step give nothing; a region map confines the search.
#include "inspect/crack_detector.h"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <random>

#include "testing/errors.h"

namespace asip {
namespace {

constexpr int kW = 400, kH = 300;

// Grey 150 with Gaussian noise (std 2, fixed seed) and, when width_px > 0, a vertical line from
// row 50 to 250 at x = 200.5 darkened by 80 % times its coverage of each pixel.
std::vector<uint8_t> LineImage(double width_px, uint64_t seed = 1) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, 2.0);
  std::vector<uint8_t> img(kW * kH);
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      double cov = 0.0;
      if (width_px > 0 && y >= 50 && y < 250) {
        const double lo = 200.5 - width_px / 2, hi = 200.5 + width_px / 2;
        cov = std::clamp(std::min<double>(x + 1, hi) - std::max<double>(x, lo), 0.0, 1.0);
      }
      img[y * kW + x] = static_cast<uint8_t>(std::lround(150 * (1 - 0.8 * cov) + noise(rng)));
    }
  }
  return img;
}

TEST(CrackDetector, FindsALineOfKnownWidth) {
  for (double width : {0.5, 1.0, 3.0}) {
    const DetectionResult r = DetectCracks(LineImage(width), kW, kH, {}, DetectorOptions{});
    ASSERT_EQ(r.cracks.size(), 1u) << width;
    const CrackDetection& c = r.cracks[0];
    for (const Vec2& p : c.polyline) EXPECT_NEAR(p.x(), 200.5, 1.01) << width;
    EXPECT_NEAR(c.length_px, 200, 12) << width;
    EXPECT_NEAR(c.width_px, width, 0.35 * width) << width;
    EXPECT_EQ(c.region, 1);
    EXPECT_EQ(r.mask[150 * kW + 200], 255);
    EXPECT_EQ(r.mask[20 * kW + 200], 0);
  }
}

TEST(CrackDetector, NoiseAndABrightnessStepAreNotCracks) {
  EXPECT_TRUE(DetectCracks(LineImage(0), kW, kH, {}, DetectorOptions{}).cracks.empty());
  std::vector<uint8_t> step = LineImage(0, 2);
  for (int y = 0; y < kH; ++y) {
    for (int x = 200; x < kW; ++x) step[y * kW + x] = static_cast<uint8_t>(step[y * kW + x] - 60);
  }
  EXPECT_TRUE(DetectCracks(step, kW, kH, {}, DetectorOptions{}).cracks.empty());
}

TEST(CrackDetector, SearchesOnlyInsideRegions) {
  // The line lies in region 0 (not searched) when the left half is region 1 alone.
  std::vector<int> regions(kW * kH, 0);
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < 150; ++x) regions[y * kW + x] = 1;
  }
  EXPECT_TRUE(DetectCracks(LineImage(2.0), kW, kH, regions, DetectorOptions{}).cracks.empty());
  for (int y = 0; y < kH; ++y) {
    for (int x = 150; x < kW; ++x) regions[y * kW + x] = 2;
  }
  const DetectionResult r = DetectCracks(LineImage(2.0), kW, kH, regions, DetectorOptions{});
  ASSERT_EQ(r.cracks.size(), 1u);
  EXPECT_EQ(r.cracks[0].region, 2);
}

TEST(CrackDetector, LeavesOutEachRegionsBorder) {
  // The line (x = 199.5..201.5, its blurred response a pixel or two wider) lies in region 2,
  // x >= border: 16 px beyond region_erode_px it is found; within region_erode_px of the
  // border it is not searched.
  const DetectorOptions o;
  for (int border : {200 - o.region_erode_px + 4, 200 - o.region_erode_px - 8}) {
    std::vector<int> regions(kW * kH, 1);
    for (int y = 0; y < kH; ++y) {
      for (int x = border; x < kW; ++x) regions[y * kW + x] = 2;
    }
    const DetectionResult r = DetectCracks(LineImage(2.0), kW, kH, regions, o);
    EXPECT_EQ(r.cracks.size(), 200 - border > o.region_erode_px ? 1u : 0u) << border;
  }
}

TEST(CrackDetector, ADarkeningIntoACornerIsNotACrack) {
  // A concave corner under the UAV's lamp, as rendered: region 1 darkens towards the corner at
  // x = 200 (120 down to 50 over 100 px), region 2 beyond it is brighter (90). The black-hat
  // sees a valley at the corner, up to a kernel's width into region 1; it is not a crack.
  std::vector<uint8_t> img = LineImage(0, 3);
  std::vector<int> regions(kW * kH, 1);
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      const double base = x >= 200 ? 90.0 : 120.0 - 70.0 * std::clamp((x - 100) / 100.0, 0.0, 1.0);
      img[y * kW + x] = static_cast<uint8_t>(std::lround(base + (img[y * kW + x] - 150.0)));
      if (x >= 200) regions[y * kW + x] = 2;
    }
  }
  EXPECT_TRUE(DetectCracks(img, kW, kH, regions, DetectorOptions{}).cracks.empty());
  // The same valley inside one region is found (the test's scene is one a detector can see).
  EXPECT_FALSE(DetectCracks(img, kW, kH, {}, DetectorOptions{}).cracks.empty());
}

TEST(CrackDetector, ADarkRowAtTheImageEdgeIsNotACrack) {
  // The floor seen in the last row under a wall (labelled the wall's region by its normal).
  std::vector<uint8_t> img = LineImage(0, 4);
  for (int x = 0; x < kW; ++x) img[(kH - 1) * kW + x] /= 2;
  EXPECT_TRUE(DetectCracks(img, kW, kH, {}, DetectorOptions{}).cracks.empty());
  EXPECT_TRUE(
      DetectCracks(img, kW, kH, std::vector<int>(kW * kH, 1), DetectorOptions{}).cracks.empty());
}

TEST(CrackDetector, SkeletonPolylinesOfABranch) {
  // A T: a horizontal bar of 41 px and a vertical stem of 20 px below its middle.
  const int w = 60, h = 40;
  std::vector<uint8_t> im(w * h, 0);
  for (int x = 10; x <= 50; ++x) im[10 * w + x] = 1;
  for (int y = 11; y <= 30; ++y) im[y * w + 30] = 1;
  const auto lines = SkeletonPolylines(im, w, h, 5.0, 0.5);
  ASSERT_EQ(lines.size(), 2u);
  // The longest path runs from a bar end down the stem (20 + 20 px plus the corner step).
  double first = 0.0;
  for (size_t i = 1; i < lines[0].size(); ++i) first += (lines[0][i] - lines[0][i - 1]).norm();
  EXPECT_NEAR(first, 40.4, 1.0);
  EXPECT_EQ(lines[1].size(), 2u);  // the rest of the bar, straight
}

TEST(CrackDetector, RefusesBadOptions) {
  DetectorOptions o;
  o.detector = "deep";
  EXPECT_EQ(test::ErrorText<std::runtime_error>([&] { CheckDetectorOptions(o); }),
            "detector: unknown detector 'deep' (one of: classical, learned, both)");
  EXPECT_EQ(test::ErrorText<std::runtime_error>([&] {
              DetectorOptionsFromJson(nlohmann::json{{"blackhat_kernel_px", 14}});
            }),
            "blackhat_kernel_px: 14 is not odd");
  EXPECT_EQ(test::ErrorText<std::runtime_error>([&] {
              DetectorOptionsFromJson(nlohmann::json{{"min_length_px", 0}});
            }),
            "min_length_px: 0 is outside [1, 100000]");
}

}  // namespace
}  // namespace asip
