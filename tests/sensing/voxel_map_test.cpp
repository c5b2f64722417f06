// The live voxel map: log-odds after k updates against the formula, free / occupied / unknown
// after a scan, once-per-scan updates, seeding from the reference map, queries, size limits.
#include "sensing/voxel_map.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "sensing/depth_camera.h"
#include "testing/errors.h"
#include "testing/scenes.h"

namespace asip {
namespace {

VoxelMap SmallMap() { return VoxelMap(Vec3(0, 0, 0), Vec3(4, 4, 2)); }

using test::RectRoom;

TEST(VoxelMap, LatticeIsOctomapsAndBoundsAreWholeVoxels) {
  const VoxelMap m(Vec3(-0.05, 0.0, 0.0), Vec3(1.0, 0.95, 0.3));
  EXPECT_EQ(m.lo(), Vec3i(-1, 0, 0));
  EXPECT_EQ(m.size(), Vec3i(12, 10, 4));  // max corner's voxel included
  EXPECT_EQ(m.IndexOf(Vec3(0.0, -0.01, 0.19)), Vec3i(0, -1, 1));
  EXPECT_TRUE(m.CenterOf(Vec3i(2, 0, -1)).isApprox(Vec3(0.25, 0.05, -0.05)));
  EXPECT_EQ(m.CountState(VoxelState::kUnknown), m.voxel_count());
}

TEST(VoxelMap, LogOddsAfterKHitsAndMissesFollowTheFormula) {
  VoxelMap m = SmallMap();
  const Vec3 origin(0.55, 0.55, 1.05), target(2.05, 0.55, 1.05);
  const float lh = std::log(0.7f / 0.3f), lm = std::log(0.35f / 0.65f);
  EXPECT_NEAR(m.hit_log_odds(), lh, 1e-6);
  EXPECT_NEAR(m.miss_log_odds(), lm, 1e-6);
  const Vec3i t = m.IndexOf(target), mid = m.IndexOf(Vec3(1.25, 0.55, 1.05));
  for (int k = 1; k <= 6; ++k) {
    m.InsertRays(origin, {target}, {1});
    EXPECT_NEAR(m.LogOddsAt(t), std::min(k * lh, std::log(0.97f / 0.03f)), 1e-5) << k;
    EXPECT_NEAR(m.LogOddsAt(mid), std::max(k * lm, std::log(0.12f / 0.88f)), 1e-5) << k;
  }
  // Clamped at 0.97 and 0.12.
  EXPECT_NEAR(m.LogOddsAt(t), m.max_log_odds(), 1e-6);
  EXPECT_NEAR(m.LogOddsAt(mid), m.min_log_odds(), 1e-6);
  // Then k misses through the old return: 3.476 - k * 0.619 stays occupied while >= 0.
  for (int k = 1; k <= 6; ++k) {
    m.InsertRays(origin, {Vec3(3.05, 0.55, 1.05)}, {0});
    const float l = std::max(m.max_log_odds() + k * lm, m.min_log_odds());
    EXPECT_NEAR(m.LogOddsAt(t), l, 1e-5) << k;
    EXPECT_EQ(m.StateAt(t), l >= 0 ? VoxelState::kOccupied : VoxelState::kFree) << k;
  }
}

TEST(VoxelMap, ScanLeavesFreeOccupiedAndUnknown) {
  VoxelMap m = SmallMap();
  const Vec3 o(0.55, 2.05, 1.05);
  m.InsertRays(o, {Vec3(3.05, 2.05, 1.05), Vec3(0.55, 3.55, 1.05)}, {1, 0});
  // Hit ray: 25 voxels from x = 0.5 to 3.0, the last occupied.
  EXPECT_EQ(m.State(Vec3(0.55, 2.05, 1.05)), VoxelState::kFree);
  EXPECT_EQ(m.State(Vec3(2.95, 2.05, 1.05)), VoxelState::kFree);
  EXPECT_EQ(m.State(Vec3(3.05, 2.05, 1.05)), VoxelState::kOccupied);
  EXPECT_EQ(m.State(Vec3(3.15, 2.05, 1.05)), VoxelState::kUnknown);
  // Miss ray: free up to its end voxel, which itself stays unknown.
  EXPECT_EQ(m.State(Vec3(0.55, 3.45, 1.05)), VoxelState::kFree);
  EXPECT_EQ(m.State(Vec3(0.55, 3.55, 1.05)), VoxelState::kUnknown);
  EXPECT_EQ(m.State(Vec3(1.55, 3.05, 1.05)), VoxelState::kUnknown);
  EXPECT_EQ(m.CountState(VoxelState::kOccupied), 1);
  EXPECT_EQ(m.CountState(VoxelState::kFree), 25 + 14);  // the origin voxel is shared
  // Outside the grid: unknown, and never written.
  EXPECT_EQ(m.State(Vec3(-1, 2, 1)), VoxelState::kUnknown);
  m.InsertRays(o, {Vec3(6.05, 2.05, 1.05)}, {1});
  EXPECT_EQ(m.State(Vec3(3.95, 2.05, 1.05)), VoxelState::kFree);
}

TEST(VoxelMap, EachVoxelIsUpdatedOncePerScanAndAReturnWins) {
  VoxelMap m = SmallMap();
  const Vec3 o(0.55, 0.55, 0.55);
  // Two rays through the same voxels, and a third whose return lies on the first's path.
  m.InsertRays(o, {Vec3(3.05, 0.55, 0.55), Vec3(3.05, 0.55, 0.55), Vec3(2.05, 0.55, 0.55)},
               {1, 1, 1});
  EXPECT_NEAR(m.LogOddsAt(m.IndexOf(Vec3(1.05, 0.55, 0.55))), m.miss_log_odds(), 1e-6);
  EXPECT_NEAR(m.LogOddsAt(m.IndexOf(Vec3(3.05, 0.55, 0.55))), m.hit_log_odds(), 1e-6);
  EXPECT_NEAR(m.LogOddsAt(m.IndexOf(Vec3(2.05, 0.55, 0.55))), m.hit_log_odds(), 1e-6);
}

TEST(VoxelMap, InsertMaxRangeTurnsFarReturnsIntoFreeRays) {
  VoxelMapOptions o;
  o.insert_max_range_m = 1.0;
  VoxelMap m(Vec3(0, 0, 0), Vec3(4, 4, 2), o);
  m.InsertRays(Vec3(0.55, 0.55, 0.55), {Vec3(3.05, 0.55, 0.55)}, {1});
  EXPECT_EQ(m.State(Vec3(1.45, 0.55, 0.55)), VoxelState::kFree);
  EXPECT_EQ(m.State(Vec3(1.65, 0.55, 0.55)), VoxelState::kUnknown);
  EXPECT_EQ(m.CountState(VoxelState::kOccupied), 0);
}

TEST(VoxelMap, DiagonalRayVisitsAFaceConnectedChain) {
  VoxelMap m = SmallMap();
  const Vec3 a(0.53, 0.57, 0.51), b(2.91, 1.73, 1.38);
  m.InsertRays(a, {b}, {1});
  // Amanatides-Woo: one voxel per crossed face, so |di| + |dj| + |dk| free voxels.
  const Vec3i d = (m.IndexOf(b) - m.IndexOf(a)).cwiseAbs();
  EXPECT_EQ(m.CountState(VoxelState::kFree), d.sum());
  // Every free voxel is crossed by the segment (its distance to the line is below the half
  // diagonal).
  const Vec3 u = (b - a).normalized();
  for (int z = 0; z < m.size().z(); ++z)
    for (int y = 0; y < m.size().y(); ++y)
      for (int x = 0; x < m.size().x(); ++x) {
        const Vec3i k = m.lo() + Vec3i(x, y, z);
        if (m.StateAt(k) != VoxelState::kFree) continue;
        const Vec3 c = m.CenterOf(k) - a;
        EXPECT_LT((c - c.dot(u) * u).norm(), 0.1 * std::sqrt(3.0) / 2);
      }
}

TEST(VoxelMap, RayFreeAndFirstOccupied) {
  VoxelMap m = SmallMap();
  const Vec3 o(0.55, 2.05, 1.05);
  m.InsertRays(o, {Vec3(3.05, 2.05, 1.05)}, {1});
  EXPECT_TRUE(m.RayFree(o, Vec3(2.95, 2.05, 1.05)));
  EXPECT_FALSE(m.RayFree(o, Vec3(3.5, 2.05, 1.05)));
  EXPECT_TRUE(m.IsOccupied(Vec3(3.01, 2.01, 1.01)));
  // Through unobserved space: free unless unknown counts as occupied.
  EXPECT_TRUE(m.RayFree(o, Vec3(0.55, 3.5, 1.05)));
  EXPECT_FALSE(m.RayFree(o, Vec3(0.55, 3.5, 1.05), UnknownAs::kOccupied));
  EXPECT_TRUE(m.RayFree(o, Vec3(2.5, 2.05, 1.05), UnknownAs::kOccupied));
  const std::optional<double> t = m.FirstOccupied(o, Vec3(3.9, 2.05, 1.05));
  ASSERT_TRUE(t.has_value());
  EXPECT_NEAR(*t, 3.0 - 0.55, 1e-9);  // enters the voxel [3.0, 3.1)
  EXPECT_FALSE(m.FirstOccupied(o, Vec3(0.55, 3.5, 1.05)).has_value());
}

TEST(VoxelMap, SeedFromSceneMarksWallsFloorAndCeiling) {
  Scene room = RectRoom(4, 3);
  room.walls.push_back({{{2.0, 0.5}, {2.0, 2.0}}, false, 0.2, ""});
  VoxelMap m = MakeSceneMap(room);
  EXPECT_EQ(m.lo().z(), -1);
  EXPECT_EQ(m.lo().z() + m.size().z(), 31);
  m.SeedFromScene(room);
  EXPECT_TRUE(m.IsOccupied(Vec3(2.0, 1.0, 1.5)));    // inside the wall
  EXPECT_TRUE(m.IsOccupied(Vec3(1.92, 1.0, 0.05)));  // its face, lowest layer
  EXPECT_FALSE(m.IsOccupied(Vec3(1.75, 1.0, 1.5)));
  EXPECT_EQ(m.State(Vec3(1.75, 1.0, 1.5)), VoxelState::kUnknown);
  EXPECT_TRUE(m.IsOccupied(Vec3(0.02, 1.5, 1.0)));   // boundary face
  EXPECT_TRUE(m.IsOccupied(Vec3(-0.2, 1.5, 1.0)));   // outside the boundary
  EXPECT_TRUE(m.IsOccupied(Vec3(1.0, 1.5, -0.05)));  // floor layer
  EXPECT_TRUE(m.IsOccupied(Vec3(1.0, 1.5, 3.05)));   // ceiling layer
  EXPECT_FALSE(m.IsOccupied(Vec3(1.0, 1.5, 2.95)));
  EXPECT_NEAR(m.LogOddsAt(m.IndexOf(Vec3(2.0, 1.0, 1.5))), m.max_log_odds(), 1e-6);
  EXPECT_FALSE(m.RayFree(Vec3(1.0, 1.0, 1.5), Vec3(3.0, 1.0, 1.5)));
  EXPECT_TRUE(m.RayFree(Vec3(1.0, 2.5, 1.5), Vec3(3.0, 2.5, 1.5)));
}

TEST(VoxelMap, LidarScanOfARoom) {
  const Scene room = RectRoom(10, 8);
  VoxelMap m = MakeSceneMap(room);
  const Vec3 p(3.05, 4.05, 1.55);
  const Scan scan = SimulateLidar(BuildSensorWorld(room), {p, 0.0}, LidarModel{});
  m.InsertScan(scan);
  int occupied = 0;
  for (size_t i = 0; i < scan.points.size(); ++i) occupied += m.IsOccupied(scan.points[i]);
  EXPECT_EQ(occupied, static_cast<int>(scan.points.size()));  // every return, walls and floor
  EXPECT_EQ(m.State(p), VoxelState::kFree);
  EXPECT_EQ(m.State(Vec3(6.05, 4.05, 1.55)), VoxelState::kFree);
  EXPECT_EQ(m.State(Vec3(-0.15, 4.05, 1.55)), VoxelState::kUnknown);  // behind the wall
  int free_midpoints = 0, blocked = 0;
  for (size_t i = 0; i < scan.points.size(); ++i) {
    free_midpoints += m.State(0.5 * (p + scan.points[i])) == VoxelState::kFree;
    blocked += !m.RayFree(p, scan.points[i]);  // the return's voxel ends every ray
  }
  EXPECT_EQ(free_midpoints, static_cast<int>(scan.points.size()));
  EXPECT_EQ(blocked, static_cast<int>(scan.points.size()));
  EXPECT_TRUE(m.RayFree(p, Vec3(9.5, 7.5, 2.5)));
}

TEST(VoxelMap, SeededWallsAreWatertightForSlantedAndCurvedWalls) {
  const Scene scene = test::GeneratedScene(4, 2);  // lines, arcs and circles at 15-degree steps
  VoxelMap m = MakeSceneMap(scene);
  m.SeedFromScene(scene);
  const OcclusionIndex occ = BuildOcclusion(scene, WorldKind::kReference);
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> u(0.5, 29.5);
  int crossing = 0;
  for (int i = 0; i < 3000; ++i) {
    const Vec3 a(u(rng), u(rng), 1.5), b(u(rng), u(rng), 1.5);
    if (!occ.WallsBlock(Xy(a), Xy(b))) continue;
    ++crossing;
    ASSERT_FALSE(m.RayFree(a, b)) << "segment " << i << " slips through a seeded wall";
  }
  EXPECT_GT(crossing, 1000);
}

TEST(VoxelMap, OptionsJsonRoundTrip) {
  VoxelMapOptions o;
  o.resolution_m = 0.05;
  o.insert_max_range_m = 12.0;
  const VoxelMapOptions back = VoxelMapOptionsFromJson(VoxelMapOptionsToJson(o));
  EXPECT_DOUBLE_EQ(back.resolution_m, 0.05);
  EXPECT_DOUBLE_EQ(back.insert_max_range_m, 12.0);
  EXPECT_DOUBLE_EQ(back.prob_hit, 0.7);
  EXPECT_EQ(back.max_voxels, o.max_voxels);
  EXPECT_EQ(test::ErrorText<std::runtime_error>([] {
              VoxelMapOptionsFromJson(nlohmann::json{{"prob_hit", "high"}});
            }),
            "prob_hit: not a number");
}

TEST(VoxelMap, RefusesAbsurdExtentsAndBadOptionsClearly) {
  const Scene room = RectRoom(30, 30);
  const VoxelMap m = MakeSceneMap(room);
  EXPECT_LT(m.voxel_count(), 3'100'000);  // 30.6 x 30.6 x 3.2 m at 0.1 m
  const std::string big = test::ErrorText<std::invalid_argument>(
      [] { VoxelMap absurd(Vec3(0, 0, 0), Vec3(1000, 1000, 3)); });
  EXPECT_NE(big.find("max_voxels"), std::string::npos) << big;
  VoxelMapOptions bad;
  bad.prob_hit = 0.4;
  EXPECT_THROW(VoxelMap(Vec3(0, 0, 0), Vec3(1, 1, 1), bad), std::invalid_argument);
  bad = {};
  bad.resolution_m = 0.0;
  EXPECT_THROW(VoxelMap(Vec3(0, 0, 0), Vec3(1, 1, 1), bad), std::invalid_argument);
  EXPECT_THROW(VoxelMap(Vec3(0, 0, 0), Vec3(-1, 1, 1)), std::invalid_argument);
  VoxelMap small = SmallMap();
  EXPECT_THROW(small.InsertRays(Vec3(1, 1, 1), {Vec3(2, 2, 2)}, {}), std::invalid_argument);
}

TEST(VoxelMap, ChangeLogListsStateChangesInOrder) {
  VoxelMap m = SmallMap();
  const uint64_t start = m.change_count();
  m.SetLogOdds(Vec3i(1, 2, 3), 2.0f);   // unknown -> occupied
  m.SetLogOdds(Vec3i(1, 2, 3), 3.0f);   // still occupied: not listed
  m.SetLogOdds(Vec3i(4, 5, 6), -1.0f);  // unknown -> free
  m.SetLogOdds(Vec3i(1, 2, 3), -1.0f);  // occupied -> free
  m.SetLogOdds(Vec3i(-1, 0, 0), 2.0f);  // outside the grid: ignored
  std::vector<Vec3i> changes;
  ASSERT_TRUE(m.ChangesSince(start, &changes));
  EXPECT_EQ(changes, (std::vector<Vec3i>{Vec3i(1, 2, 3), Vec3i(4, 5, 6), Vec3i(1, 2, 3)}));
  EXPECT_EQ(m.change_count(), start + 3);
  // A scan: the pass-throughs become free and the return occupied, each listed once.
  const uint64_t before_scan = m.change_count();
  m.InsertRays(Vec3(0.05, 0.05, 0.05), {Vec3(0.35, 0.05, 0.05)}, {1});
  changes.clear();
  ASSERT_TRUE(m.ChangesSince(before_scan, &changes));
  EXPECT_EQ(changes.size(), 4u);  // voxels x = 0, 1, 2 free, x = 3 occupied
  EXPECT_TRUE(std::find(changes.begin(), changes.end(), Vec3i(3, 0, 0)) != changes.end());
  // The log keeps kChangeLogMax entries at most: older positions are refused.
  for (size_t i = 0; i < VoxelMap::kChangeLogMax; ++i) {
    m.SetLogOdds(Vec3i(7, 7, 7), (i % 2) ? -1.0f : 2.0f);
  }
  changes.clear();
  EXPECT_FALSE(m.ChangesSince(start, &changes));
  EXPECT_TRUE(changes.empty());
  EXPECT_TRUE(m.ChangesSince(m.change_count() - 10, &changes));
  EXPECT_EQ(changes.size(), 10u);
  EXPECT_FALSE(m.ChangesSince(m.change_count() + 1, &changes));
}

}  // namespace
}  // namespace asip
