// Tests of the grid-accelerated line-of-sight queries against brute force.
#include "geometry/occlusion_index.h"

#include <gtest/gtest.h>

#include <random>

#include "geometry/polygon.h"

namespace asip {
namespace {

TEST(OcclusionIndex, AgreesWithBruteForceOnRandomSegments) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 30.0), d(-1.5, 1.5);
  std::vector<Segment2> walls;
  for (int i = 0; i < 300; ++i) {
    const Vec2 a(u(rng), u(rng));
    walls.push_back({a, a + Vec2(d(rng), d(rng))});
  }
  const OcclusionIndex index(walls, {});
  int blocked = 0;
  for (int k = 0; k < 5000; ++k) {
    const Vec2 a(u(rng), u(rng));
    const Vec2 b = a + Vec2(d(rng), d(rng)) * 3.0;
    bool brute = false;
    for (const auto& w : walls) brute |= SegmentsIntersect(a, b, w.a, w.b);
    ASSERT_EQ(index.WallsBlock(a, b), brute) << "query " << k;
    blocked += brute;
  }
  EXPECT_GT(blocked, 100);  // the sample exercises both outcomes
  EXPECT_LT(blocked, 4900);
}

TEST(OcclusionIndex, RaysThroughGridCornersAreNotMissed) {
  // A short wall around the grid corner (5, 5) (the second wall puts the grid origin at
  // (-1, -1), so corners are at whole metres), crossed by a diagonal through the corners.
  const OcclusionIndex index({{{4.95, 5.05}, {5.05, 4.95}}, {{0, 0}, {0, 0.5}}}, {}, 1.0);
  EXPECT_TRUE(index.WallsBlock({0.5, 0.5}, {9.5, 9.5}));
  EXPECT_FALSE(index.WallsBlock({0.0, 1.0}, {9.0, 10.0}));
}

TEST(OcclusionIndex, BoxBlocksOnlyBetweenItsHeights) {
  const OcclusionIndex index({}, {{Vec3(2, -1, 0), Vec3(3, 1, 1.0)}});
  EXPECT_TRUE(index.Blocked({0, 0, 0.5}, {5, 0, 0.5}));
  EXPECT_FALSE(index.Blocked({0, 0, 1.5}, {5, 0, 1.5}));    // passes over it
  EXPECT_TRUE(index.Blocked({0, 0, 1.5}, {5, 0, 0.0}));     // descends through it
  EXPECT_FALSE(index.Blocked({0, 2, 0.5}, {5, 2, 0.5}));    // beside it
  EXPECT_FALSE(index.Blocked({0, 0, 0.5}, {1.9, 0, 0.5}));  // stops short
}

TEST(ClipSegmentToRect, HandComputedInterval) {
  double t0, t1;
  ASSERT_TRUE(ClipSegmentToRect({0, 0}, {10, 0}, {2, -1}, {3, 1}, &t0, &t1));
  EXPECT_DOUBLE_EQ(t0, 0.2);
  EXPECT_DOUBLE_EQ(t1, 0.3);
  EXPECT_FALSE(ClipSegmentToRect({0, 2}, {10, 2}, {2, -1}, {3, 1}, &t0, &t1));
}

}  // namespace
}  // namespace asip
