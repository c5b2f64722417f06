// Solids: the bucketed Clearance() against a brute-force minimum over every solid edge, on a
// generated scene and on a dense lattice, for points inside and outside the boundary.
#include "world/solids.h"

#include <gtest/gtest.h>

#include <random>

#include "geometry/polygon.h"
#include "testing/scenes.h"

namespace asip {
namespace {

double BruteClearance(const Solids& solids, const Vec2& p) {
  double best = std::numeric_limits<double>::infinity();
  auto ring = [&](const Polyline2& poly) {
    for (size_t i = 0; i < poly.size(); ++i) {
      best = std::min(best, PointSegmentDistance(p, poly[i], poly[(i + 1) % poly.size()]));
    }
  };
  ring(solids.boundary());
  for (const SolidOutline& o : solids.outlines()) ring(o.polygon);
  return best;
}

void ExpectBruteForceClearance(const Scene& scene, uint64_t seed) {
  const Solids solids(scene);
  const auto [lo, hi] = SceneBounds(scene);
  std::mt19937_64 rng(seed);
  // A margin around the boundary: points outside it are clamped into the bucket grid.
  std::uniform_real_distribution<double> ux(lo.x() - 5, hi.x() + 5), uy(lo.y() - 5, hi.y() + 5);
  for (int k = 0; k < 3000; ++k) {
    const Vec2 p(ux(rng), uy(rng));
    ASSERT_DOUBLE_EQ(solids.Clearance(p), BruteClearance(solids, p)) << p.transpose();
  }
}

TEST(Solids, ClearanceIsTheNearestEdgeOnAGeneratedScene) {
  ExpectBruteForceClearance(test::GeneratedScene(5, 4), 1);
}

TEST(Solids, ClearanceIsTheNearestEdgeAmongManyPillars) {
  Scene s = test::RectRoom(40, 25);
  for (int i = 0; i < 30; ++i) {
    for (int j = 0; j < 18; ++j) {
      const Vec2 c(2 + 1.25 * i, 2 + 1.25 * j);
      const Vec2 h(0.1 + 0.02 * (i % 5), 0.1);
      s.walls.push_back(test::BlockWall(c - h, c + h));
    }
  }
  ExpectBruteForceClearance(s, 2);
  // The middle of an empty hall: the nearest edge is the boundary, many buckets away.
  Scene empty = test::RectRoom(300, 300);
  empty.walls.push_back(test::OpenWall({{10, 10}, {12, 10}}));
  EXPECT_DOUBLE_EQ(Solids(empty).Clearance({150, 150}), 150.0);
  ExpectBruteForceClearance(empty, 3);
}

}  // namespace
}  // namespace asip
