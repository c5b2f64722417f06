// The live map's collision field: its distances against a fresh full transform of the map and
// the reference walls over random insertions, occupied -> free changes and window moves; its
// surface voxels against a brute-force scan; an obstacle just beyond the window is seen.
#include "sim/map_field.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "sim/planar_clearance.h"
#include "testing/scenes.h"

namespace asip {
namespace {

constexpr float kOccupied = 100.0f, kFree = -2.0f;

struct Room {
  Scene scene = test::RectRoom(4, 3);
  VoxelMap map = MakeSceneMap(scene);
  Room() { map.SeedFromScene(scene); }
};

// What Distance(p) must be: inside the window (the DistanceField window of the options' half
// extent around `centre`, clipped to the map), the smaller of the reference distance and the
// interpolated full transform of the map; outside it, the reference distance.
// `full` is a field whose only update ran the full transform of the map.
double Expected(const Room& r, const VoxelMapField& field, const IncrementalDistanceField& full,
                const MapFieldOptions& o, const Vec3& centre, const Vec3& p) {
  const double d_ref = field.ReferenceDistance(p);
  const Vec3i half = (o.window_half_extent_m / 0.1).array().round().cast<int>();
  const Vec3i lo = (r.map.IndexOf(centre) - half).cwiseMax(r.map.lo());
  const Vec3i hi =
      (r.map.IndexOf(centre) + half).cwiseMin(r.map.lo() + r.map.size() - Vec3i::Ones());
  const Vec3i n = hi - lo + Vec3i::Ones();
  const Vec3 u = p / 0.1 - Vec3::Constant(0.5) - lo.cast<double>();
  if ((u.array() < 0.0).any() || (u.array() > (n - Vec3i::Ones()).cast<double>().array()).any()) {
    return d_ref;
  }
  const Vec3i o_lo = lo - full.lo();
  const double d = Trilinear(
      u, n, 0.1,
      [&](int x, int y, int z) { return full.At(o_lo.x() + x, o_lo.y() + y, o_lo.z() + z); },
      nullptr);
  return std::min(d, d_ref);
}

std::vector<Vec3> SurfaceVoxelsNear(const VoxelMap& map, const Vec3& p, double radius) {
  std::vector<Vec3> out;
  const Vec3i lo = map.IndexOf(p - Vec3::Constant(radius));
  const Vec3i hi = map.IndexOf(p + Vec3::Constant(radius));
  for (int z = lo.z(); z <= hi.z(); ++z)
    for (int y = lo.y(); y <= hi.y(); ++y)
      for (int x = lo.x(); x <= hi.x(); ++x) {
        const Vec3i k(x, y, z);
        if (map.StateAt(k) != VoxelState::kOccupied) continue;
        bool surface = false;
        for (int a = 0; a < 3; ++a)
          for (int s : {-1, 1}) {
            Vec3i q = k;
            q[a] += s;
            surface = surface || map.StateAt(q) != VoxelState::kOccupied;
          }
        if (surface && (map.CenterOf(k) - p).squaredNorm() <= radius * radius) {
          out.push_back(map.CenterOf(k));
        }
      }
  return out;
}

bool ByPosition(const Vec3& a, const Vec3& b) {
  return std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3);
}

TEST(VoxelMapField, MatchesAFullTransformOverChangesAndWindowMoves) {
  Room r;
  MapFieldOptions o;
  o.window_half_extent_m = Vec3(1.2, 1.0, 0.8);
  VoxelMapField field(r.scene, r.map, o);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> ux(0.2, 3.8), uy(0.2, 2.8), uz(0.2, 2.8), u(0, 1);
  std::vector<Vec3i> placed;
  int in_window = 0;
  for (int step = 0; step < 10; ++step) {
    // A box of returns, scattered returns, and some of the earlier ones freed again.
    const Vec3i c = r.map.IndexOf(Vec3(ux(rng), uy(rng), uz(rng)));
    for (int dz = 0; dz < 3; ++dz)
      for (int dy = 0; dy < 2; ++dy)
        for (int dx = 0; dx < 4; ++dx) {
          r.map.SetLogOdds(c + Vec3i(dx, dy, dz), kOccupied);
          placed.push_back(c + Vec3i(dx, dy, dz));
        }
    for (int i = 0; i < 10; ++i)
      r.map.SetLogOdds(r.map.IndexOf(Vec3(ux(rng), uy(rng), uz(rng))), kOccupied);
    for (int i = 0; i < 6 && !placed.empty(); ++i) {
      const size_t j = std::uniform_int_distribution<size_t>(0, placed.size() - 1)(rng);
      r.map.SetLogOdds(placed[j], kFree);
      placed.erase(placed.begin() + j);
    }
    const Vec3 centre(ux(rng), uy(rng), uz(rng));
    field.Update(centre);
    IncrementalDistanceField full;
    full.Update(r.map);
    ASSERT_TRUE(full.rebuilt());
    for (int i = 0; i < 200; ++i) {
      const Vec3 p = centre + Vec3(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5) * 3.0;
      ASSERT_EQ(field.Distance(p), Expected(r, field, full, o, centre, p)) << "step " << step;
      in_window += field.InWindow(p);
    }
    const Vec3 q(ux(rng), uy(rng), uz(rng));
    std::vector<Vec3> got = field.OccupiedNear(q, 0.6), want = SurfaceVoxelsNear(r.map, q, 0.6);
    std::sort(got.begin(), got.end(), ByPosition);
    std::sort(want.begin(), want.end(), ByPosition);
    ASSERT_EQ(got, want) << "step " << step;
  }
  EXPECT_GT(in_window, 400);
  EXPECT_EQ(field.distances().full_updates(), 1);
}

TEST(VoxelMapField, SeesAnObstacleJustBeyondTheWindow) {
  Room r;
  MapFieldOptions o;
  o.window_half_extent_m = Vec3(1.0, 1.0, 1.0);
  VoxelMapField field(r.scene, r.map, o);
  const Vec3 centre = r.map.CenterOf(r.map.IndexOf(Vec3(1.55, 1.55, 1.55)));
  // One return 1.2 m along x: outside the window (10 voxels each way), 0.3 m from its edge.
  r.map.SetLogOdds(r.map.IndexOf(centre + Vec3(1.2, 0, 0)), kOccupied);
  field.Update(centre);
  EXPECT_TRUE(field.InWindow(centre + Vec3(0.9, 0, 0)));
  EXPECT_NEAR(field.Distance(centre + Vec3(0.9, 0, 0)), 0.3, 1e-6);
  EXPECT_NEAR(field.Distance(centre), 1.2, 1e-6);  // the floor is 1.5 m below
}

TEST(PlanarClearance, SameAsTheSolidsBitForBit) {
  const Scene scene = test::GeneratedScene(5, 2);
  const Solids solids(scene);
  const VoxelMap map = MakeSceneMap(scene);
  const PlanarClearance planar(solids, Xy(map.min_corner()), Xy(map.max_corner()));
  std::mt19937_64 rng(8);
  const Vec2 lo = Xy(map.min_corner()) - Vec2(1, 1), hi = Xy(map.max_corner()) + Vec2(1, 1);
  std::uniform_real_distribution<double> ux(lo.x(), hi.x()), uy(lo.y(), hi.y());
  int inside = 0;
  for (int i = 0; i < 20000; ++i) {
    const Vec2 q(ux(rng), uy(rng));
    const double c = solids.Clearance(q);
    const double want = solids.InsideSolid(q) ? -c : c;
    ASSERT_EQ(planar.Signed(q), want) << q.transpose();
    inside += want < 0;
  }
  EXPECT_GT(inside, 100);
}

}  // namespace
}  // namespace asip
