// Tests of the planar predicates: hand-computed areas, containment, intersections, widening.
#include "geometry/polygon.h"

#include <gtest/gtest.h>

#include <random>

namespace asip {
namespace {

TEST(SignedArea, CounterClockwiseIsPositive) {
  const Polyline2 sq = {{0, 0}, {4, 0}, {4, 3}, {0, 3}};
  EXPECT_DOUBLE_EQ(SignedArea(sq), 12.0);
  const Polyline2 cw(sq.rbegin(), sq.rend());
  EXPECT_DOUBLE_EQ(SignedArea(cw), -12.0);
}

TEST(PointInPolygon, InsideOutsideConcave) {
  // A U shape: the notch between the arms is outside.
  const Polyline2 u = {{0, 0}, {3, 0}, {3, 3}, {2, 3}, {2, 1}, {1, 1}, {1, 3}, {0, 3}};
  EXPECT_TRUE(PointInPolygon({0.5, 2.5}, u));
  EXPECT_TRUE(PointInPolygon({1.5, 0.5}, u));
  EXPECT_FALSE(PointInPolygon({1.5, 2.0}, u));
  EXPECT_FALSE(PointInPolygon({4.0, 1.0}, u));
}

TEST(SegmentsIntersect, CrossingTouchingAndApart) {
  EXPECT_TRUE(SegmentsIntersect({0, 0}, {2, 2}, {0, 2}, {2, 0}));
  EXPECT_TRUE(SegmentsIntersect({0, 0}, {2, 0}, {2, 0}, {3, 1}));       // shared end point
  EXPECT_TRUE(SegmentsIntersect({0, 0}, {2, 0}, {1, 0}, {3, 0}));       // collinear overlap
  EXPECT_FALSE(SegmentsIntersect({0, 0}, {2, 0}, {2.001, 0}, {3, 0}));  // collinear apart
  EXPECT_FALSE(SegmentsIntersect({0, 0}, {1, 1}, {0, 1}, {0.4, 0.6 + 1e-3}));
}

TEST(Distances, HandComputed) {
  EXPECT_DOUBLE_EQ(PointSegmentDistance({1, 1}, {0, 0}, {2, 0}), 1.0);
  EXPECT_DOUBLE_EQ(PointSegmentDistance({3, 4}, {0, 0}, {0, 0}), 5.0);
  EXPECT_DOUBLE_EQ(SegmentSegmentDistance({0, 0}, {1, 0}, {2, 0}, {3, 0}), 1.0);
  EXPECT_DOUBLE_EQ(SegmentSegmentDistance({0, 0}, {2, 2}, {0, 2}, {2, 0}), 0.0);
  const Polyline2 a = {{0, 0}, {1, 0}, {1, 1}, {0, 1}}, b = {{3, 0}, {4, 0}, {4, 1}};
  EXPECT_DOUBLE_EQ(PolylineDistance(a, true, b, false), 2.0);
}

TEST(FindSelfIntersection, BowtieSpikeAndSimple) {
  const Polyline2 bowtie = {{0, 0}, {2, 2}, {2, 0}, {0, 2}};
  auto x = FindSelfIntersection(bowtie, true);
  ASSERT_TRUE(x.has_value());
  EXPECT_EQ(x->first, 0);
  EXPECT_EQ(x->second, 2);
  // A zero-area spike: the boundary goes out to (6, 1) and straight back.
  const Polyline2 spike = {{0, 0}, {4, 0}, {4, 1}, {6, 1}, {4, 1}, {4, 4}, {0, 4}};
  EXPECT_TRUE(FindSelfIntersection(spike, true).has_value());
  const Polyline2 square = {{0, 0}, {4, 0}, {4, 4}, {0, 4}};
  EXPECT_FALSE(FindSelfIntersection(square, true).has_value());
}

TEST(WidenPolyline, StraightWallIsARectangleWithTwoCaps) {
  const WidenedOutline w = WidenPolyline({{0, 0}, {5, 0}}, 0.1);
  ASSERT_EQ(w.polygon.size(), 4u);
  EXPECT_NEAR(SignedArea(w.polygon), 5.0 * 0.2, 1e-12);
  int caps = 0;
  for (bool c : w.edge_is_cap) caps += c;
  EXPECT_EQ(caps, 2);
}

TEST(WidenPolyline, MitredLHasTheExactArea) {
  // An L of arms 3 and 2 m, 0.2 m thick: area = 0.2 * (3 + 2) exactly with mitred corners.
  const WidenedOutline w = WidenPolyline({{0, 0}, {3, 0}, {3, 2}}, 0.1);
  EXPECT_EQ(w.polygon.size(), 6u);
  EXPECT_NEAR(SignedArea(w.polygon), 1.0, 1e-12);
  // The outer mitre point is at (3.1, -0.1).
  bool found = false;
  for (const Vec2& p : w.polygon) found |= (p - Vec2(3.1, -0.1)).norm() < 1e-12;
  EXPECT_TRUE(found);
}

TEST(ArcPoints, ChordsStayBelowTheLimit) {
  const Polyline2 arc = ArcPoints({1, 1}, 3.0, 0.0, kPi, 0.25);
  for (size_t i = 1; i < arc.size(); ++i) {
    EXPECT_LE((arc[i] - arc[i - 1]).norm(), 0.25 + 1e-12);
    EXPECT_NEAR((arc[i] - Vec2(1, 1)).norm(), 3.0, 1e-12);
  }
  EXPECT_NEAR((arc.back() - Vec2(-2, 1)).norm(), 0.0, 1e-12);
}

}  // namespace
}  // namespace asip
