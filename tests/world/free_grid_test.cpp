// Tests of the free-space raster: hand-counted cells, regions split and joined by a wall,
// line of sight, and shortest paths around walls checked against hand-computed lengths.
#include "world/free_grid.h"

#include <gtest/gtest.h>

#include <cmath>

#include "testing/errors.h"
#include "testing/scenes.h"
#include "world/solids.h"

namespace asip {
namespace {

using test::OpenWall;
using test::RectRoom;

// Samples every path segment and checks that it keeps `clearance` from all solids.
void ExpectClear(const Scene& scene, const Polyline2& path, double clearance) {
  const Solids solids(scene);
  for (size_t i = 1; i < path.size(); ++i) {
    const int n = static_cast<int>(std::ceil((path[i] - path[i - 1]).norm() / 0.01)) + 1;
    for (int k = 0; k <= n; ++k) {
      const Vec2 p = path[i - 1] + (path[i] - path[i - 1]) * (static_cast<double>(k) / n);
      ASSERT_FALSE(solids.InsideSolid(p)) << p.transpose();
      ASSERT_GE(solids.Clearance(p), clearance - 1e-9) << p.transpose();
    }
  }
}

TEST(FreeGrid, CellConversionsRoundTrip) {
  const FreeGrid grid(RectRoom(4, 3));
  EXPECT_EQ(grid.nx(), 40);
  EXPECT_EQ(grid.ny(), 30);
  EXPECT_EQ(grid.CellOf({0.05, 0.05}), (Cell{0, 0}));
  EXPECT_EQ(grid.CellOf({0.35, 0.75}), (Cell{3, 7}));
  EXPECT_TRUE(grid.CentreOf({3, 7}).isApprox(Vec2(0.35, 0.75)));
  EXPECT_EQ(grid.CellOf(grid.CentreOf({17, 29})), (Cell{17, 29}));
  const Cell outside = grid.CellOf({-0.5, 1.0});
  EXPECT_FALSE(grid.InGrid(outside));
  EXPECT_EQ(grid.State(outside), CellState::kSolid);
  EXPECT_EQ(grid.ComponentOf(outside), -1);
  EXPECT_FALSE(grid.IsFree(Vec2(1e12, -1e12)));
}

TEST(FreeGrid, EmptyRoomFreeCellsAreHandCounted) {
  // Cell centres at 0.05 m from the boundary are within half a diagonal (0.0707 m) of it.
  const FreeGrid plain(RectRoom(4, 4));
  EXPECT_EQ(plain.num_free(), 38 * 38);
  EXPECT_EQ(plain.num_components(), 1);
  EXPECT_FALSE(plain.IsFree(Vec2(0.05, 2.0)));
  EXPECT_TRUE(plain.IsFree(Vec2(0.15, 2.0)));
  // Inflation 0.3 m: centres up to 0.35 m from the boundary are solid (0.3707 m threshold).
  FreeGridOptions opts;
  opts.inflation_m = 0.3;
  const FreeGrid inflated(RectRoom(4, 4), opts);
  EXPECT_EQ(inflated.num_free(), 32 * 32);
  EXPECT_FALSE(inflated.IsFree(Vec2(0.35, 2.0)));
  EXPECT_TRUE(inflated.IsFree(Vec2(0.45, 2.0)));
}

TEST(FreeGrid, ObstaclesCountOnlyWhenAskedFor) {
  Scene s = RectRoom(4, 4);
  Box b;
  b.min = Vec3(1.03, 1.03, 0);  // covers the centres 1.05 .. 1.95: 10 x 10 cells
  b.max = Vec3(1.97, 1.97, 1);
  s.obstacles.push_back(b);
  EXPECT_EQ(FreeGrid(s).num_free(), 38 * 38);
  FreeGridOptions opts;
  opts.include_obstacles = true;
  const FreeGrid grid(s, opts);
  EXPECT_EQ(grid.num_free(), 38 * 38 - 100);
  EXPECT_FALSE(grid.IsFree(Vec2(1.5, 1.5)));
  EXPECT_EQ(grid.num_components(), 1);
}

TEST(FreeGrid, WallWithAGapKeepsTheRoomConnected) {
  Scene s = RectRoom(4, 4);
  s.walls.push_back(OpenWall({{0, 2}, {3, 2}}));  // 1 m gap from x = 3 to x = 4
  const FreeGrid grid(s);
  EXPECT_EQ(grid.num_components(), 1);
  EXPECT_FALSE(grid.IsFree(Vec2(1.5, 2.0)));
  EXPECT_TRUE(grid.IsFree(Vec2(3.5, 2.0)));
  const Polyline2 path = grid.ShortestPath({1, 1}, {1, 3});
  ASSERT_FALSE(path.empty());
  EXPECT_EQ(path.front(), Vec2(1, 1));
  EXPECT_EQ(path.back(), Vec2(1, 3));
  // Around the wall end at (3, 1.9) / (3, 2.1): 2 * hypot(2, 0.9) + 0.2 m.
  const double geodesic = 2.0 * std::hypot(2.0, 0.9) + 0.2;
  // Never shorter than the true shortest way; longer by the conservative raster, which
  // keeps every free cell wholly clear (about 1.5 cells per side of each wall end passed).
  EXPECT_GE(PolylineLength(path), geodesic - 1e-9);
  EXPECT_LE(PolylineLength(path), geodesic + 4 * grid.resolution());
  ExpectClear(s, path, 0.0);
}

TEST(FreeGrid, WallAcrossSplitsTheRoomInTwo) {
  Scene s = RectRoom(4, 4);
  s.walls.push_back(OpenWall({{0, 2}, {4, 2}}));
  const FreeGrid grid(s);
  EXPECT_EQ(grid.num_components(), 2);
  const int below = grid.ComponentOf(Vec2(1, 1)), above = grid.ComponentOf(Vec2(1, 3));
  EXPECT_GE(below, 0);
  EXPECT_GE(above, 0);
  EXPECT_NE(below, above);
  EXPECT_EQ(grid.ComponentSize(below) + grid.ComponentSize(above), grid.num_free());
  EXPECT_TRUE(grid.ShortestPath({1, 1}, {1, 3}).empty());
  EXPECT_FALSE(grid.LineOfSight({1, 1}, {1, 3}));
}

TEST(FreeGrid, StraightPathInOpenSpace) {
  const FreeGrid grid(RectRoom(4, 4));
  const Polyline2 path = grid.ShortestPath({1, 1}, {3, 2.5});
  ASSERT_EQ(path.size(), 2u);
  EXPECT_NEAR(PolylineLength(path), std::hypot(2.0, 1.5), 1e-12);
  EXPECT_TRUE(grid.LineOfSight({1, 1}, {3, 3}));
  // Exactly along the cell corners of a diagonal.
  EXPECT_TRUE(grid.LineOfSight({1.0, 1.0}, {2.0, 2.0}));
  const Polyline2 same = grid.ShortestPath({1.01, 1.01}, {1.02, 1.03});
  EXPECT_EQ(same.size(), 2u);
  EXPECT_TRUE(grid.ShortestPath({0.01, 1}, {2, 2}).empty());  // start in the boundary band
  EXPECT_TRUE(grid.ShortestPath({2, 2}, {5, 2}).empty());     // goal outside
}

TEST(FreeGrid, PathAroundAWallMatchesTheHandComputedLength) {
  // A 10 m x 10 m room, a wall from the bottom to y = 7; from (2, 2) to (8, 2) the shortest
  // way passes the wall's corners (4.9, 7) and (5.1, 7): 2 * hypot(2.9, 5) + 0.2 = 11.760 m.
  Scene s = RectRoom(10, 10);
  s.walls.push_back(OpenWall({{5, 0}, {5, 7}}));
  const double geodesic = 2.0 * std::hypot(2.9, 5.0) + 0.2;
  double error_coarse = 0.0;
  for (double res : {0.1, 0.025}) {
    FreeGridOptions opts;
    opts.resolution_m = res;
    const FreeGrid grid(s, opts);
    const Polyline2 path = grid.ShortestPath({2, 2}, {8, 2});
    ASSERT_GE(path.size(), 3u);
    const double len = PolylineLength(path);
    EXPECT_GE(len, geodesic - 1e-9) << res;
    EXPECT_LE(len, geodesic + 4 * res) << res;
    ExpectClear(s, path, 0.0);
    for (size_t i = 1; i < path.size(); ++i) EXPECT_TRUE(grid.LineOfSight(path[i - 1], path[i]));
    // Converges to the true length as the cells shrink.
    if (res == 0.1) error_coarse = len - geodesic;
    if (res == 0.025) {
      EXPECT_LT(len - geodesic, 0.5 * error_coarse);
    }
  }

  // With 0.3 m of inflation the path keeps 0.3 m from every solid: tangents from each end to
  // 0.3 m circles about the corners, the arcs around them and the 0.2 m across the top.
  FreeGridOptions opts;
  opts.inflation_m = 0.3;
  const FreeGrid inflated(s, opts);
  const double d = std::hypot(2.9, 5.0), r = 0.3;
  const double wrap = std::atan2(5.0, 2.9) + std::asin(r / d);  // turn from tangent to +x
  const double expected = 2.0 * (std::sqrt(d * d - r * r) + r * wrap) + 0.2;
  EXPECT_NEAR(expected, 12.403, 1e-3);
  const Polyline2 wide = inflated.ShortestPath({2, 2}, {8, 2});
  ASSERT_FALSE(wide.empty());
  EXPECT_GE(PolylineLength(wide), expected - 1e-9);
  EXPECT_LE(PolylineLength(wide), expected + 5 * inflated.resolution());
  ExpectClear(s, wide, 0.3);
}

TEST(FreeGrid, BadOptionsThrow) {
  FreeGridOptions opts;
  opts.resolution_m = 0.0;
  EXPECT_EQ(test::ErrorText<std::invalid_argument>([&] { FreeGrid grid(RectRoom(4, 4), opts); }),
            "resolution_m: 0 must be positive");
  opts = {};
  opts.inflation_m = -0.1;
  EXPECT_THROW(FreeGrid(RectRoom(4, 4), opts), std::invalid_argument);
  opts = {};
  opts.resolution_m = 0.001;  // 16 million cells over 4 m x 4 m
  opts.max_cells = 1'000'000;
  EXPECT_THROW(FreeGrid(RectRoom(4, 4), opts), std::invalid_argument);
}

}  // namespace
}  // namespace asip

namespace asip {
namespace {

// Regression: an axis-aligned segment (an infinite step along the other axis) is not a corner
// crossing at every step; taken for one, each step counts twice and only the segment's first half
// is examined.
TEST(FreeGrid, AxisAlignedLineOfSightChecksEveryCell) {
  Scene s = RectRoom(10, 10);
  s.walls.push_back(OpenWall({{3, 7}, {7, 7}}));  // across x = 5 at y = 7
  s.walls.push_back(OpenWall({{7, 3}, {7, 6}}));  // across y = 4.5 at x = 7
  const FreeGrid g(s);
  EXPECT_FALSE(g.LineOfSight({5.0, 1.0}, {5.0, 9.0}));    // vertical, wall in its second half
  EXPECT_FALSE(g.LineOfSight({4.95, 9.0}, {4.95, 1.0}));  // downward, wall in its first half
  EXPECT_FALSE(g.LineOfSight({1.0, 4.5}, {9.0, 4.5}));    // horizontal, wall in its second half
  EXPECT_TRUE(g.LineOfSight({1.0, 1.0}, {1.0, 9.0}));     // beside them
  EXPECT_TRUE(g.LineOfSight({1.0, 8.5}, {9.0, 8.5}));
}

}  // namespace
}  // namespace asip
