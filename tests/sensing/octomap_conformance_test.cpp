// The voxel map against OctoMap: the same scans fed to an octomap::OcTree of the same
// resolution and sensor model must leave the voxels both observed in the same state; and the
// .bt / .ot files round-trip, with one-line errors naming the file for bad input.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <octomap/octomap.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>

#include "sensing/depth_camera.h"
#include "sensing/octomap_io.h"
#include "sensing/voxel_map.h"
#include "testing/errors.h"
#include "testing/files.h"
#include "testing/scenes.h"

namespace asip {
namespace {

namespace fs = std::filesystem;

Scene Hall() {
  Scene s = test::RectRoom(12, 10);
  s.walls.push_back(test::OpenWall({{4.0, 3.0}, {8.0, 3.0}, {8.0, 6.5}}, "L"));
  s.walls.push_back(test::BlockWall({2.0, 7.0}, {2.6, 7.6}, "column"));
  s.obstacles.push_back({Vec3(9.3, 1.2, 0), Vec3(10.4, 2.5, 1.6)});
  s.obstacles.push_back({Vec3(5.0, 7.5, 0), Vec3(6.2, 8.1, 2.4)});
  return s;
}

std::vector<Scan> Scans(const Scene& scene) {
  const RayCaster world = BuildSensorWorld(scene);
  std::vector<Scan> scans;
  LidarModel lidar;
  lidar.horizontal_beams = 180;
  lidar.vertical_beams = 20;
  const DepthCameraModel depth;
  const CameraPose poses[] = {{Vec3(1.5, 1.5, 1.2), 0.3},
                              {Vec3(6.1, 1.7, 1.5), 1.2},
                              {Vec3(10.3, 4.4, 1.1), 2.4},
                              {Vec3(6.3, 5.2, 2.0), -2.0},
                              {Vec3(3.3, 8.6, 1.4), -0.7}};
  for (const CameraPose& p : poses) {
    scans.push_back(SimulateLidar(world, p, lidar));
    scans.push_back(SimulateDepth(world, p, depth));  // 4 m: misses included
  }
  return scans;
}

octomap::OcTree ReferenceTree(const VoxelMapOptions& o) {
  octomap::OcTree tree(o.resolution_m);
  tree.setProbHit(o.prob_hit);
  tree.setProbMiss(o.prob_miss);
  tree.setClampingThresMin(o.clamp_min);
  tree.setClampingThresMax(o.clamp_max);
  tree.setOccupancyThres(o.occupancy_threshold);
  return tree;
}

// OctoMap's own insertPointCloud; a miss goes in as a far point beyond maxrange, which
// OctoMap then traces as free up to maxrange, exactly what a miss means.
void InsertIntoOctomap(const Scan& s, octomap::OcTree* tree) {
  octomap::Pointcloud cloud;
  for (size_t i = 0; i < s.points.size(); ++i) {
    const Vec3 p = s.hit[i] ? s.points[i] : s.origin + 2.0 * (s.points[i] - s.origin);
    cloud.push_back(static_cast<float>(p.x()), static_cast<float>(p.y()),
                    static_cast<float>(p.z()));
  }
  const octomap::point3d o(s.origin.x(), s.origin.y(), s.origin.z());
  tree->insertPointCloud(cloud, o, s.max_range);
}

// Float-rounded scans: OctoMap stores points in single precision, so both maps get the same.
std::vector<Scan> FloatScans(const Scene& scene) {
  std::vector<Scan> scans = Scans(scene);
  for (Scan& s : scans) {
    s.origin = s.origin.cast<float>().cast<double>();
    for (Vec3& p : s.points) p = p.cast<float>().cast<double>();
  }
  return scans;
}

struct Agreement {
  int64_t both = 0, agree = 0, values = 0, only_ours = 0, only_theirs = 0;
  int64_t away = 0, agree_away = 0;  // voxels with no return within kEdge of their faces
  double rate() const { return static_cast<double>(agree) / both; }
  double rate_away() const { return static_cast<double>(agree_away) / away; }
};

// Feeds the same scans to the grid and to an OcTree and compares every voxel.
// round_to_float: the grid gets the single-precision points OctoMap gets, so that only the
// traversal arithmetic differs; otherwise it gets the double-precision scan.
Agreement Compare(const Scene& scene, bool round_to_float) {
  const VoxelMapOptions options;
  VoxelMap map = MakeSceneMap(scene, options);
  octomap::OcTree tree = ReferenceTree(options);
  const std::vector<Scan> scans = round_to_float ? FloatScans(scene) : Scans(scene);
  // Voxels whose faces lie within kEdge of a return: which side the return falls on is a
  // matter of rounding, in either implementation.
  constexpr double kEdge = 1e-4;
  std::vector<uint8_t> edge(static_cast<size_t>(map.voxel_count()), 0);
  auto linear = [&](const Vec3i& k) {
    const Vec3i c = k - map.lo();
    return static_cast<size_t>(c.x()) + static_cast<size_t>(map.size().x()) *
                                            (c.y() + static_cast<size_t>(map.size().y()) * c.z());
  };
  for (const Scan& s : scans) {
    map.InsertScan(s);
    InsertIntoOctomap(s, &tree);
    for (size_t i = 0; i < s.points.size(); ++i) {
      if (!s.hit[i]) continue;
      for (int a = 0; a < 3; ++a)
        for (double sign : {-1.0, 1.0}) {
          Vec3 q = s.points[i];
          q[a] += sign * kEdge;
          const Vec3i k = map.IndexOf(q);
          if (k != map.IndexOf(s.points[i])) {
            if (map.Contains(k)) edge[linear(k)] = 1;
            edge[linear(map.IndexOf(s.points[i]))] = 1;
          }
        }
    }
  }
  Agreement r;
  const Vec3i lo = map.lo(), n = map.size();
  for (int z = 0; z < n.z(); ++z)
    for (int y = 0; y < n.y(); ++y)
      for (int x = 0; x < n.x(); ++x) {
        const Vec3i k = lo + Vec3i(x, y, z);
        const Vec3 c = map.CenterOf(k);
        const octomap::OcTreeNode* node = tree.search(c.x(), c.y(), c.z());
        const VoxelState s = map.StateAt(k);
        if (s == VoxelState::kUnknown) {
          r.only_theirs += node != nullptr;
          continue;
        }
        if (node == nullptr) {
          ++r.only_ours;
          continue;
        }
        ++r.both;
        const bool same = (s == VoxelState::kOccupied) == tree.isNodeOccupied(node);
        r.agree += same;
        r.values += std::abs(node->getLogOdds() - map.LogOddsAt(k)) < 1e-4f;
        if (!edge[linear(k)]) {
          ++r.away;
          r.agree_away += same;
        }
      }
  std::printf(
      "[ conformance ] %lld voxels observed by both: state agreement %.3f %% (%.3f %% "
      "of the %lld away from returns on voxel faces), log-odds agreement %.3f %%; "
      "observed only by the grid %lld, only by OctoMap %lld\n",
      static_cast<long long>(r.both), 100.0 * r.rate(), 100.0 * r.rate_away(),
      static_cast<long long>(r.away), 100.0 * r.values / r.both,
      static_cast<long long>(r.only_ours), static_cast<long long>(r.only_theirs));
  return r;
}

// The hall's walls lie on voxel faces (multiples of 0.1 m): the worst case for rounding.
TEST(OctomapConformance, SameScansLeaveTheSameVoxelStates) {
  const Agreement a = Compare(Hall(), true);
  RecordProperty("agreement_pct", std::to_string(100.0 * a.rate()));
  RecordProperty("agreement_away_from_edges_pct", std::to_string(100.0 * a.rate_away()));
  EXPECT_GT(a.both, 100000);
  EXPECT_GT(a.rate(), 0.99);
  EXPECT_GT(a.rate_away(), 0.995);
  EXPECT_LT(a.only_ours + a.only_theirs, a.both / 100);
  // Double-precision points: returns on a face fall on either side of it.
  const Agreement raw = Compare(Hall(), false);
  EXPECT_GT(raw.rate(), 0.99);
  EXPECT_GT(raw.rate_away(), 0.995);
}

// The same hall moved off the voxel lattice.
TEST(OctomapConformance, AgreementOffTheLattice) {
  Scene hall = Hall();
  const Vec2 shift(0.0137, 0.0291);
  for (Vec2& p : hall.boundary) p += shift;
  for (Wall& w : hall.walls)
    for (Vec2& p : w.points) p += shift;
  for (Box& b : hall.obstacles) {
    b.min.head<2>() += shift;
    b.max.head<2>() += shift;
  }
  const Agreement a = Compare(hall, false);
  RecordProperty("agreement_pct", std::to_string(100.0 * a.rate()));
  EXPECT_GT(a.rate(), 0.995);
  EXPECT_GT(a.rate_away(), 0.995);
}

VoxelMap ScannedMap() {
  const Scene scene = Hall();
  VoxelMap map = MakeSceneMap(scene);
  for (const Scan& s : Scans(scene)) map.InsertScan(s);
  return map;
}

TEST(OctomapIo, BinaryRoundTripKeepsEveryVoxelState) {
  const VoxelMap map = ScannedMap();
  const test::TempDir dir("asip_octomap");
  const std::string path = dir.File("map.bt");
  SaveOctomap(map, path);
  EXPECT_FALSE(fs::exists(path + fmt::format(".tmp{}", ::getpid())));
  const VoxelMap back = LoadOctomap(path);
  EXPECT_DOUBLE_EQ(back.resolution(), 0.1);
  int64_t mismatches = 0;
  for (int z = 0; z < map.size().z(); ++z)
    for (int y = 0; y < map.size().y(); ++y)
      for (int x = 0; x < map.size().x(); ++x) {
        const Vec3i k = map.lo() + Vec3i(x, y, z);
        mismatches += map.StateAt(k) != back.StateAt(k);
      }
  EXPECT_EQ(mismatches, 0);
  EXPECT_EQ(back.CountState(VoxelState::kOccupied), map.CountState(VoxelState::kOccupied));
  // .bt stores the maximum-likelihood map: clamped values.
  const Vec3i occ = [&] {
    for (int z = 0;; ++z)
      for (int y = 0; y < map.size().y(); ++y)
        for (int x = 0; x < map.size().x(); ++x) {
          const Vec3i k = map.lo() + Vec3i(x, y, z);
          if (map.StateAt(k) == VoxelState::kOccupied) return k;
        }
  }();
  EXPECT_NEAR(back.LogOddsAt(occ), back.max_log_odds(), 1e-6);
}

TEST(OctomapIo, FullRoundTripKeepsLogOddsAndLoadsIntoAnExistingMap) {
  const VoxelMap map = ScannedMap();
  const test::TempDir dir("asip_octomap");
  const std::string path = dir.File("map.ot");
  SaveOctomap(map, path);
  VoxelMap prior = MakeSceneMap(Hall());
  const int64_t set = LoadOctomapInto(path, &prior);
  EXPECT_EQ(set, map.voxel_count() - map.CountState(VoxelState::kUnknown));
  int64_t mismatches = 0;
  for (int z = 0; z < map.size().z(); ++z)
    for (int y = 0; y < map.size().y(); ++y)
      for (int x = 0; x < map.size().x(); ++x) {
        const Vec3i k = map.lo() + Vec3i(x, y, z);
        mismatches += map.StateAt(k) != prior.StateAt(k) ||
                      std::abs(map.LogOddsAt(k) - prior.LogOddsAt(k)) > 1e-6f;
      }
  EXPECT_EQ(mismatches, 0);
  VoxelMapOptions coarse;
  coarse.resolution_m = 0.2;
  VoxelMap other(Vec3(0, 0, 0), Vec3(2, 2, 2), coarse);
  EXPECT_THROW(LoadOctomapInto(path, &other), std::runtime_error);
}

void ExpectError(const std::string& path, const std::string& fragment) {
  const std::string what = test::OneLineErrorText<std::runtime_error>([&] { LoadOctomap(path); });
  EXPECT_EQ(what.rfind(path + ": ", 0), 0u) << what;
  EXPECT_NE(what.find(fragment), std::string::npos) << what;
}

TEST(OctomapIo, BadFilesGiveOneLineErrorsNamingTheFile) {
  const test::TempDir dir("asip_octomap");
  ExpectError(dir.File("missing.bt"), "cannot open");
  ExpectError(dir.Write("junk.bt", "hello\nworld\n"), "not an OctoMap binary file");
  ExpectError(dir.Write("junk.ot", "# Octomap OcTree file\nid OcTree\nsize -1\nres zero\ndata\n"),
              "corrupt");
  ExpectError(dir.File("map.ply"), "unknown OctoMap extension");
  // A valid file cut in half.
  const std::string whole = dir.File("whole.bt");
  SaveOctomap(ScannedMap(), whole);
  const std::string data = test::Slurp(whole);
  ExpectError(dir.Write("cut.bt", data.substr(0, data.size() / 2)), "corrupt");
  EXPECT_THROW(SaveOctomap(VoxelMap(Vec3(0, 0, 0), Vec3(1, 1, 1)), dir.File("map.txt")),
               std::runtime_error);
  EXPECT_THROW(SaveOctomap(VoxelMap(Vec3(0, 0, 0), Vec3(1, 1, 1)), "/nonexistent/dir/map.bt"),
               std::runtime_error);
}

}  // namespace
}  // namespace asip
