// The strip index of a polygon answers like the plain predicates it replaces: containment as
// PointInPolygon, nearness and the edges of a height band as brute force over every edge.
#include "geometry/polygon_index.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "geometry/polygon.h"

namespace asip {
namespace {

// A random star-shaped polygon around the origin with n corners (radii 1 to 10 m).
Polyline2 Star(int n, std::mt19937& rng) {
  std::uniform_real_distribution<double> r(1.0, 10.0);
  Polyline2 p;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * kPi * i / n;
    const double rr = r(rng);
    p.emplace_back(rr * std::cos(a), rr * std::sin(a));
  }
  return p;
}

// A comb: n tall teeth, each edge spanning the whole height (the index's worst case).
Polyline2 Comb(int n) {
  Polyline2 p{{0, 0}};
  for (int i = 0; i < n; ++i) {
    p.emplace_back(2.0 * i + 1.0, 0.0);
    p.emplace_back(2.0 * i + 1.0, 100.0);
    p.emplace_back(2.0 * i + 2.0, 100.0);
    p.emplace_back(2.0 * i + 2.0, 0.0);
  }
  p.emplace_back(2.0 * n + 1.0, -1.0);
  p.emplace_back(0.0, -1.0);
  return p;
}

TEST(PolygonIndex, ContainsAndNearEdgeAgreeWithBruteForce) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> c(-11.0, 11.0);
  for (int n : {3, 4, 17, 200, 3000}) {
    const Polyline2 poly = Star(n, rng);
    const PolygonIndex index(poly);
    for (int k = 0; k < 2000; ++k) {
      // Random points, and points on corners and edges where rounding decides.
      Vec2 p(c(rng), c(rng));
      if (k % 4 == 1) p = poly[k % n];
      if (k % 4 == 2) p = 0.5 * (poly[k % n] + poly[(k + 1) % n]);
      EXPECT_EQ(index.Contains(p), PointInPolygon(p, poly)) << n << " " << p.transpose();
      bool near = false;
      for (int i = 0; i < n; ++i)
        near = near || PointSegmentDistance(p, poly[i], poly[(i + 1) % n]) <= 0.05;
      EXPECT_EQ(index.NearEdge(p, 0.05), near) << n << " " << p.transpose();
    }
  }
}

TEST(PolygonIndex, EdgesBetweenHoldsEveryEdgeOfTheBandOnce) {
  std::mt19937 rng(11);
  const Polyline2 poly = Star(500, rng);
  const PolygonIndex index(poly);
  const std::vector<int> got = index.EdgesBetween(-1.0, 2.5);
  for (int i = 0; i < 500; ++i) {
    const double lo = std::min(poly[i].y(), poly[(i + 1) % 500].y());
    const double hi = std::max(poly[i].y(), poly[(i + 1) % 500].y());
    if (hi >= -1.0 && lo <= 2.5) {
      EXPECT_TRUE(std::binary_search(got.begin(), got.end(), i)) << i;
    }
  }
  EXPECT_TRUE(std::is_sorted(got.begin(), got.end()));
  EXPECT_EQ(std::adjacent_find(got.begin(), got.end()), got.end());
}

TEST(PolygonIndex, TallTeethGetFewStripsAndStillAgree) {
  const Polyline2 comb = Comb(1000);
  const PolygonIndex index(comb);
  // 4006 edges, 2000 of them as tall as the polygon: 14 strips (sqrt would give 64), about
  // 7 entries per edge.
  EXPECT_LE(index.strips(), 16);
  for (double x = 0.25; x < 2001; x += 7.5) {
    for (double y : {-0.5, 0.0, 30.0, 99.0, 100.0}) {
      EXPECT_EQ(index.Contains({x, y}), PointInPolygon({x, y}, comb)) << x << " " << y;
    }
  }
}

TEST(PolygonIndex, DegeneratePolygons) {
  EXPECT_FALSE(PolygonIndex({}).Contains({0, 0}));
  EXPECT_FALSE(PolygonIndex({}).NearEdge({0, 0}, 1.0));
  const PolygonIndex flat({{0, 0}, {4, 0}, {8, 0}});  // no height: one strip
  EXPECT_EQ(flat.strips(), 1);
  EXPECT_TRUE(flat.NearEdge({2, 0.01}, 0.02));
  EXPECT_FALSE(flat.Contains({2, 0}));
  EXPECT_FALSE(PolygonIndex({{0, 0}, {1, 0}, {0, 1}}).Contains({NAN, 0.1}));
}

}  // namespace
}  // namespace asip
