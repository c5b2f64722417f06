// Simulated LiDAR and depth camera: hand-computed ranges to walls, floor, ceiling and boxes, the
// beam layout, misses, noise statistics, and the first-hit raycaster against brute force.
#include "sensing/lidar.h"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "geometry/polygon.h"
#include "sensing/depth_camera.h"
#include "testing/errors.h"
#include "testing/scenes.h"

namespace asip {
namespace {

using test::RectRoom;

LidarModel Ring(int beams, double elevation_deg = 0.0) {
  LidarModel m;
  m.horizontal_beams = beams;
  m.vertical_beams = 1;
  m.elevation_min_deg = m.elevation_max_deg = elevation_deg;
  return m;
}

TEST(Lidar, HorizontalRingMeetsTheFourWallsAtTheirDistances) {
  const RayCaster world = BuildSensorWorld(RectRoom(10, 8));
  const Scan s = SimulateLidar(world, {Vec3(2, 3, 1.5), 0.0}, Ring(4));
  ASSERT_EQ(s.points.size(), 4u);
  const double expected[4] = {8.0, 5.0, 2.0, 3.0};  // +x, +y, -x, -y
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(s.hit[i], 1);
    EXPECT_NEAR((s.points[i] - s.origin).norm(), expected[i], 1e-9) << i;
    EXPECT_NEAR(s.points[i].z(), 1.5, 1e-9);
  }
  // The same ring turned by the yaw: the first beam now looks along +y.
  const Scan t = SimulateLidar(world, {Vec3(2, 3, 1.5), kPi / 2}, Ring(4));
  EXPECT_NEAR((t.points[0] - t.origin).norm(), 5.0, 1e-9);
}

TEST(Lidar, DefaultLayoutIs360By40BeamsFromMinus7To52Degrees) {
  const LidarModel m;
  const std::vector<Vec3> d = LidarBeamDirections(m);
  ASSERT_EQ(d.size(), 14400u);
  for (const Vec3& v : d) ASSERT_NEAR(v.norm(), 1.0, 1e-12);
  auto elevation = [](const Vec3& v) { return RadToDeg(std::asin(v.z())); };
  auto azimuth = [](const Vec3& v) { return RadToDeg(std::atan2(v.y(), v.x())); };
  EXPECT_NEAR(elevation(d.front()), -7.0, 1e-9);
  EXPECT_NEAR(elevation(d.back()), 52.0, 1e-9);
  EXPECT_NEAR(elevation(d[360]), -7.0 + 59.0 / 39.0, 1e-9);  // second ring
  EXPECT_NEAR(azimuth(d[0]), 0.0, 1e-9);
  EXPECT_NEAR(azimuth(d[1]), 1.0, 1e-9);
  EXPECT_NEAR(azimuth(d[359]), -1.0, 1e-9);  // 359 degrees: 360 itself is left out
  EXPECT_DOUBLE_EQ(m.range_min_m, 0.1);
  EXPECT_DOUBLE_EQ(m.range_max_m, 40.0);
  EXPECT_DOUBLE_EQ(m.rate_hz, 10.0);
}

TEST(Lidar, PartialFieldOfViewSpansBothEdges) {
  LidarModel m = Ring(5);
  m.hfov_deg = 90.0;
  const std::vector<Vec3> d = LidarBeamDirections(m);
  ASSERT_EQ(d.size(), 5u);
  EXPECT_NEAR(std::atan2(d[0].y(), d[0].x()), -kPi / 4, 1e-12);
  EXPECT_NEAR(std::atan2(d[4].y(), d[4].x()), kPi / 4, 1e-12);
  m.horizontal_beams = 0;
  EXPECT_THROW(LidarBeamDirections(m), std::invalid_argument);
}

TEST(Lidar, FloorAndCeilingEndTheSlantedBeams) {
  const RayCaster world = BuildSensorWorld(RectRoom(30, 30));
  const CameraPose pose{Vec3(15, 15, 1.5), 0.0};
  const Scan down = SimulateLidar(world, pose, Ring(1, -7.0));
  ASSERT_EQ(down.hit[0], 1);
  EXPECT_DOUBLE_EQ(down.points[0].z(), 0.0);
  EXPECT_NEAR((down.points[0] - pose.p).norm(), 1.5 / std::sin(DegToRad(7.0)), 1e-9);
  const Scan up = SimulateLidar(world, pose, Ring(1, 52.0));
  EXPECT_DOUBLE_EQ(up.points[0].z(), 3.0);
  EXPECT_NEAR((up.points[0] - pose.p).norm(), 1.5 / std::sin(DegToRad(52.0)), 1e-9);
}

TEST(Lidar, BoxesBlockOnlyBetweenTheirHeights) {
  Scene room = RectRoom(10, 8);
  room.obstacles.push_back({Vec3(5, 2, 0), Vec3(6, 4, 1.0)});
  const RayCaster world = BuildSensorWorld(room);
  // At 0.5 m the beam meets the box's near face at x = 5; at 1.5 m it passes over.
  const Scan low = SimulateLidar(world, {Vec3(2, 3, 0.5), 0.0}, Ring(1));
  EXPECT_NEAR((low.points[0] - low.origin).norm(), 3.0, 1e-9);
  const Scan high = SimulateLidar(world, {Vec3(2, 3, 1.5), 0.0}, Ring(1));
  EXPECT_NEAR((high.points[0] - high.origin).norm(), 8.0, 1e-9);
  // The reference world does not hold the box.
  const RayCaster ref = BuildSensorWorld(room, WorldKind::kReference);
  const Scan r = SimulateLidar(ref, {Vec3(2, 3, 0.5), 0.0}, Ring(1));
  EXPECT_NEAR((r.points[0] - r.origin).norm(), 8.0, 1e-9);
}

TEST(Lidar, BeyondMaxRangeIsAMissAtMaxRangeAndTooNearIsDropped) {
  LidarModel m = Ring(4);
  m.range_max_m = 5.0;
  const RayCaster world = BuildSensorWorld(RectRoom(30, 30));
  const Scan s = SimulateLidar(world, {Vec3(2, 15, 1.5), 0.0}, m);
  ASSERT_EQ(s.points.size(), 4u);
  EXPECT_EQ(s.hit[0], 0);  // +x: wall 28 m away
  EXPECT_NEAR((s.points[0] - s.origin).norm(), 5.0, 1e-9);
  EXPECT_EQ(s.hit[2], 1);  // -x: wall 2 m away
  // 5 cm from the wall at x = 0, the beam facing it returns nearer than range_min: dropped.
  const Scan near = SimulateLidar(world, {Vec3(0.05, 15, 1.5), 0.0}, m);
  EXPECT_EQ(near.points.size(), 3u);
  EXPECT_EQ(near.rays_cast, 4);
}

TEST(Lidar, RangeNoiseHasTheRequestedStandardDeviation) {
  const RayCaster world = BuildSensorWorld(RectRoom(30, 30));
  LidarModel m;
  const CameraPose pose{Vec3(12, 14, 1.4), 0.3};
  const Scan exact = SimulateLidar(world, pose, m);
  m.noise_std_m = 0.03;
  std::mt19937_64 rng(7);
  const Scan noisy = SimulateLidar(world, pose, m, &rng);
  ASSERT_EQ(exact.points.size(), noisy.points.size());
  double sum = 0, sum2 = 0;
  int n = 0;
  for (size_t i = 0; i < exact.points.size(); ++i) {
    if (!exact.hit[i]) continue;
    const double e = (noisy.points[i] - pose.p).norm() - (exact.points[i] - pose.p).norm();
    sum += e;
    sum2 += e * e;
    ++n;
  }
  ASSERT_GT(n, 14000);
  const double mean = sum / n, std = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 0.0, 0.002);
  EXPECT_NEAR(std, 0.03, 0.0015);
  // Same seed, same scan.
  std::mt19937_64 rng2(7);
  const Scan again = SimulateLidar(world, pose, m, &rng2);
  EXPECT_EQ(again.points[100], noisy.points[100]);
}

TEST(DepthCamera, PixelRaysSpanTheFieldOfView) {
  const DepthCameraModel m;
  EXPECT_DOUBLE_EQ(m.hfov_deg, 87.0);
  EXPECT_DOUBLE_EQ(m.vfov_deg, 58.0);
  EXPECT_DOUBLE_EQ(m.range_min_m, 0.3);
  EXPECT_DOUBLE_EQ(m.range_max_m, 4.0);
  const std::vector<Vec3> d = DepthPixelDirections(m);
  ASSERT_EQ(d.size(), 64u * 48u);
  // Top-left pixel centre: half a pixel in from the corner of the image plane.
  const double th = std::tan(DegToRad(43.5)), tv = std::tan(DegToRad(29.0));
  EXPECT_NEAR(d[0].y() / d[0].x(), th * (1.0 - 1.0 / 64), 1e-12);
  EXPECT_NEAR(d[0].z() / d[0].x(), tv * (1.0 - 1.0 / 48), 1e-12);
  EXPECT_NEAR(d.back().y() / d.back().x(), -th * (1.0 - 1.0 / 64), 1e-12);
}

TEST(DepthCamera, FacingAWallTwoMetresAwaySeesItEverywhere) {
  const RayCaster world = BuildSensorWorld(RectRoom(10, 8));
  const CameraPose pose{Vec3(8, 4, 1.5), 0.0};  // the wall x = 10 is 2 m ahead
  const Scan s = SimulateDepth(world, pose, DepthCameraModel{});
  ASSERT_EQ(s.points.size(), 64u * 48u);
  for (size_t i = 0; i < s.points.size(); ++i) {
    ASSERT_EQ(s.hit[i], 1);
    ASSERT_NEAR(s.points[i].x(), 10.0, 1e-9);
  }
  // Pitched up 90 degrees it looks at the ceiling, 1.5 m above.
  const Scan up = SimulateDepth(world, {Vec3(5, 4, 1.5), 0.0, kPi / 2}, DepthCameraModel{});
  for (const Vec3& p : up.points) ASSERT_NEAR(p.z(), 3.0, 1e-9);
}

TEST(SensorOptions, JsonRoundTripAndErrorsNameTheField) {
  LidarModel l;
  l.horizontal_beams = 720;
  l.noise_std_m = 0.02;
  const LidarModel l2 = LidarFromJson(LidarToJson(l));
  EXPECT_EQ(l2.horizontal_beams, 720);
  EXPECT_DOUBLE_EQ(l2.noise_std_m, 0.02);
  EXPECT_DOUBLE_EQ(l2.elevation_max_deg, 52.0);
  DepthCameraModel d;
  d.width = 160;
  EXPECT_EQ(DepthFromJson(DepthToJson(d)).width, 160);
  EXPECT_DOUBLE_EQ(DepthFromCamera(CameraModel{}).range_max_m, 4.0);
  EXPECT_EQ(test::ErrorText<std::runtime_error>([] {
              LidarFromJson(nlohmann::json{{"vertical_beams", 2.5}});
            }),
            "vertical_beams: not an integer");
  EXPECT_EQ(test::ErrorText<std::runtime_error>([] {
              DepthFromJson(nlohmann::json{{"range_min_m", 5.0}});
            }),
            "range_min_m: 5 is not below range_max_m = 4");
}

// Brute force over every wall edge and box, checked against the grid traversal.
double BruteForce(const OcclusionIndex& occ, const Vec3& o, const Vec3& d, double max_range) {
  double best = max_range;
  for (const Segment2& w : occ.walls()) {
    const Vec2 o2 = Xy(o), d2 = Xy(d), e = w.b - w.a;
    const double den = Cross2(d2, e);
    if (std::abs(den) < 1e-15) continue;
    const double t = Cross2(w.a - o2, e) / den, s = Cross2(w.a - o2, d2) / den;
    if (t >= 0 && s >= 0 && s <= 1) best = std::min(best, t);
  }
  for (const Aabb3& b : occ.boxes()) best = std::min(best, RayBoxEntry(o, d, b));
  return best;
}

TEST(RayCaster, AgreesWithBruteForceAndWithLineOfSight) {
  const Scene scene = test::GeneratedScene(5, 11, 8);
  const OcclusionIndex occ = BuildOcclusion(scene, WorldKind::kTrue);
  const RayCaster caster(occ);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int hits = 0;
  for (int i = 0; i < 3000; ++i) {
    const Vec3 o(1 + 28 * u(rng), 1 + 28 * u(rng), 0.1 + 2.8 * u(rng));
    const double az = 2 * kPi * u(rng), el = -0.5 + u(rng);
    const Vec3 d(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
    const RayHit h = caster.Cast(o, d, 12.0);
    const double expected = BruteForce(occ, o, d, 12.0);
    ASSERT_NEAR(h.range, expected, 1e-9) << "ray " << i;
    if (!h.hit()) continue;
    ++hits;
    // The line-of-sight index agrees: free just before the hit, blocked just after.
    if (h.range > 0.01) {
      EXPECT_FALSE(occ.Blocked(o, o + (h.range - 0.005) * d)) << i;
    }
    EXPECT_TRUE(occ.Blocked(o, o + (h.range + 0.005) * d)) << i;
  }
  EXPECT_GT(hits, 1000);
}

}  // namespace
}  // namespace asip
