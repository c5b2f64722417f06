// Arc-length polylines on an L of legs 3 m and 4 m, by hand.
#include "geometry/arc_length.h"

#include <gtest/gtest.h>

namespace asip {
namespace {

const std::vector<Vec3> kL = {{0, 0, 0}, {3, 0, 0}, {3, 4, 0}};

TEST(ArcLength, LengthsSegmentsAndPoints) {
  const std::vector<double> arc = ArcLengths(kL);
  ASSERT_EQ(arc.size(), 3u);
  EXPECT_DOUBLE_EQ(arc[1], 3.0);
  EXPECT_DOUBLE_EQ(arc[2], 7.0);
  EXPECT_EQ(SegmentAt(arc, -1.0), 0);
  EXPECT_EQ(SegmentAt(arc, 2.9), 0);
  EXPECT_EQ(SegmentAt(arc, 3.0), 1);
  EXPECT_EQ(SegmentAt(arc, 99.0), 1);  // clamped to the last segment
  EXPECT_TRUE(PointAtArc(kL, arc, 5.0).isApprox(Vec3(3, 2, 0)));
  EXPECT_TRUE(PointAtArc(kL, arc, 99.0).isApprox(Vec3(3, 4, 0)));
  EXPECT_TRUE(PointAtArc({{1, 2, 3}}, {0.0}, 5.0).isApprox(Vec3(1, 2, 3)));
}

TEST(ArcLength, ProjectionGoesForwardOnlyAndWithinReach) {
  const std::vector<double> arc = ArcLengths(kL);
  // Beside the second leg at y = 1: arc length 3 + 1.
  EXPECT_DOUBLE_EQ(ProjectForward(kL, arc, Vec3(3.5, 1, 0), 0.0, 10.0), 4.0);
  // Within reach 3.5 only: the nearest point up to there.
  EXPECT_DOUBLE_EQ(ProjectForward(kL, arc, Vec3(3.5, 1, 0), 0.0, 3.5), 3.5);
  // Near the start again after progress 5: never back.
  EXPECT_DOUBLE_EQ(ProjectForward(kL, arc, Vec3(0, 0, 0), 5.0, 10.0), 5.0);
}

}  // namespace
}  // namespace asip
