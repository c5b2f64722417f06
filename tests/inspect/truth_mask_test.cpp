// The frames' truth masks: a vertical crack of known width seen head-on covers each pixel of a
// row by the overlap of the pixel's footprint with the crack (computed here from the pinhole
// model), nothing above or below it; the 8-bit mask is 255 x that share.
#include <gtest/gtest.h>

#include <cmath>

#include "imaging/frame_render.h"
#include "inspect/inspection.h"
#include "testing/scenes.h"

namespace asip {
namespace {

TEST(TruthMask, CoverageOfAKnownCrackByHand) {
  // 10 x 8 room; the camera at (5, 4, 1.5) faces the wall y = 0; a crack 6 mm wide at x = 5.3
  // from z = 1 to 2. A pixel spans about 4 / fx = 17.7 mm there.
  Scene scene = test::RectRoom(10, 8);
  scene.defects.push_back({{Vec3(5.3, 0, 1.0), Vec3(5.3, 0, 2.0)}, 6.0});
  CameraPose pose;
  pose.p = Vec3(5, 4, 1.5);
  pose.yaw = -kPi / 2;
  CameraModel c;
  c.image_width_px = 320;
  c.image_height_px = 180;
  const Intrinsics k = IntrinsicsOf(c);
  const Frame f = RenderFrame(RenderWorld(scene), k, pose, FrameRenderOptions{}, 0);
  const std::vector<uint8_t> mask = TruthMaskOf(f);
  ASSERT_EQ(f.crack_coverage.size(), static_cast<size_t>(k.width) * k.height);
  double row_sum = 0.0;
  const int row = 90;  // through the crack's middle
  for (int j = 0; j < k.height; ++j) {
    for (int i = 0; i < k.width; ++i) {
      const size_t px = static_cast<size_t>(j) * k.width + i;
      // The pixel centre's point on the wall and its footprint (range / fx).
      const Vec3 q = LiftPixel(k, pose, i + 0.5, j + 0.5, 4.0);
      const double g = (q - pose.p).norm() / k.fx;
      double want = 0.0;
      if (q.z() >= 1.0 && q.z() <= 2.0) {
        const double d = std::abs(q.x() - 5.3);
        want = std::clamp((std::min(d + g / 2, 0.003) - std::max(d - g / 2, -0.003)) / g, 0.0, 1.0);
      } else if (q.z() < 0.98 || q.z() > 2.02) {
        want = 0.0;  // beyond the crack's ends (their round caps reach half its width)
      } else {
        continue;
      }
      EXPECT_NEAR(f.crack_coverage[px], want, 1e-5) << i << ", " << j;
      EXPECT_EQ(mask[px], static_cast<uint8_t>(255.0 * f.crack_coverage[px] + 0.5));
      if (j == row) row_sum += f.crack_coverage[px];
    }
  }
  // Summed over a row: the crack's width in pixels (the wall's pixel pitch is depth / fx).
  EXPECT_NEAR(row_sum, 0.006 / (4.0 / k.fx), 1e-3);
  EXPECT_EQ(FrameTruthName(7), "frame_0007_truth.png");
}

}  // namespace
}  // namespace asip
