// Tests of the benchmark-scene generator: determinism, the component mix of each config,
// passages, connectivity, obstacle placement and the messages for bad options.
#include "world/generator.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "geometry/polygon.h"
#include "testing/errors.h"
#include "world/free_grid.h"
#include "world/solids.h"

namespace asip {
namespace {

// Every number of a scene in print order, to compare scenes exactly.
std::vector<double> Numbers(const Scene& s) {
  std::vector<double> v{s.wall_height, s.start.x(), s.start.y(), s.start.z()};
  for (const Vec2& p : s.boundary) v.insert(v.end(), {p.x(), p.y()});
  for (const Wall& w : s.walls) {
    v.insert(v.end(), {w.closed ? 1.0 : 0.0, w.thickness, static_cast<double>(w.kind.size())});
    for (const Vec2& p : w.points) v.insert(v.end(), {p.x(), p.y()});
  }
  for (const Box& b : s.obstacles) {
    v.insert(v.end(), {b.min.x(), b.min.y(), b.min.z(), b.max.x(), b.max.y(), b.max.z()});
  }
  return v;
}

std::string InvalidMessage(const GeneratorOptions& opts) {
  return test::ErrorText<std::invalid_argument>([&] { GenerateScene(opts); });
}

Polyline2 Footprint(const Box& b) {
  return {Xy(b.min), {b.max.x(), b.min.y()}, Xy(b.max), {b.min.x(), b.max.y()}};
}

// Gap between two solid polygons: 0 when they overlap or one holds the other.
double PolygonGap(const Polyline2& a, const Polyline2& b) {
  if (PointInPolygon(a.front(), b) || PointInPolygon(b.front(), a)) return 0.0;
  return PolylineDistance(a, true, b, true);
}

double MaxChord(const Polyline2& pts, bool closed) {
  double m = 0.0;
  for (int i = 0; i < EdgeCount(pts, closed); ++i) {
    m = std::max(m, (pts[(i + 1) % pts.size()] - pts[i]).norm());
  }
  return m;
}

TEST(Rng, UniformStaysInRangeAndShuffleIsAPermutation) {
  Rng rng(42);
  for (int i = 0; i < 10000; ++i) {
    const double u = rng.Uniform(-2.0, 3.0);
    ASSERT_GE(u, -2.0);
    ASSERT_LT(u, 3.0);
    const int k = rng.UniformInt(7);
    ASSERT_GE(k, 0);
    ASSERT_LT(k, 7);
  }
  std::vector<int> v{0, 1, 2, 3, 4, 5, 6, 7, 8, 9};
  rng.Shuffle(v);
  EXPECT_EQ(std::set<int>(v.begin(), v.end()).size(), 10u);
  EXPECT_NE(DeriveSeed(1, 0), DeriveSeed(1, 1));
  EXPECT_NE(DeriveSeed(1, 0), DeriveSeed(2, 0));
}

TEST(Components, OutlinesAreCounterClockwiseWithHandComputedAreas) {
  const double h = 0.1;
  // T: bar 3 + 2 = 5 m long and 0.2 m wide, stem 2 m below the centreline (1.9 m below the bar).
  const Polyline2 t = TOutline(3.0, 2.0, 2.0, h);
  EXPECT_EQ(t.size(), 8u);
  EXPECT_NEAR(SignedArea(t), 5.0 * 0.2 + 1.9 * 0.2, 1e-12);
  EXPECT_FALSE(FindSelfIntersection(t, true).has_value());
  // Cross: bars of 4 m (x) and 6 m (y), 0.2 m wide, sharing a 0.2 m square.
  const Polyline2 c = CrossOutline(2.0, 3.0, 2.0, 3.0, h);
  EXPECT_EQ(c.size(), 12u);
  EXPECT_NEAR(SignedArea(c), 4.0 * 0.2 + 6.0 * 0.2 - 0.04, 1e-12);
  EXPECT_FALSE(FindSelfIntersection(c, true).has_value());
  const Polyline2 circle = CircleOutline(1.0, 0.24);
  EXPECT_GT(SignedArea(circle), 0.99 * kPi * 0.97);
  EXPECT_LE(MaxChord(circle, true), 0.24 + 1e-12);
  const Polyline2 arc = ArcCentreline(2.0, kPi, 0.24);
  EXPECT_NEAR(arc.front().x(), 0.0, 1e-12);
  EXPECT_NEAR(arc.front().y(), -2.0, 1e-12);
  EXPECT_NEAR(arc.back().y(), 2.0, 1e-12);
}

TEST(Generator, SameOptionsGiveIdenticalScenes) {
  GeneratorOptions opts;
  opts.seed = 77;
  opts.obstacles = 5;
  const std::vector<double> a = Numbers(GenerateScene(opts));
  const std::vector<double> b = Numbers(GenerateScene(opts));
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) ASSERT_EQ(a[i], b[i]) << "number " << i;
  opts.seed = 78;
  EXPECT_NE(Numbers(GenerateScene(opts)), a);
}

TEST(Generator, GoldenSceneIsStableAcrossMachines) {
  // A fingerprint of config 5, seed 1, 3 boxes as printed to 1 mm. It changes only when the
  // generator's algorithm changes (then update it on purpose), never between machines.
  GeneratorOptions opts;
  opts.obstacles = 3;
  uint64_t hash = 1469598103934665603ull;  // FNV-1a
  for (double x : Numbers(GenerateScene(opts))) {
    for (char ch : fmt::format("{:.3f};", x))
      hash = (hash ^ static_cast<uint8_t>(ch)) * 1099511628211ull;
  }
  EXPECT_EQ(hash, 2272618268611472609ull) << "fingerprint " << hash;
}

TEST(Generator, EveryCoordinateIsRoundedToAMillimetre) {
  GeneratorOptions opts;
  opts.obstacles = 4;
  for (double x : Numbers(GenerateScene(opts))) {
    EXPECT_NEAR(x * 1000.0, std::round(x * 1000.0), 1e-6) << x;
  }
}

TEST(Generator, ConfigsHaveTheirCountsAndEveryOneOfTheirKinds) {
  const int counts[] = {10, 12, 15, 12, 15};
  const std::vector<std::set<std::string>> kinds = {{"line", "L"},
                                                    {"line", "L", "T"},
                                                    {"line", "L", "T", "cross"},
                                                    {"line", "arc", "circle"},
                                                    {"line", "L", "T", "cross", "arc", "circle"}};
  for (int config = 1; config <= 5; ++config) {
    for (uint64_t seed : {1u, 2u, 3u}) {
      GeneratorOptions opts;
      opts.config = config;
      opts.seed = seed;
      const Scene s = GenerateScene(opts);
      ASSERT_EQ(static_cast<int>(s.walls.size()), counts[config - 1]) << "config " << config;
      std::set<std::string> seen;
      for (const Wall& w : s.walls) {
        seen.insert(w.kind);
        // Representation of each kind.
        const bool closed = w.kind == "T" || w.kind == "cross" || w.kind == "circle";
        EXPECT_EQ(w.closed, closed) << w.kind;
        const std::map<std::string, size_t> sizes = {
            {"line", 2}, {"L", 3}, {"T", 8}, {"cross", 12}};
        if (sizes.count(w.kind)) {
          EXPECT_EQ(w.points.size(), sizes.at(w.kind)) << w.kind;
        }
        if (w.kind == "arc" || w.kind == "circle") {
          EXPECT_GE(w.points.size(), 5u);
          EXPECT_LE(MaxChord(w.points, w.closed), 0.25) << w.kind;
        }
      }
      EXPECT_EQ(seen, kinds[config - 1]) << "config " << config << " seed " << seed;
    }
  }
}

TEST(Generator, BoundaryAndStartFollowTheSpec) {
  GeneratorOptions opts;
  opts.scale = 4.0;
  opts.config = 1;
  const Scene s = GenerateScene(opts);
  ASSERT_EQ(s.boundary.size(), 4u);
  EXPECT_EQ(s.boundary[0], Vec2(0, 0));
  EXPECT_EQ(s.boundary[1], Vec2(60, 0));
  EXPECT_EQ(s.boundary[2], Vec2(60, 60));
  EXPECT_EQ(s.boundary[3], Vec2(0, 60));
  EXPECT_GT(SignedArea(s.boundary), 0.0);
  EXPECT_EQ(s.walls.size(), 40u);
  EXPECT_TRUE(s.has_start);
  EXPECT_EQ(s.start, Vec3(1, 1, 1));
  EXPECT_DOUBLE_EQ(s.wall_height, 3.0);
}

TEST(Generator, ObstaclesDoNotChangeTheWalls) {
  for (int config = 1; config <= 5; ++config) {
    GeneratorOptions opts;
    opts.config = config;
    opts.seed = 11;
    const Scene bare = GenerateScene(opts);
    opts.obstacles = 7;
    const Scene boxed = GenerateScene(opts);
    EXPECT_EQ(boxed.obstacles.size(), 7u);
    Scene stripped = boxed;
    stripped.obstacles.clear();
    EXPECT_EQ(Numbers(stripped), Numbers(bare)) << "config " << config;
  }
}

// 200 scenes with boxes: valid, separated, connected, boxes as documented.
TEST(Generator, RandomScenesHavePassagesConnectivityAndClearObstacles) {
  int boxes = 0, near_face = 0;
  for (int config = 1; config <= 5; ++config) {
    for (uint64_t seed = 100; seed < 140; ++seed) {
      GeneratorOptions opts;
      opts.config = config;
      opts.seed = seed;
      opts.obstacles = 6;
      const Scene s = GenerateScene(opts);
      const std::string where = fmt::format("config {} seed {}", config, seed);
      ASSERT_NO_THROW(ValidateScene(s)) << where;
      const Solids solids(s);
      const auto& outlines = solids.outlines();
      ASSERT_EQ(outlines.size(), s.walls.size()) << where;
      const Vec2 start = Xy(s.start);
      for (size_t i = 0; i < outlines.size(); ++i) {
        const Polyline2& a = outlines[i].polygon;
        for (const Vec2& p : a) ASSERT_TRUE(PointInPolygon(p, s.boundary)) << where;
        ASSERT_GE(PolylineDistance(a, true, s.boundary, true), opts.min_passage_m) << where;
        ASSERT_FALSE(PointInPolygon(start, a)) << where;
        for (size_t k = 0; k < a.size(); ++k) {
          ASSERT_GE(PointSegmentDistance(start, a[k], a[(k + 1) % a.size()]),
                    opts.start_clearance_m)
              << where;
        }
        for (size_t j = i + 1; j < outlines.size(); ++j) {
          ASSERT_GE(PolygonGap(a, outlines[j].polygon), opts.min_passage_m)
              << where << " walls " << i << ", " << j;
        }
      }
      // Every free cell of the reference map and of the true world is reachable from start.
      for (bool with_boxes : {false, true}) {
        FreeGridOptions g;
        g.include_obstacles = with_boxes;
        const FreeGrid grid(s, g);
        ASSERT_EQ(grid.num_components(), 1) << where << (with_boxes ? " with boxes" : "");
        ASSERT_EQ(grid.ComponentOf(start), 0) << where;
      }
      ASSERT_EQ(s.obstacles.size(), 6u) << where;
      for (size_t i = 0; i < s.obstacles.size(); ++i) {
        const Box& b = s.obstacles[i];
        const Vec3 size = b.max - b.min;
        EXPECT_GE(size.x(), 0.4 - 1e-9) << where;
        EXPECT_LE(size.x(), 2.0 + 1e-9) << where;
        EXPECT_GE(size.y(), 0.4 - 1e-9) << where;
        EXPECT_LE(size.y(), 2.0 + 1e-9) << where;
        EXPECT_EQ(b.min.z(), 0.0) << where;
        EXPECT_GE(b.max.z(), 0.5 - 1e-9) << where;
        EXPECT_LE(b.max.z(), s.wall_height) << where;
        const Polyline2 rect = Footprint(b);
        for (const Vec2& p : rect) ASSERT_TRUE(PointInPolygon(p, s.boundary)) << where;
        double nearest = PolylineDistance(rect, true, s.boundary, true);
        for (const SolidOutline& o : outlines)
          nearest = std::min(nearest, PolygonGap(rect, o.polygon));
        EXPECT_GE(nearest, 0.8 - 1e-9) << where << " box " << i;
        near_face += nearest <= 2.0 + 1e-6;
        ++boxes;
        for (const Vec2& p : rect) EXPECT_FALSE(solids.InsideSolid(p)) << where;
        const Vec2 d = (Xy(b.min) - start).cwiseMax(start - Xy(b.max)).cwiseMax(Vec2::Zero());
        EXPECT_GE(d.norm(), 1.5 - 1e-9) << where;
        for (size_t j = i + 1; j < s.obstacles.size(); ++j) {
          EXPECT_GE(PolygonGap(rect, Footprint(s.obstacles[j])), 0.8 - 1e-9) << where;
        }
      }
    }
  }
  // Most boxes stand in front of a wall face, where they hide parts of it from viewpoints.
  EXPECT_GT(near_face, boxes * 7 / 10) << near_face << " of " << boxes;
}

TEST(Generator, BadOptionsNameTheOption) {
  GeneratorOptions opts;
  opts.config = 7;
  EXPECT_EQ(InvalidMessage(opts), "config: 7 is not one of 1..5");
  opts.config = 0;
  EXPECT_EQ(InvalidMessage(opts), "config: 0 is not one of 1..5");
  opts = {};
  opts.scale = 0.0;
  EXPECT_EQ(InvalidMessage(opts), "scale: 0 is not in (0, 64]");
  opts.scale = 64.5;
  EXPECT_EQ(InvalidMessage(opts), "scale: 64.5 is not in (0, 64]");
  opts.scale = -1.0;
  EXPECT_EQ(InvalidMessage(opts), "scale: -1 is not in (0, 64]");
  opts = {};
  opts.obstacles = -1;
  EXPECT_EQ(InvalidMessage(opts), "obstacles: -1 is not in 0..1000");
  opts.obstacles = 1001;
  EXPECT_EQ(InvalidMessage(opts), "obstacles: 1001 is not in 0..1000");
  opts = {};
  opts.side_m = -3.0;
  EXPECT_EQ(InvalidMessage(opts), "side_m: -3 must be positive");
  opts = {};
  opts.min_passage_m = -0.5;
  EXPECT_EQ(InvalidMessage(opts), "min_passage_m: -0.5 must not be negative");
}

TEST(Generator, ImpossibleScenesFailWithAClearMessage) {
  GeneratorOptions opts;
  opts.side_m = 6.0;  // 15 components cannot fit a 6 m room with 1.5 m passages
  opts.max_restarts = 2;
  opts.max_tries_per_component = 200;
  const std::string crowded = test::ErrorText<std::runtime_error>([&] { GenerateScene(opts); });
  EXPECT_NE(crowded.find("do not fit a 6 m room"), std::string::npos) << crowded;
  opts = {};
  opts.obstacles = 1000;
  opts.obstacle.max_tries_per_box = 200;
  const std::string cluttered = test::ErrorText<std::runtime_error>([&] { GenerateScene(opts); });
  EXPECT_EQ(cluttered.rfind("obstacles: placed only ", 0), 0u) << cluttered;
}

}  // namespace
}  // namespace asip
