// The local distance field: the exact EDT against brute force on a random grid (both signs),
// hand-computed distances, the gradient against finite differences, window behaviour.
#include "sensing/distance_field.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "testing/scenes.h"

namespace asip {
namespace {

TEST(DistanceTransform1d, LowerEnvelopeOfParabolas) {
  const double inf = std::numeric_limits<double>::infinity();
  const double f[7] = {inf, 0, inf, inf, inf, 0, inf};
  double d[7], z[8];
  int v[7];
  DistanceTransform1d(f, 7, d, v, z);
  const double expected[7] = {1, 0, 1, 4, 1, 0, 1};
  for (int i = 0; i < 7; ++i) EXPECT_DOUBLE_EQ(d[i], expected[i]) << i;
  const double none[3] = {inf, inf, inf};
  DistanceTransform1d(none, 3, d, v, z);
  EXPECT_EQ(d[1], inf);
}

// A 31 x 31 x 21 map whose window is exactly the map.
struct Fixture {
  VoxelMap map{Vec3(0, 0, 0), Vec3(3.0, 3.0, 2.0)};
  Vec3 centre = map.CenterOf(Vec3i(15, 15, 10));
  DistanceFieldOptions options() const {
    DistanceFieldOptions o;
    o.half_extent_m = Vec3(1.5, 1.5, 1.0);
    return o;
  }
};

TEST(DistanceField, OneOccupiedVoxelGivesEuclideanDistances) {
  Fixture fx;
  fx.map.SetLogOdds(Vec3i(10, 10, 10), 3.0f);
  DistanceField df(fx.options());
  df.Update(fx.map, fx.centre);
  EXPECT_EQ(df.lo(), Vec3i(0, 0, 0));
  EXPECT_EQ(df.size(), Vec3i(31, 31, 21));
  EXPECT_NEAR(df.DistanceAt(Vec3i(13, 14, 10)), 0.5, 1e-6);  // 3-4-5
  EXPECT_NEAR(df.DistanceAt(Vec3i(11, 11, 11)), 0.1 * std::sqrt(3.0), 1e-6);
  EXPECT_NEAR(df.DistanceAt(Vec3i(10, 10, 10)), -0.1, 1e-6);  // its free neighbour
  // Halfway between the occupied centre and a free one the interpolant is zero: the face.
  EXPECT_NEAR(df.Distance(fx.map.CenterOf(Vec3i(10, 10, 10)) + Vec3(0.05, 0, 0)), 0.0, 1e-6);
  // Outside the window: the cap.
  EXPECT_DOUBLE_EQ(df.Distance(Vec3(10, 10, 10)), df.max_distance());
  EXPECT_FALSE(df.InWindow(Vec3(10, 10, 10)));
}

TEST(DistanceField, EmptyWindowReportsTheCapUnlessUnknownIsOccupied) {
  Fixture fx;
  DistanceField df(fx.options());
  df.Update(fx.map, fx.centre);
  EXPECT_DOUBLE_EQ(df.DistanceAt(Vec3i(3, 4, 5)), df.max_distance());
  DistanceFieldOptions o = fx.options();
  o.unknown = UnknownAs::kOccupied;
  fx.map.SetLogOdds(Vec3i(15, 15, 10), -2.0f);  // one observed free voxel
  DistanceField cautious(o);
  cautious.Update(fx.map, fx.centre);
  EXPECT_NEAR(cautious.DistanceAt(Vec3i(15, 15, 10)), 0.1, 1e-6);
  EXPECT_NEAR(cautious.DistanceAt(Vec3i(15, 15, 12)), -0.2, 1e-6);
}

TEST(DistanceField, ExactAgainstBruteForceOnARandomGrid) {
  Fixture fx;
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const Vec3i n = fx.map.size();
  std::vector<Vec3i> occupied, other;
  for (int z = 0; z < n.z(); ++z)
    for (int y = 0; y < n.y(); ++y)
      for (int x = 0; x < n.x(); ++x) {
        const double r = u(rng);
        const Vec3i k(x, y, z);
        // A solid slab as well as scattered voxels, so that the inside distances exceed one.
        if (r < 0.02 || (x >= 20 && x < 26 && y >= 5 && y < 25)) {
          fx.map.SetLogOdds(k, 3.0f);
          occupied.push_back(k);
        } else {
          if (r < 0.5) fx.map.SetLogOdds(k, -1.0f);  // free; the rest stays unknown
          other.push_back(k);
        }
      }
  DistanceField df(fx.options());
  df.Update(fx.map, fx.centre);
  auto nearest = [&](const Vec3i& k, const std::vector<Vec3i>& set) {
    int best = std::numeric_limits<int>::max();
    for (const Vec3i& s : set) best = std::min(best, (s - k).squaredNorm());
    return std::sqrt(static_cast<double>(best)) * 0.1;
  };
  double max_err = 0.0, max_inside = 0.0;
  for (const Vec3i& k : other)
    max_err = std::max(max_err, std::abs(df.DistanceAt(k) - nearest(k, occupied)));
  for (const Vec3i& k : occupied) {
    const double d = nearest(k, other);
    max_inside = std::max(max_inside, d);
    max_err = std::max(max_err, std::abs(df.DistanceAt(k) + d));
  }
  EXPECT_LT(max_err, 1e-5);
  EXPECT_GE(max_inside, 0.3 - 1e-9);
}

TEST(DistanceField, GradientMatchesFiniteDifferencesAndPointsAway) {
  Fixture fx;
  fx.map.SetLogOdds(Vec3i(10, 12, 9), 3.0f);
  fx.map.SetLogOdds(Vec3i(20, 18, 11), 3.0f);
  DistanceField df(fx.options());
  df.Update(fx.map, fx.centre);
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(0.2, 2.8), uz(0.2, 1.8);
  int checked = 0;
  for (int i = 0; i < 500; ++i) {
    const Vec3 p(u(rng), u(rng), uz(rng));
    // Stay off the cell faces of the interpolant, where it is only continuous.
    const Vec3 f =
        (p / 0.1 - Vec3::Constant(0.5)).array() - (p / 0.1 - Vec3::Constant(0.5)).array().floor();
    if ((f.array() < 1e-3).any() || (f.array() > 1 - 1e-3).any()) continue;
    Vec3 g;
    const double d = df.Distance(p, &g);
    EXPECT_NEAR(d, df.Distance(p), 1e-12);
    const double h = 1e-5;
    for (int k = 0; k < 3; ++k) {
      Vec3 e = Vec3::Zero();
      e[k] = h;
      const double fd = (df.Distance(p + e) - df.Distance(p - e)) / (2 * h);
      ASSERT_NEAR(g[k], fd, 1e-4) << "point " << i << " axis " << k;
    }
    ++checked;
  }
  EXPECT_GT(checked, 400);
  // Next to an obstacle the gradient points away from it.
  Vec3 g;
  df.Distance(fx.map.CenterOf(Vec3i(12, 12, 9)) + Vec3(0.01, 0.01, 0.01), &g);
  EXPECT_GT(g.x(), 0.5);
}

TEST(DistanceField, SeededRoomGivesTheDistanceToTheNearestWall) {
  const Scene room = test::RectRoom(4, 3);
  VoxelMap map = MakeSceneMap(room);
  map.SeedFromScene(room);
  DistanceField df;
  const Vec3 p = map.CenterOf(map.IndexOf(Vec3(1.05, 1.55, 1.55)));
  df.Update(map, p);
  // Nearest occupied voxel: the boundary's at x = 0.05 (floor 1.6 m, y = 0 wall 1.5 m away).
  EXPECT_NEAR(df.Distance(p), 1.0, 1e-6);
  Vec3 g;
  df.Distance(p + Vec3(0.02, 0.0, 0.0), &g);
  EXPECT_NEAR(g.x(), 1.0, 1e-6);
  // 0.45 m below the ceiling: the seeded layer above wall_height, centre z = 3.05.
  EXPECT_NEAR(df.Distance(map.CenterOf(map.IndexOf(Vec3(2.05, 1.55, 2.55)))), 0.5, 1e-6);
}

TEST(DistanceField, WindowFollowsTheCentreAndOutsideMapCanCountAsOccupied) {
  VoxelMap map(Vec3(0, 0, 0), Vec3(10, 10, 3));
  DistanceFieldOptions o;
  o.half_extent_m = Vec3(1.0, 1.0, 1.0);
  o.outside_map_occupied = true;
  DistanceField df(o);
  df.Update(map, Vec3(0.55, 5.05, 1.55));
  EXPECT_EQ(df.lo(), Vec3i(-5, 40, 5));
  // Voxels left of x = 0 lie outside the map: the nearest is 0.6 m from (0.55, ...).
  EXPECT_NEAR(df.Distance(Vec3(0.55, 5.05, 1.55)), 0.6, 1e-6);
  EXPECT_TRUE(df.InWindow(Vec3(0.55, 5.05, 1.55)));
}

}  // namespace
}  // namespace asip
