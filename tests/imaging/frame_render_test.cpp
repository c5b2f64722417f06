// The frame renderer against hand-computed pinhole projections: a camera 4 m in front of a
// wall of a plain room sees the wall at a constant optical depth, the floor below the row where
// rays reach z = 0 at the wall, and a crack at the pixels ProjectPoint gives, as dark as its
// width over the pixel footprint.
#include "imaging/frame_render.h"

#include <gtest/gtest.h>

#include <cmath>

#include "testing/scenes.h"

namespace asip {
namespace {

// 10 x 8 room, 3 m high; the camera at (5, 4, 1.5) looks at the wall y = 0 (face 0).
struct WallView {
  Scene scene = test::RectRoom(10, 8);
  CameraPose pose;
  Intrinsics k;
  WallView() {
    pose.p = Vec3(5, 4, 1.5);
    pose.yaw = -kPi / 2;
    CameraModel c;
    c.image_width_px = 320;
    c.image_height_px = 180;
    k = IntrinsicsOf(c);
  }
};

FrameRenderOptions Plain() {
  FrameRenderOptions o;
  o.noise_std = 0;
  o.texture_contrast = 0;
  return o;
}

TEST(Pinhole, IntrinsicsProjectionAndLiftingByHand) {
  const WallView s;
  EXPECT_NEAR(s.k.fx, 160 / std::tan(DegToRad(43.5)), 1e-9);
  EXPECT_NEAR(s.k.fy, 90 / std::tan(DegToRad(29.0)), 1e-9);
  // Facing -y, the image's right is -x: a point 0.2 m toward +x is left of the centre.
  const auto uvd = ProjectPoint(s.k, s.pose, Vec3(5.2, 0, 1.0));
  ASSERT_TRUE(uvd.has_value());
  EXPECT_NEAR(uvd->x(), 160 - s.k.fx * 0.2 / 4, 1e-9);
  EXPECT_NEAR(uvd->y(), 90 + s.k.fy * 0.5 / 4, 1e-9);
  EXPECT_NEAR(uvd->z(), 4.0, 1e-12);
  const Vec3 q = LiftPixel(s.k, s.pose, uvd->x(), uvd->y(), uvd->z());
  EXPECT_NEAR((q - Vec3(5.2, 0, 1.0)).norm(), 0.0, 1e-12);
  EXPECT_FALSE(ProjectPoint(s.k, s.pose, Vec3(5, 6, 1.5)).has_value());  // behind
}

TEST(FrameRender, DepthAndSurfaceMatchTheProjection) {
  const WallView s;
  const RenderWorld world(s.scene);
  const Frame f = RenderFrame(world, s.k, s.pose, Plain(), 0);
  // The floor meets the wall at v = cy + fy * 1.5 / 4, the ceiling at cy - fy * 1.5 / 4.
  const double v_floor = s.k.cy + s.k.fy * 1.5 / 4, v_ceil = s.k.cy - s.k.fy * 1.5 / 4;
  for (int j = 0; j < s.k.height; ++j) {
    for (int i = 0; i < s.k.width; i += 7) {
      const size_t px = static_cast<size_t>(j) * s.k.width + i;
      const double v = j + 0.5;
      if (v < v_floor - 1e-9 && v > v_ceil + 1e-9) {
        EXPECT_EQ(f.surface[px], 1) << i << "," << j;  // face 0
        EXPECT_NEAR(f.depth[px], 4.0, 1e-5);
      } else if (v > v_floor + 1e-9) {
        EXPECT_EQ(f.surface[px], kSurfaceFloor) << i << "," << j;
        EXPECT_NEAR(f.depth[px], 1.5 / ((v - s.k.cy) / s.k.fy), 1e-4);  // z = 0 plane
      } else if (v < v_ceil - 1e-9) {
        EXPECT_EQ(f.surface[px], kSurfaceCeiling) << i << "," << j;
      }
    }
  }
}

TEST(FrameRender, CrackIsDrawnAtItsTrueWidth) {
  WallView s;
  // A vertical crack 2 mm wide at x = 5.3 on the wall, seen 4 m away: a pixel spans
  // 4 / fx = 17.7 mm, so the crack darkens about 2 / 17.7 of one column (or two).
  s.scene.defects.push_back({{Vec3(5.3, 0, 1.0), Vec3(5.3, 0, 2.0)}, 2.0});
  const RenderWorld world(s.scene);
  const FrameRenderOptions o = Plain();
  const Frame f = RenderFrame(world, s.k, s.pose, o, 0);
  const Frame bare = RenderFrame(RenderWorld(test::RectRoom(10, 8)), s.k, s.pose, o, 0);
  const auto uvd = ProjectPoint(s.k, s.pose, Vec3(5.3, 0, 1.5));
  const int row = static_cast<int>(uvd->y());
  double lost = 0.0;  // the share of one pixel's light the crack takes, summed over the row
  int darkest = -1;
  double most = 0.0;
  for (int i = 0; i < s.k.width; ++i) {
    const size_t px = static_cast<size_t>(row) * s.k.width + i;
    const double d = static_cast<double>(bare.rgb[3 * px + 1]) - f.rgb[3 * px + 1];
    if (d > most) {
      most = d;
      darkest = i;
    }
    lost += d / bare.rgb[3 * px + 1];
  }
  EXPECT_EQ(darkest, static_cast<int>(uvd->x()));
  const double g = (Vec3(5.3, 0, 1.5) - s.pose.p).norm() / s.k.fx;  // footprint at its range
  // Up to the 8-bit rounding of the one or two pixels it darkens (0.5 / 120 each).
  EXPECT_NEAR(lost / o.crack_darkness, 0.002 / g, 0.01);
}

}  // namespace
}  // namespace asip
