// Collision-free travel: straight where the UAV fits, around walls otherwise, with lengths
// close to the hand-computed geodesic and every path segment clear of walls.
#include "global/travel.h"

#include <gtest/gtest.h>

#include <random>

#include "testing/scenes.h"
#include "world/plan.h"
#include "world/solids.h"
#include "world/uav.h"

namespace asip {
namespace {

// A 10 x 10 m room split by a wall along x = 5 from y = 0 to y = 7 (0.2 m thick).
Scene SplitRoom() {
  Scene s = test::RectRoom(10, 10);
  s.walls.push_back(test::OpenWall({{5, 1}, {5, 7}}));
  s.walls.push_back(test::OpenWall({{5, 0.2}, {5, 1.0}}));
  return s;
}

void ExpectClear(const Scene& s, const std::vector<Vec3>& path, double radius) {
  const Solids solids(s);
  for (size_t i = 1; i < path.size(); ++i) {
    const int steps = static_cast<int>(std::ceil((path[i] - path[i - 1]).norm() / 0.02)) + 1;
    for (int k = 0; k <= steps; ++k) {
      const Vec2 p = Xy(path[i - 1] + (path[i] - path[i - 1]) * (double(k) / steps));
      ASSERT_FALSE(solids.InsideSolid(p));
      ASSERT_GE(solids.Clearance(p), radius - 1e-6) << p.transpose();
    }
  }
}

TEST(Travel, StraightWhenVisible) {
  const Scene s = SplitRoom();
  const TravelGraph g(s, UavLimits{}.radius_m);
  EXPECT_TRUE(g.Visible({2, 2}, {2, 8}));
  EXPECT_DOUBLE_EQ(g.Distance({2, 2, 1}, {2, 8, 1}), 6.0);
  EXPECT_DOUBLE_EQ(g.Distance({2, 2, 1}, {2, 6, 4}), 5.0);  // 4 m across, 3 m up
  EXPECT_EQ(g.Path({2, 2, 1}, {2, 8, 1}).size(), 2u);
}

TEST(Travel, AroundTheWallNearTheGeodesic) {
  const Scene s = SplitRoom();
  const TravelGraph g(s, UavLimits{}.radius_m);
  const Vec3 a(3, 3, 1), b(7, 3, 1);
  EXPECT_FALSE(g.Visible(Xy(a), Xy(b)));
  // The wall's top end is at (5, 7.0) plus 0.1 m; around it at the UAV radius the geodesic is
  // at least 2 * |(2, 4.1)| = 9.12 m; the corner nodes keep the radius plus margins.
  const double d = g.Distance(a, b);
  EXPECT_GT(d, 2 * std::hypot(2.0, 4.1));
  EXPECT_LT(d, 1.15 * 2 * std::hypot(2.0, 4.1));  // corner nodes sit 0.51 m out
  const std::vector<Vec3> path = g.Path(a, b);
  ASSERT_GE(path.size(), 3u);
  EXPECT_NEAR(PathLength(path), d, 1e-9);
  ExpectClear(s, path, 0.3);
}

TEST(Travel, MatrixAgreesWithPairwiseDistances) {
  const Scene s = SplitRoom();
  const TravelGraph g(s, UavLimits{}.radius_m);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0.6, 9.4);
  std::vector<Vec3> pts;
  while (pts.size() < 25) {
    const Vec3 p(u(rng), u(rng), 1.0);
    if (g.IsFree(Xy(p))) pts.push_back(p);
  }
  const std::vector<double> m = g.DistanceMatrix(pts);
  for (size_t i = 0; i < pts.size(); ++i) {
    for (size_t j = 0; j < pts.size(); ++j) {
      EXPECT_NEAR(m[i * pts.size() + j], i == j ? 0.0 : g.Distance(pts[i], pts[j]), 1e-9);
    }
  }
}

TEST(Travel, MatrixDoesNotDependOnTheThreadCount) {
  // 300 points (rows enough for 4 threads), some behind the split, some pairs without a corner
  // route (a fallback cap of 2 grid fields: which pairs get one depends on the order).
  const Scene s = SplitRoom();
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.4, 9.6);
  TravelOptions one;
  one.threads = 1;
  one.max_grid_fields = 2;
  const TravelGraph g1(s, UavLimits{}.radius_m, one);
  std::vector<Vec3> pts;
  while (pts.size() < 300) {
    const Vec3 p(u(rng), u(rng), 1.0 + 0.5 * static_cast<double>(pts.size() % 3));
    if (g1.IsFree(Xy(p))) pts.push_back(p);
  }
  const std::vector<double> m1 = g1.DistanceMatrix(pts);
  for (int threads : {2, 3, 4}) {
    TravelOptions o = one;
    o.threads = threads;
    const std::vector<double> m = TravelGraph(s, UavLimits{}.radius_m, o).DistanceMatrix(pts);
    ASSERT_EQ(m.size(), m1.size());
    for (size_t k = 0; k < m.size(); ++k) ASSERT_EQ(m[k], m1[k]) << threads << " threads, " << k;
  }
}

TEST(Travel, ClosedOffRegionIsUnreachable) {
  Scene s = test::RectRoom(10, 10);
  s.walls.push_back(test::OpenWall({{6, 0.05}, {6, 9.95}}));  // wall across the room
  const TravelGraph g(s, UavLimits{}.radius_m);
  EXPECT_EQ(g.Distance({2, 5, 1}, {8, 5, 1}), std::numeric_limits<double>::infinity());
  EXPECT_TRUE(g.Path({2, 5, 1}, {8, 5, 1}).empty());
}

TEST(Travel, RouteBudgetKeepsPathsClearAndDistancesConsistent) {
  // With the smallest budget (64 corners per Dijkstra) routes run out early: pairs fall back to
  // the grid, still collision-free, and the matrix still agrees with the pairwise distances.
  const Scene s = test::GeneratedScene(5, 2);
  TravelOptions o;
  o.max_routes = 1;
  const TravelGraph g(s, UavLimits{}.radius_m, o);
  const TravelGraph exact(s, UavLimits{}.radius_m);
  ASSERT_GT(g.num_nodes(), 64);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.6, 29.4);
  std::vector<Vec3> pts;
  while (pts.size() < 30) {
    const Vec3 p(u(rng), u(rng), 1.0);
    if (g.IsFree(Xy(p)) && g.grid().ComponentOf(Xy(p)) == g.grid().ComponentOf(Vec2(1, 1))) {
      pts.push_back(p);
    }
  }
  const std::vector<double> m = g.DistanceMatrix(pts);
  int differ = 0;  // pairs the budget changed (else the test would not exercise it)
  for (size_t i = 0; i < pts.size(); ++i) {
    for (size_t j = i + 1; j < pts.size(); ++j) {
      const double d = g.Distance(pts[i], pts[j]);
      differ += std::abs(d - exact.Distance(pts[i], pts[j])) > 1e-6;
      ASSERT_TRUE(std::isfinite(d));
      EXPECT_GE(d, (pts[j] - pts[i]).norm() - 1e-9);
      EXPECT_GE(d, 0.9 * exact.Distance(pts[i], pts[j]));  // grid paths may cut a corner node
      EXPECT_NEAR(m[i * pts.size() + j], d, 1e-9);
      const std::vector<Vec3> path = g.Path(pts[i], pts[j]);
      ASSERT_GE(path.size(), 2u);
      ExpectClear(s, path, 0.3);
    }
  }
  EXPECT_GT(differ, 0);
}

}  // namespace
}  // namespace asip
