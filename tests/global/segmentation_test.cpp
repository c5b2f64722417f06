// Region-growing segmentation: straight faces are one segment each, corners split, curved
// walls split so that normals stay within the smoothness threshold of their segment's mean.
#include "global/segmentation.h"

#include <gtest/gtest.h>

#include "geometry/polygon.h"
#include "testing/scenes.h"

namespace asip {
namespace {

using test::RectRoom;

TEST(Segmentation, RectangularRoomHasOneSegmentPerWall) {
  const TargetSurface ts = BuildTargetSurface(RectRoom(10, 6), 0.1);
  const auto segs = SegmentSurface(ts);
  ASSERT_EQ(segs.size(), 4u);
  double total = 0.0;
  for (const auto& s : segs) {
    total += s.length_m;
    EXPECT_NEAR(s.max_deviation_rad, 0.0, 1e-12);
    EXPECT_NEAR(s.length_m, (std::abs(s.normal.x()) > 0.5) ? 6.0 : 10.0, 1e-9);
    // Ends on the surface, `dir` along it with the normal on its left.
    EXPECT_NEAR((s.b - s.a).norm(), s.length_m, 1e-9);
    EXPECT_NEAR(Perp(s.dir).dot(s.normal), 1.0, 1e-12);
  }
  EXPECT_NEAR(total, 32.0, 1e-9);
}

TEST(Segmentation, OpenLWallGivesFourSegments) {
  Scene s = RectRoom(10, 10);
  s.walls.push_back({{{3, 3}, {7, 3}, {7, 6}}, false, 0.2, "L"});
  const auto segs = SegmentSurface(BuildTargetSurface(s, 0.1));
  // Four boundary walls, and the outer and inner faces of each arm.
  EXPECT_EQ(segs.size(), 8u);
  int wall_segments = 0;
  for (const auto& g : segs) wall_segments += g.wall == 0;
  EXPECT_EQ(wall_segments, 4);
}

TEST(Segmentation, CircleSplitsWithinTheSmoothnessThreshold) {
  Scene s = RectRoom(10, 10);
  Polyline2 circle = ArcPoints({5, 5}, 1.5, 0.0, 2 * kPi, 0.25);
  circle.pop_back();  // the closing point repeats the first
  s.walls.push_back({circle, true, 0.0, "circle"});
  for (double smooth : {20.0, 30.0, 60.0}) {
    SegmentationOptions o;
    o.smoothness_deg = smooth;
    const auto segs = SegmentSurface(BuildTargetSurface(s, 0.1), o);
    int circle_segments = 0;
    double length = 0.0;
    for (const auto& g : segs) {
      if (g.wall != 0) continue;
      ++circle_segments;
      length += g.length_m;
      EXPECT_LE(g.max_deviation_rad, DegToRad(smooth) + 1e-9) << "smoothness " << smooth;
    }
    // The circle's faces turn by 360 / 38 = 9.5 degrees each (chords of 0.25 m at r = 1.5):
    // a segment's normals span at most `smooth`, so it holds at most smooth / 9.5 + 1 faces.
    const double face_deg = 360.0 / 38.0;
    EXPECT_GE(circle_segments, static_cast<int>(std::floor(360.0 / (smooth + face_deg))));
    EXPECT_NEAR(length, PolylineLength(circle, true), 0.2);  // all of it, but cut-off corners
  }
}

}  // namespace
}  // namespace asip
