// The incremental distance field: hand-computed distances, and bit-for-bit agreement with the
// full transform (DistanceField over a window equal to the map) and with brute force after
// random sequences of insertions and occupied -> free changes, in both unknown modes, and
// across a change log that dropped entries.
#include "sensing/incremental_distance_field.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace asip {
namespace {

constexpr float kOccupied = 3.0f, kFree = -1.0f;

// A 31 x 31 x 21 map, and the DistanceField whose window is exactly the map.
struct Fixture {
  VoxelMap map{Vec3(0, 0, 0), Vec3(3.0, 3.0, 2.0)};
  DistanceField Full(UnknownAs unknown = UnknownAs::kFree) const {
    DistanceFieldOptions o;
    o.half_extent_m = Vec3(1.5, 1.5, 1.0);
    o.unknown = unknown;
    DistanceField df(o);
    df.Update(map, map.CenterOf(Vec3i(15, 15, 10)));
    return df;
  }
};

// Every voxel's value equals the full transform's, to the bit; returns the voxels compared.
int ExpectSameAsFull(const Fixture& fx, const IncrementalDistanceField& f, UnknownAs unknown) {
  const DistanceField full = fx.Full(unknown);
  EXPECT_EQ(full.lo(), f.lo());
  EXPECT_EQ(full.size(), f.size());
  EXPECT_EQ(full.max_distance(), f.max_distance());
  int compared = 0, wrong = 0;
  const Vec3i n = f.size();
  for (int z = 0; z < n.z(); ++z)
    for (int y = 0; y < n.y(); ++y)
      for (int x = 0; x < n.x(); ++x, ++compared) {
        const Vec3i k(x, y, z);
        if (full.DistanceAt(k) != f.DistanceAt(k) && ++wrong <= 5) {
          ADD_FAILURE() << "voxel " << k.transpose() << ": " << f.DistanceAt(k) << " vs full "
                        << full.DistanceAt(k);
        }
      }
  EXPECT_EQ(wrong, 0);
  return compared;
}

TEST(IncrementalDistanceField, OneOccupiedVoxelThenItsRemoval) {
  Fixture fx;
  IncrementalDistanceField f;
  f.Update(fx.map);  // empty map: the cap everywhere
  EXPECT_TRUE(f.rebuilt());
  EXPECT_DOUBLE_EQ(f.DistanceAt(Vec3i(3, 4, 5)), f.max_distance());
  fx.map.SetLogOdds(Vec3i(10, 10, 10), kOccupied);
  f.Update(fx.map);
  EXPECT_FALSE(f.rebuilt());
  ASSERT_EQ(f.flipped().size(), 1u);
  EXPECT_EQ(f.flipped()[0], Vec3i(10, 10, 10));
  EXPECT_NEAR(f.DistanceAt(Vec3i(13, 14, 10)), 0.5, 1e-6);  // 3-4-5
  EXPECT_NEAR(f.DistanceAt(Vec3i(11, 11, 11)), 0.1 * std::sqrt(3.0), 1e-6);
  EXPECT_NEAR(f.DistanceAt(Vec3i(10, 10, 10)), -0.1, 1e-6);  // its free neighbour
  EXPECT_NEAR(f.DistanceAt(Vec3i(30, 30, 20)), 0.1 * std::sqrt(400.0 + 400.0 + 100.0), 1e-6);
  fx.map.SetLogOdds(Vec3i(10, 10, 10), kFree);
  f.Update(fx.map);
  EXPECT_DOUBLE_EQ(f.DistanceAt(Vec3i(13, 14, 10)), f.max_distance());
  EXPECT_DOUBLE_EQ(f.DistanceAt(Vec3i(10, 10, 10)), f.max_distance());
  EXPECT_EQ(f.full_updates(), 1);
  EXPECT_EQ(f.flips(), 2);
  // Outside the grid: the cap.
  EXPECT_DOUBLE_EQ(f.DistanceAt(Vec3i(-1, 0, 0)), f.max_distance());
}

// Random batches of changes: boxes and scattered voxels made occupied, some of them freed
// again, some voxels written twice; compared with the full transform after every batch.
void RandomSequence(UnknownAs unknown, uint64_t seed) {
  Fixture fx;
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int> ux(0, 30), uz(0, 20), side(1, 6), count(1, 40);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  IncrementalDistanceField f(unknown);
  f.Update(fx.map);
  std::vector<Vec3i> occupied;
  int compared = 0;
  for (int batch = 0; batch < 12; ++batch) {
    const double r = u(rng);
    if (r < 0.3) {  // a solid box
      const Vec3i lo(ux(rng), ux(rng), uz(rng));
      const Vec3i s(side(rng), side(rng), side(rng));
      for (int z = lo.z(); z < std::min(lo.z() + s.z(), 21); ++z)
        for (int y = lo.y(); y < std::min(lo.y() + s.y(), 31); ++y)
          for (int x = lo.x(); x < std::min(lo.x() + s.x(), 31); ++x) {
            fx.map.SetLogOdds(Vec3i(x, y, z), kOccupied);
            occupied.emplace_back(x, y, z);
          }
    } else if (r < 0.6 || occupied.empty()) {  // scattered returns and observed free space
      for (int i = count(rng); i > 0; --i) {
        const Vec3i k(ux(rng), ux(rng), uz(rng));
        fx.map.SetLogOdds(k, u(rng) < 0.6 ? kOccupied : kFree);
        if (fx.map.StateAt(k) == VoxelState::kOccupied) occupied.push_back(k);
      }
    } else {  // occupied -> free, and one of them back
      for (int i = count(rng); i > 0 && !occupied.empty(); --i) {
        const size_t j = std::uniform_int_distribution<size_t>(0, occupied.size() - 1)(rng);
        fx.map.SetLogOdds(occupied[j], kFree);
        if (i == 1) fx.map.SetLogOdds(occupied[j], kOccupied);
        occupied.erase(occupied.begin() + j);
      }
    }
    f.Update(fx.map);
    EXPECT_FALSE(f.rebuilt());
    compared += ExpectSameAsFull(fx, f, unknown);
  }
  EXPECT_EQ(f.full_updates(), 1);
  EXPECT_GT(f.flips(), 100);
  EXPECT_EQ(compared, 12 * 31 * 31 * 21);
}

TEST(IncrementalDistanceField, SameAsTheFullTransformOverRandomChanges) {
  for (uint64_t seed : {1, 2, 3}) RandomSequence(UnknownAs::kFree, seed);
}

TEST(IncrementalDistanceField, SameAsTheFullTransformWithUnknownAsOccupied) {
  RandomSequence(UnknownAs::kOccupied, 4);
}

TEST(IncrementalDistanceField, MatchesBruteForceOnASmallMap) {
  VoxelMap map(Vec3(0, 0, 0), Vec3(1.2, 0.9, 0.7));  // 12 x 9 x 7
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  IncrementalDistanceField f;
  f.Update(map);
  const Vec3i n = map.size();
  for (int round = 0; round < 6; ++round) {
    for (int i = 0; i < 25; ++i) {
      const Vec3i k(static_cast<int>(u(rng) * n.x()), static_cast<int>(u(rng) * n.y()),
                    static_cast<int>(u(rng) * n.z()));
      map.SetLogOdds(k, u(rng) < 0.7 ? kOccupied : kFree);
    }
    f.Update(map);
    std::vector<Vec3i> occ, other;
    for (int z = 0; z < n.z(); ++z)
      for (int y = 0; y < n.y(); ++y)
        for (int x = 0; x < n.x(); ++x)
          (map.StateAt(Vec3i(x, y, z)) == VoxelState::kOccupied ? occ : other)
              .emplace_back(x, y, z);
    auto nearest = [](const Vec3i& k, const std::vector<Vec3i>& set) {
      int best = std::numeric_limits<int>::max();
      for (const Vec3i& s : set) best = std::min(best, (s - k).squaredNorm());
      return std::sqrt(static_cast<double>(best)) * 0.1;
    };
    for (const Vec3i& k : other) ASSERT_NEAR(f.DistanceAt(k), nearest(k, occ), 1e-6) << k;
    for (const Vec3i& k : occ) ASSERT_NEAR(f.DistanceAt(k), -nearest(k, other), 1e-6) << k;
  }
}

TEST(IncrementalDistanceField, RebuildsWhenTheChangeLogDroppedEntries) {
  Fixture fx;
  IncrementalDistanceField f;
  fx.map.SetLogOdds(Vec3i(5, 5, 5), kOccupied);
  f.Update(fx.map);
  // More changes than the log keeps: the field cannot replay them and runs the full transform.
  for (size_t i = 0; i < VoxelMap::kChangeLogMax / 2 + 1; ++i) {
    fx.map.SetLogOdds(Vec3i(20, 20, 10), kOccupied);
    fx.map.SetLogOdds(Vec3i(20, 20, 10), kFree);
  }
  fx.map.SetLogOdds(Vec3i(25, 6, 3), kOccupied);
  f.Update(fx.map);
  EXPECT_TRUE(f.rebuilt());
  EXPECT_EQ(f.full_updates(), 2);
  ExpectSameAsFull(fx, f, UnknownAs::kFree);
  // A different map of the same grid is not read from this one's log.
  VoxelMap other(Vec3(0, 0, 0), Vec3(3.0, 3.0, 2.0));
  f.Update(other);
  EXPECT_TRUE(f.rebuilt());
  EXPECT_DOUBLE_EQ(f.DistanceAt(Vec3i(25, 6, 3)), f.max_distance());
}

}  // namespace
}  // namespace asip
