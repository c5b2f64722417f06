// Splitting a tour into sorties: a hand-timed case whose best split is known, the dynamic
// programme against a brute force over every cut set (and landing point) on tiny tours, every
// sortie within the budget with its time the flight-time estimate of its own path, the
// rotations, and the error texts.
#include "global/sorties.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "testing/errors.h"
#include "world/flight_time.h"

namespace asip {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::vector<Vec3> Straight(const Vec3& a, const Vec3& b) { return {a, b}; }

Plan TourOf(const std::vector<Vec3>& points, const std::vector<double>& yaws = {}) {
  Plan plan;
  for (size_t i = 0; i < points.size(); ++i) {
    Viewpoint v;
    v.id = static_cast<int>(i);
    v.p = points[i];
    v.yaw = yaws.empty() ? 0.0 : yaws[i];
    plan.viewpoints.push_back(v);
  }
  return plan;
}

// The estimate of one sortie from home through the viewpoints [first, last] down at land.
double SortieTime(const Plan& tour, size_t first, size_t last, const Vec3& home, const Vec3& land,
                  const UavLimits& uav) {
  Plan s;
  s.path.push_back(home);
  for (size_t k = first; k <= last; ++k) {
    s.viewpoints.push_back(tour.viewpoints[k]);
    s.path.push_back(tour.viewpoints[k].p);
  }
  s.path.push_back(land);
  return EstimateFlightTime(s, uav).total_s;
}

// Least total time over every cut set of the tour (no rotation) and every landing point of
// every sortie, each sortie within budget; +inf when none fits.
double BruteForce(const Plan& tour, const std::vector<Vec3>& homes, const UavLimits& uav,
                  double budget) {
  const size_t n = tour.viewpoints.size();
  double best = kInf;
  for (uint32_t cuts = 0; cuts < (1u << (n - 1)); ++cuts) {
    std::vector<std::pair<size_t, size_t>> runs;
    size_t first = 0;
    for (size_t k = 0; k < n; ++k) {
      if (k + 1 == n || (cuts >> k & 1u)) {
        runs.push_back({first, k});
        first = k + 1;
      }
    }
    size_t choices = 1;
    for (size_t r = 0; r < runs.size(); ++r) choices *= homes.size();
    for (size_t c = 0; c < choices; ++c) {
      double total = 0.0;
      size_t at = 0, code = c;
      for (const auto& [a, b] : runs) {
        const size_t land = code % homes.size();
        code /= homes.size();
        const double t = SortieTime(tour, a, b, homes[at], homes[land], uav);
        total += t > budget ? kInf : t;
        at = land;
      }
      best = std::min(best, total);
    }
  }
  return best;
}

TEST(Sorties, HandTimedSplit) {
  // v = a = 1: a rest-to-rest leg of d >= 1 m takes d + 1 s. Tour A (10 m), B (12 m), C
  // (-10 m) from home 0: {A, B} takes 11 + 3 + 13 = 27 s, {C} 22 s; {A, B, C} 48 s and
  // {A}, {B, C} (22 + 47 s) do not fit 30 s; {A}, {B}, {C} takes 70 s.
  const Plan tour = TourOf({{10, 0, 1}, {12, 0, 1}, {-10, 0, 1}});
  SortieOptions o;
  o.max_flight_s = 37.5;
  o.reserve = 0.2;  // 30 s
  const SortieSplit split = SplitIntoSorties(tour, {{0, 0, 1}}, Straight, UavLimits{}, o);
  ASSERT_EQ(split.sorties.size(), 2u);
  EXPECT_EQ(split.sorties[0].viewpoints, (std::vector<int>{0, 1}));
  EXPECT_EQ(split.sorties[1].viewpoints, (std::vector<int>{2}));
  EXPECT_NEAR(split.sorties[0].flight_time_s, 27.0, 1e-9);
  EXPECT_NEAR(split.sorties[1].flight_time_s, 22.0, 1e-9);
  EXPECT_NEAR(split.total_s, 49.0, 1e-9);
  EXPECT_NEAR(split.single_s, 11.0 + 3.0 + 23.0, 1e-9);
  EXPECT_NEAR(split.max_sortie_s, 27.0, 1e-9);
  EXPECT_EQ(split.rotation, 0);  // the rotation C, A, B ties and the first is kept
  EXPECT_EQ(split.sorties[0].path,
            (std::vector<Vec3>{{0, 0, 1}, {10, 0, 1}, {12, 0, 1}, {0, 0, 1}}));
  EXPECT_EQ(split.sorties[1].home, Vec3(0, 0, 1));
  EXPECT_EQ(split.sorties[1].land, Vec3(0, 0, 1));
  EXPECT_EQ(split.sorties[1].id, 1);
}

TEST(Sorties, DynamicProgrammeMatchesBruteForce) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> xy(-8, 8), z(0.5, 2.5), yaw(-kPi, kPi);
  int compared = 0;
  for (int trial = 0; trial < 12; ++trial) {
    std::vector<Vec3> pts;
    std::vector<double> yaws;
    for (int k = 0; k < 7; ++k) {
      pts.push_back({xy(rng), xy(rng), z(rng)});
      yaws.push_back(yaw(rng));
    }
    const Plan tour = TourOf(pts, yaws);
    std::vector<Vec3> homes = {{0, 0, 1}};
    if (trial % 2 == 1) homes.push_back({6, -6, 1});  // a landing point
    SortieOptions o;
    o.max_rotations = 1;
    o.reverse = false;
    o.reserve = 0.25;
    o.max_flight_s = (30.0 + 5.0 * trial) / (1 - o.reserve);
    const double brute = BruteForce(tour, homes, UavLimits{}, SortieBudget(o));
    if (!std::isfinite(brute)) continue;
    const SortieSplit split = SplitIntoSorties(tour, homes, Straight, UavLimits{}, o);
    EXPECT_NEAR(split.total_s, brute, 1e-6) << "trial " << trial;
    ++compared;
    // Every sortie fits, and its time is the estimate of its own path.
    int flown = 0;
    for (const Sortie& s : split.sorties) {
      EXPECT_LE(s.flight_time_s, SortieBudget(o) + 1e-9);
      Plan p;
      p.path = s.path;
      for (int id : s.viewpoints) p.viewpoints.push_back(tour.viewpoints[static_cast<size_t>(id)]);
      EXPECT_NEAR(EstimateFlightTime(p, UavLimits{}).total_s, s.flight_time_s, 1e-9);
      EXPECT_EQ(s.path.front(), s.home);
      EXPECT_EQ(s.path.back(), s.land);
      for (int id : s.viewpoints) EXPECT_EQ(id, flown++);
    }
    EXPECT_EQ(flown, 7);
    EXPECT_EQ(split.sorties.front().home, homes[0]);
    for (size_t k = 1; k < split.sorties.size(); ++k) {
      EXPECT_EQ(split.sorties[k].home, split.sorties[k - 1].land);
    }
  }
  EXPECT_GE(compared, 8);  // the budgets are such that most trials have a split
}

TEST(Sorties, RotationsAreNoWorseThanTheTourStart) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> xy(-10, 10);
  std::vector<Vec3> pts;
  for (int k = 0; k < 9; ++k) pts.push_back({xy(rng), xy(rng), 1.0});
  const Plan tour = TourOf(pts);
  SortieOptions o;
  o.max_flight_s = 60.0;
  o.max_rotations = 1;
  o.reverse = false;
  const SortieSplit fixed = SplitIntoSorties(tour, {{0, 0, 1}}, Straight, UavLimits{}, o);
  o.max_rotations = 100;
  const SortieSplit rotated = SplitIntoSorties(tour, {{0, 0, 1}}, Straight, UavLimits{}, o);
  EXPECT_EQ(rotated.rotations_tried, 9);
  EXPECT_LE(rotated.total_s, fixed.total_s + 1e-9);
  // The rotated split flies the tour from position `rotation` on, around the closed tour.
  std::vector<int> order;
  for (const Sortie& s : rotated.sorties)
    order.insert(order.end(), s.viewpoints.begin(), s.viewpoints.end());
  ASSERT_EQ(order.size(), 9u);
  for (size_t m = 0; m < 9; ++m) {
    EXPECT_EQ(order[m], static_cast<int>((static_cast<size_t>(rotated.rotation) + m) % 9));
  }
  // Both directions: no worse, and a backward split flies the reversed tour from its rotation.
  o.reverse = true;
  const SortieSplit both = SplitIntoSorties(tour, {{0, 0, 1}}, Straight, UavLimits{}, o);
  EXPECT_EQ(both.rotations_tried, 18);
  EXPECT_LE(both.total_s, rotated.total_s + 1e-9);
  order.clear();
  for (const Sortie& s : both.sorties)
    order.insert(order.end(), s.viewpoints.begin(), s.viewpoints.end());
  ASSERT_EQ(order.size(), 9u);
  for (size_t m = 0; m < 9; ++m) {
    const size_t pos = (static_cast<size_t>(both.rotation) + m) % 9;
    EXPECT_EQ(order[m], static_cast<int>(both.reversed ? 8 - pos : pos));
  }
}

TEST(Sorties, ErrorTexts) {
  SortieOptions o;
  o.max_flight_s = 30.0;  // 24 s with the 20 % reserve
  const Plan far = TourOf({{2, 0, 1}, {20, 0, 1}});
  EXPECT_EQ(test::OneLineErrorText<SortieError>([&] {
              SplitIntoSorties(far, {{0, 0, 1}}, Straight, UavLimits{}, o);
            }),
            "viewpoint 1 at (20.00, 0.00, 1.00): its round trip from the take-off point takes "
            "42.0 s, more than the 24.0 s a sortie may fly (30 s less the 20 % reserve)");
  // No path back from the viewpoint to any home.
  const LegPath one_way = [](const Vec3& a, const Vec3& b) {
    return b.x() < 1.0 && a.x() > 1.0 ? std::vector<Vec3>{} : Straight(a, b);
  };
  EXPECT_EQ(test::OneLineErrorText<SortieError>([&] {
              SplitIntoSorties(TourOf({{2, 0, 1}}), {{0, 0, 1}}, one_way, UavLimits{}, o);
            }),
            "viewpoint 0 at (2.00, 0.00, 1.00): its round trip from the take-off point has no "
            "path, more than the 24.0 s a sortie may fly (30 s less the 20 % reserve)");
  // Each viewpoint fits from the landing point at 40 m, but the first sortie takes off 38 m away.
  EXPECT_EQ(
      test::OneLineErrorText<SortieError>([&] {
        SplitIntoSorties(TourOf({{38, 0, 1}}), {{0, 0, 1}, {40, 0, 1}}, Straight, UavLimits{}, o);
      }),
      "no split into sorties of at most 24.0 s lands at reachable landing points");
  o.reserve = 0.95;
  EXPECT_EQ(test::OneLineErrorText<std::invalid_argument>([&] {
              SplitIntoSorties(far, {{0, 0, 1}}, Straight, UavLimits{}, o);
            }),
            "sorties: max_flight_s (30) must be positive, reserve (0.95) in [0, 0.9], "
            "max_rotations (256) at least 1, and a take-off point given");
}

}  // namespace
}  // namespace asip
