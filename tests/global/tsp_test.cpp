// Tests of the TSP solver: hand-computed optima (circle, grid, line), brute force on tiny random
// instances, and fixed-seed properties (permutation, fixed start, never longer, limits).
#include "global/tsp.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <stdexcept>

#include "testing/errors.h"

namespace asip {
namespace {

TspOptions IterationLimited(int64_t iterations, uint64_t seed = 1) {
  TspOptions o;
  o.time_limit_s = 0.0;  // iteration limits only: deterministic
  o.max_iterations = iterations;
  o.seed = seed;
  return o;
}

std::vector<Eigen::Vector2d> RandomPoints(int n, uint32_t seed, double size = 1000.0) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(0.0, size);
  std::vector<Eigen::Vector2d> pts(n);
  for (auto& p : pts) p = {u(gen), u(gen)};
  return pts;
}

std::vector<double> RandomMatrix(int n, uint32_t seed, bool symmetric) {
  std::mt19937 gen(seed);
  std::uniform_int_distribution<int> u(1, 100);
  std::vector<double> m(static_cast<size_t>(n) * n, 0.0);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      if (i == j) continue;
      if (symmetric && j < i) {
        m[i * n + j] = m[j * n + i];
      } else {
        m[i * n + j] = u(gen);
      }
    }
  }
  return m;
}

// Shortest tour (or open path from `start`) by enumeration.
double BruteForce(const TspInstance& inst, bool open_path, int start) {
  std::vector<int> rest;
  for (int i = 0; i < inst.size(); ++i) {
    if (i != start) rest.push_back(i);
  }
  double best = std::numeric_limits<double>::infinity();
  do {
    std::vector<int> order = {start};
    order.insert(order.end(), rest.begin(), rest.end());
    best = std::min(best, TourLength(inst, order, !open_path));
  } while (std::next_permutation(rest.begin(), rest.end()));
  return best;
}

TEST(TspTest, PointsOnACircleAreVisitedInAngularOrder) {
  const int n = 40;
  std::vector<Eigen::Vector2d> pts;
  for (int k = 0; k < n; ++k) {
    const double a = 2.0 * M_PI * ((k * 17) % n) / n;  // shuffled order
    pts.push_back({100.0 * std::cos(a), 100.0 * std::sin(a)});
  }
  const TspInstance inst = TspInstance::FromPoints(pts);
  const TspResult r = SolveTsp(inst, IterationLimited(200));
  const double optimum = n * 2.0 * 100.0 * std::sin(M_PI / n);
  EXPECT_NEAR(r.length, optimum, 1e-6);
  EXPECT_TRUE(IsPermutation(r.tour, n));
  EXPECT_EQ(r.tour.front(), 0);
  EXPECT_NEAR(TourLength(inst, r.tour), r.length, 1e-9);
}

TEST(TspTest, EvenGridTourHasLengthN) {
  // An m x m unit grid with m even has an optimal tour of length m * m.
  const int m = 8;
  std::vector<Eigen::Vector2d> pts;
  for (int i = 0; i < m; ++i) {
    for (int j = 0; j < m; ++j) pts.push_back({static_cast<double>(i), static_cast<double>(j)});
  }
  const TspResult r = SolveTsp(TspInstance::FromPoints(pts), IterationLimited(500));
  EXPECT_NEAR(r.length, m * m, 1e-9);
}

TEST(TspTest, OpenPathOnALineGoesToTheNearerEndFirst) {
  // Nodes at x = 0..10, start at x = 3: best path 3 -> 0 -> 10, length 3 + 10.
  std::vector<Eigen::Vector2d> pts;
  for (int i = 0; i <= 10; ++i) pts.push_back({static_cast<double>((i * 7) % 11), 0.0});
  const TspInstance inst = TspInstance::FromPoints(pts);
  TspOptions o = IterationLimited(100);
  o.open_path = true;
  o.start_node = 2;  // (2 * 7) % 11 = 3
  const TspResult r = SolveTsp(inst, o);
  EXPECT_EQ(r.tour.front(), 2);
  EXPECT_NEAR(r.length, 13.0, 1e-9);
  EXPECT_NEAR(TourLength(inst, r.tour, /*closed=*/false), r.length, 1e-9);
}

TEST(TspTest, MatchesBruteForceOnTinyInstances) {
  for (int n = 3; n <= 9; ++n) {
    for (const bool symmetric : {true, false}) {
      for (const bool open_path : {false, true}) {
        const uint32_t seed = 100 * n + 10 * symmetric + open_path;
        const TspInstance inst = TspInstance::FromMatrix(n, RandomMatrix(n, seed, symmetric));
        EXPECT_EQ(inst.symmetric(), symmetric || n <= 1);
        TspOptions o = IterationLimited(300, seed);
        o.open_path = open_path;
        o.start_node = n / 2;
        const TspResult r = SolveTsp(inst, o);
        SCOPED_TRACE("n=" + std::to_string(n) + " symmetric=" + std::to_string(symmetric) +
                     " open=" + std::to_string(open_path));
        ASSERT_TRUE(IsPermutation(r.tour, n));
        EXPECT_EQ(r.tour.front(), n / 2);
        EXPECT_DOUBLE_EQ(r.length, BruteForce(inst, open_path, n / 2));
        EXPECT_DOUBLE_EQ(r.length, TourLength(inst, r.tour, !open_path));
      }
    }
  }
}

TEST(TspTest, AsymmetricRingIsFound) {
  // cost(i, i+1) = 1 around a ring, everything else 50: the optimum is the ring, length n, and
  // its reverse costs 50 n.
  const int n = 60;
  std::vector<double> m(n * n, 50.0);
  std::vector<int> perm(n);
  std::iota(perm.begin(), perm.end(), 0);
  std::shuffle(perm.begin(), perm.end(), std::mt19937(7));
  for (int k = 0; k < n; ++k) m[perm[k] * n + perm[(k + 1) % n]] = 1.0;
  const TspInstance inst = TspInstance::FromMatrix(n, m);
  ASSERT_FALSE(inst.symmetric());
  const TspResult r = SolveTsp(inst, IterationLimited(2000));
  EXPECT_DOUBLE_EQ(r.length, n);
  TspOptions o = IterationLimited(2000);
  o.open_path = true;
  o.start_node = perm[5];
  const TspResult p = SolveTsp(inst, o);
  EXPECT_EQ(p.tour.front(), perm[5]);
  EXPECT_DOUBLE_EQ(p.length, n - 1);
}

TEST(TspTest, RandomInstancesGivePermutationsFromTheStart) {
  for (const bool open_path : {false, true}) {
    for (uint32_t seed = 1; seed <= 3; ++seed) {
      const int n = 150 + 50 * seed;
      const TspInstance inst = TspInstance::FromPoints(RandomPoints(n, seed), true);
      TspOptions o = IterationLimited(200, seed);
      o.open_path = open_path;
      o.start_node = static_cast<int>(seed * 37) % n;
      const TspResult r = SolveTsp(inst, o);
      ASSERT_TRUE(IsPermutation(r.tour, n));
      EXPECT_EQ(r.tour.front(), o.start_node);
      EXPECT_EQ(r.iterations, 200);
      EXPECT_EQ(r.status, TspStatus::kIterationLimit);
      EXPECT_DOUBLE_EQ(r.length, TourLength(inst, r.tour, !open_path));
    }
  }
}

TEST(TspTest, LocalSearchNeverLengthensATour) {
  for (const bool symmetric : {true, false}) {
    for (uint32_t seed = 1; seed <= 4; ++seed) {
      const int n = 120;
      const TspInstance inst = TspInstance::FromMatrix(n, RandomMatrix(n, seed, symmetric));
      std::vector<int> initial(n);
      std::iota(initial.begin(), initial.end(), 0);
      std::shuffle(initial.begin(), initial.end(), std::mt19937(seed));
      const double before = TourLength(inst, initial);
      const TspResult local = ImproveTour(inst, initial, IterationLimited(0, seed));
      EXPECT_LT(local.length, before);
      const TspResult more = ImproveTour(inst, local.tour, IterationLimited(300, seed));
      EXPECT_LE(more.length, local.length);
      ASSERT_TRUE(IsPermutation(more.tour, n));
    }
  }
}

TEST(TspTest, MoreIterationsNeverGiveALongerTour) {
  const TspInstance inst = TspInstance::FromPoints(RandomPoints(300, 11), true);
  double previous = std::numeric_limits<double>::infinity();
  for (const int64_t it : {0, 10, 100, 1000}) {
    const TspResult r = SolveTsp(inst, IterationLimited(it, 5));
    EXPECT_LE(r.length, previous) << it << " iterations";
    previous = r.length;
  }
}

TEST(TspTest, SameSeedSameTour) {
  const TspInstance inst = TspInstance::FromPoints(RandomPoints(400, 3));
  const TspResult a = SolveTsp(inst, IterationLimited(500, 9));
  const TspResult b = SolveTsp(inst, IterationLimited(500, 9));
  EXPECT_EQ(a.tour, b.tour);
  EXPECT_EQ(a.length, b.length);
}

TEST(TspTest, PointsAndTheirMatrixGiveTheSameLength) {
  const auto pts = RandomPoints(200, 21);
  const int n = static_cast<int>(pts.size());
  const TspInstance by_points = TspInstance::FromPoints(pts, true);
  std::vector<double> m(n * n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) m[i * n + j] = by_points.Cost(i, j);
  }
  const TspInstance by_matrix = TspInstance::FromMatrix(n, m);
  const std::vector<int> tour = SolveTsp(by_points, IterationLimited(100)).tour;
  EXPECT_EQ(TourLength(by_points, tour), TourLength(by_matrix, tour));
  EXPECT_EQ(by_points.Cost(0, 1), std::floor((pts[0] - pts[1]).norm() + 0.5));
}

TEST(TspTest, TimeLimitIsHonoured) {
  const TspInstance inst = TspInstance::FromPoints(RandomPoints(3000, 4));
  TspOptions o;
  o.time_limit_s = 0.2;
  const TspResult r = SolveTsp(inst, o);
  EXPECT_EQ(r.status, TspStatus::kTimeLimit);
  EXPECT_LT(r.time_s, 0.4);
  EXPECT_TRUE(IsPermutation(r.tour, 3000));
  EXPECT_GT(r.time_to_best_s, 0.0);
  EXPECT_LE(r.time_to_best_s, r.time_s);
}

TEST(TspTest, TimeToBestStopsAtTheLastImprovement) {
  // Points on a circle: the optimum is found early and the rest of the budget is spent
  // without improving it.
  std::vector<Eigen::Vector2d> pts;
  for (int i = 0; i < 60; ++i) {
    pts.emplace_back(std::cos(2 * M_PI * i / 60), std::sin(2 * M_PI * i / 60));
  }
  TspOptions o;
  o.time_limit_s = 0.3;
  const TspResult r = SolveTsp(TspInstance::FromPoints(pts), o);
  EXPECT_NEAR(r.length, 60 * 2 * std::sin(M_PI / 60), 1e-9);
  EXPECT_LT(r.time_to_best_s, 0.5 * r.time_s);
}

TEST(TspTest, StallLimitStops) {
  const TspInstance inst = TspInstance::FromPoints(RandomPoints(30, 8));
  TspOptions o = IterationLimited(-1);
  o.max_stall_iterations = 50;
  const TspResult r = SolveTsp(inst, o);
  EXPECT_EQ(r.status, TspStatus::kStalled);
  EXPECT_GE(r.iterations, 50);
}

TEST(TspTest, TinyInstancesAreSolvedExactly) {
  const TspInstance one = TspInstance::FromPoints({{1.0, 2.0}});
  const TspResult r1 = SolveTsp(one);
  EXPECT_EQ(r1.tour, std::vector<int>{0});
  EXPECT_EQ(r1.length, 0.0);
  const TspResult r4 = SolveTsp(TspInstance::FromPoints({{0, 0}, {1, 1}, {1, 0}, {0, 1}}));
  EXPECT_EQ(r4.status, TspStatus::kOptimal);
  EXPECT_DOUBLE_EQ(r4.length, 4.0);
}

TEST(TspTest, BadInputThrowsWithAMessage) {
  EXPECT_THROW(TspInstance::FromMatrix(2, {0, 1, 1}), std::invalid_argument);
  EXPECT_THROW(TspInstance::FromPoints({}), std::invalid_argument);
  const TspInstance inst = TspInstance::FromPoints(RandomPoints(10, 1));
  TspOptions o;
  o.start_node = 10;
  EXPECT_EQ(test::ErrorText<std::invalid_argument>([&] { SolveTsp(inst, o); }),
            "TspOptions.start_node 10 is outside 0..9");
  EXPECT_THROW(ImproveTour(inst, {0, 1, 2}), std::invalid_argument);
  EXPECT_THROW(ImproveTour(inst, {0, 1, 2, 3, 4, 5, 6, 7, 8, 8}), std::invalid_argument);
}

}  // namespace
}  // namespace asip
