// The reconstruction: the regenerated LiDAR cloud of a hand-made box room lies on its walls,
// the cleaned cloud and the Poisson mesh stay on them, and the options' errors.
#include "inspect/reconstruction.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "common/error.h"
#include "inspect/inspection.h"
#include "inspect/recon_scoring.h"
#include "testing/errors.h"
#include "testing/files.h"
#include "testing/scenes.h"

namespace asip {
namespace {

// A 4 x 3 room, 2.5 m high, with a 0.6 x 0.6 x 0.8 box on the floor.
Scene BoxRoom() {
  Scene s = test::RectRoom(4, 3, 2.5);
  s.obstacles.push_back({Vec3(2.6, 1.6, 0), Vec3(3.2, 2.2, 0.8)});
  return s;
}

// A run of three samples across the room at 0.4 m and 1.6 m, turning.
Run FewPoses() {
  asip::Run run;
  run.trajectory = {{0.0, Vec3(1.0, 1.0, 0.4), Vec3::Zero(), 0.0},
                    {0.1, Vec3(2.0, 1.2, 1.6), Vec3::Zero(), 1.0},
                    {0.2, Vec3(1.2, 2.2, 1.0), Vec3::Zero(), 2.5}};
  run.settings["sim"] = {{"lidar_horizontal_beams", 180}, {"lidar_vertical_beams", 24}};
  return run;
}

ReconstructionOptions Exact() {
  ReconstructionOptions o;
  o.sample_every = 1;
  o.noise_std_m = 0.0;
  return o;
}

TEST(RegenerateLidar, ExactReturnsLieOnTheTrueSurfaces) {
  const Scene scene = BoxRoom();
  ReconstructionOptions o = Exact();
  o.depth_camera = false;
  const LidarCloud c = RegenerateLidar(scene, FewPoses(), o);
  EXPECT_EQ(c.scans, 3);
  EXPECT_EQ(c.depth_frames, 0);
  EXPECT_EQ(c.horizontal_beams, 180);
  EXPECT_EQ(c.vertical_beams, 24);
  // Every ray of a closed room returns: 3 scans x 180 x 24 beams.
  ASSERT_EQ(c.points.size(), 3u * 180 * 24);
  // With the depth camera: 3 frames of the simulator's 32 x 24 rays more.
  const LidarCloud both = RegenerateLidar(scene, FewPoses(), Exact());
  EXPECT_EQ(both.scans, 6);
  EXPECT_EQ(both.depth_frames, 3);
  ASSERT_EQ(both.points.size(), 3u * 180 * 24 + 3u * 32 * 24);
  const TrueSurfaces truth(scene);
  double worst = 0.0;
  for (const Vec3& p : both.points) worst = std::max(worst, truth.Distance(p));
  EXPECT_LT(worst, 1e-9);
  // Each point's origin is its scan's pose.
  EXPECT_EQ(both.origins.front(), Vec3(1.0, 1.0, 0.4));
  EXPECT_EQ(both.origins.back(), Vec3(1.2, 2.2, 1.0));
}

TEST(RegenerateLidar, NoiseFromTheOptionsTheRunOrTheDefault) {
  const Scene scene = BoxRoom();
  asip::Run run = FewPoses();
  ReconstructionOptions o = Exact();
  o.noise_std_m = -1;                                                  // the run's
  EXPECT_DOUBLE_EQ(RegenerateLidar(scene, run, o).noise_std_m, 0.02);  // no setting: 0.02
  run.settings["sim"]["lidar_noise_std_m"] = 0.05;
  const LidarCloud noisy = RegenerateLidar(scene, run, o);
  EXPECT_DOUBLE_EQ(noisy.noise_std_m, 0.05);
  // The same seed draws the same cloud; the noise moves the points off the surfaces.
  EXPECT_EQ(RegenerateLidar(scene, run, o).points, noisy.points);
  const TrueSurfaces truth(scene);
  std::vector<float> d;
  for (const Vec3& p : noisy.points) d.push_back(static_cast<float>(truth.Distance(p)));
  EXPECT_GT(QuantileOf(d, 0.5), 0.01);
}

TEST(BuildReconstruction, CleanCloudAndMeshStayOnTheWalls) {
  const Scene scene = BoxRoom();
  ReconstructionOptions o = Exact();
  o.poisson_depth = 7;
  const Reconstruction r = BuildReconstruction(RegenerateLidar(scene, FewPoses(), o), o);
  ASSERT_GT(r.cloud.points.size(), 1000u);
  ASSERT_EQ(r.cloud.normals.size(), r.cloud.points.size());
  ASSERT_GT(r.mesh.triangles.size(), 1000u);
  const TrueSurfaces truth(scene);
  std::vector<float> cloud_d, mesh_d;
  for (const Vec3& p : r.cloud.points) cloud_d.push_back(static_cast<float>(truth.Distance(p)));
  for (const Vec3& p : r.mesh.points) mesh_d.push_back(static_cast<float>(truth.Distance(p)));
  // Voxel centroids of exact returns leave a plane only where a voxel holds two faces.
  EXPECT_LT(QuantileOf(cloud_d, 0.95), 0.005);
  // The octree of depth 7 over the 4 m room has 3.5 cm cells.
  EXPECT_LT(QuantileOf(mesh_d, 0.95), 0.03);
  // Normals face the sensors: on the ceiling (z = 2.5), away from the walls, every one points
  // down, and all but a few (points of one sparse ring, whose neighbours lie nearly on a line)
  // within 26 degrees of straight down.
  int ceiling = 0, down = 0, steep = 0;
  for (size_t i = 0; i < r.cloud.points.size(); ++i) {
    const Vec3& p = r.cloud.points[i];
    if (p.z() > 2.495 && p.x() > 0.1 && p.x() < 3.9 && p.y() > 0.1 && p.y() < 2.9) {
      ++ceiling;
      down += r.cloud.normals[i].z() < 0;
      steep += r.cloud.normals[i].z() < -0.9;
    }
  }
  ASSERT_GT(ceiling, 1000);
  EXPECT_EQ(down, ceiling);
  EXPECT_GT(steep, 0.99 * ceiling);
}

TEST(TrueSurfaces, HandComputedDistances) {
  Scene s = BoxRoom();
  s.walls.push_back(test::BlockWall(Vec2(0.5, 2.0), Vec2(1.0, 2.5)));
  const TrueSurfaces t(s);
  // The box's top edge (x 0.6, y 0.1 and z 0.45 away) is nearer than the floor (1.25 m).
  EXPECT_NEAR(t.Distance(Vec3(2.0, 1.5, 1.25)), std::sqrt(0.36 + 0.01 + 0.2025), 1e-12);
  EXPECT_NEAR(t.Distance(Vec3(1.0, 1.0, 1.25)), 1.0, 1e-12);  // walls x = 0, y = 0 at 1 m
  EXPECT_NEAR(t.Distance(Vec3(0.1, 1.0, 1.25)), 0.1, 1e-12);  // wall x = 0
  EXPECT_NEAR(t.Distance(Vec3(3.9, 2.9, 1.25)), 0.1, 1e-12);  // corner (4, 3): 0.1 to both
  // Above the box (top at 0.8 m), 0.3 m over its centre.
  EXPECT_NEAR(t.Distance(Vec3(2.9, 1.9, 1.1)), 0.3, 1e-12);
  // Beside the box's corner (2.6, 1.6) at its mid height: 0.3 and 0.4 off it.
  EXPECT_NEAR(t.Distance(Vec3(2.3, 1.2, 0.4)), 0.4, 1e-12);    // floor 0.4, box 0.5
  EXPECT_NEAR(t.Distance(Vec3(2.4, 1.45, 0.6)), 0.25, 1e-12);  // box: hypot(0.2, 0.15)
  // Inside the box: to its nearest side.
  EXPECT_NEAR(t.Distance(Vec3(2.7, 1.9, 0.4)), 0.1, 1e-12);
  // The block wall's side x = 1 at 0.2 m, and its corner (1.0, 2.0).
  EXPECT_NEAR(t.Distance(Vec3(1.2, 2.25, 1.25)), 0.2, 1e-12);
  EXPECT_NEAR(t.Distance(Vec3(1.3, 1.6, 1.25)), 0.5, 1e-12);
  // Below the floor: the floor.
  EXPECT_NEAR(t.Distance(Vec3(2.0, 1.5, -0.05)), 0.05, 1e-12);
}

TEST(Completeness, OneFaceOfFourSeen) {
  // The 2 x 1 room, 1 m high: 6 m^2 of target surface in 0.25 m cells; points on the cell
  // centres of the face y = 0 only.
  const Scene s = test::RectRoom(2, 1, 1.0);
  std::vector<Vec3> points;
  for (double x = 0.125; x < 2; x += 0.25) {
    for (double z = 0.125; z < 1; z += 0.25) points.push_back(Vec3(x, 0.03, z));
  }
  const auto [complete, total] = CompleteArea(s, points, 0.05, 0.25);
  EXPECT_NEAR(total, 6.0, 1e-9);
  EXPECT_NEAR(complete, 2.0, 1e-9);
  // 0.06 m off the face the points are beyond 5 cm: nothing is complete.
  for (Vec3& p : points) p.y() = 0.06;
  EXPECT_NEAR(CompleteArea(s, points, 0.05, 0.25).first, 0.0, 1e-12);
  const PointSetScore score = ScorePointSet(s, points, 0, 0.07, 0.25);
  EXPECT_NEAR(score.complete_m2 / score.target_m2, 1.0 / 3.0, 1e-9);
  EXPECT_NEAR(QuantileOf(score.distance_m, 0.95), 0.06, 1e-6);
}

TEST(QuantileOf, NearestRank) {
  const std::vector<float> v = {5, 1, 4, 2, 3};
  EXPECT_FLOAT_EQ(QuantileOf(v, 0.5), 3);
  EXPECT_FLOAT_EQ(QuantileOf(v, 0.95), 5);
  EXPECT_FLOAT_EQ(QuantileOf(v, 0.2), 1);
  EXPECT_FLOAT_EQ(QuantileOf(v, 0.0), 1);
  EXPECT_FLOAT_EQ(QuantileOf({}, 0.5), 0);
}

TEST(ColourByDefects, PointsNearAPolylineAreRed) {
  Defect d;
  d.points = {Vec3(1, 0, 1), Vec3(2, 0, 1), Vec3(2, 0, 2)};
  ColouredGeometry g;
  g.points = {Vec3(1.5, 0.015, 1.0),    // 1.5 cm off the first segment
              Vec3(1.5, 0.025, 1.0),    // 2.5 cm
              Vec3(2.0, 0.0, 1.5),      // on the second segment
              Vec3(0.985, 0.0, 1.0),    // 1.5 cm before its first point
              Vec3(2.009, 0.012, 2.0),  // 1.5 cm from its last point
              Vec3(3.0, 0.0, 1.0)};
  EXPECT_EQ(ColourByDefects({d}, 0.02, &g), 4);
  const std::array<uint8_t, 3> red = {220, 30, 30}, grey = {180, 180, 180};
  const std::vector<std::array<uint8_t, 3>> want = {red, grey, red, red, red, grey};
  EXPECT_EQ(g.rgb, want);
  // Two defects over one point count it once.
  EXPECT_EQ(ColourByDefects({d, d}, 0.02, &g), 4);
}

TEST(ReconstructionOptions, JsonRoundTripAndErrors) {
  ReconstructionOptions o;
  o.voxel_m = 0.04;
  o.poisson_depth = 8;
  o.enabled = false;
  const ReconstructionOptions back =
      ReconstructionOptionsFromJson(nlohmann::json::parse(ReconstructionOptionsToJson(o).dump()));
  EXPECT_EQ(ReconstructionOptionsToJson(back), ReconstructionOptionsToJson(o));
  auto error = [](const std::string& text) {
    return test::OneLineErrorText<std::runtime_error>(
        [&] { InspectOptionsFromJson(nlohmann::json::parse(text)); });
  };
  EXPECT_EQ(error(R"({"reconstruction": {"voxel_m": 0}})"),
            "reconstruction.voxel_m: 0 is outside [0.001, 1]");
  EXPECT_EQ(error(R"({"reconstruction": {"poisson_depth": 13}})"),
            "reconstruction.poisson_depth: 13 is outside [4, 12]");
  EXPECT_EQ(error(R"({"reconstruction": {"enabled": 1}})"),
            "reconstruction.enabled: not a boolean");
  EXPECT_EQ(error(R"({"reconstruction": {"voxel": 0.1}})"), "reconstruction.voxel: unknown key");
  EXPECT_EQ(error(R"({"reconstruction": {"seed": -3}})"),
            "reconstruction.seed: not an unsigned integer");
  EXPECT_EQ(error(R"({"reconstruction": {"density_trim": 0.95}})"),
            "reconstruction.density_trim: 0.95 is outside [0, 0.9]");
  const test::TempDir dir("reconstruction_options");
  const std::string file = dir.Write("o.json", R"({"reconstruction": {"sample_every": 0}})");
  EXPECT_EQ(test::OneLineErrorText<InputError>([&] { LoadInspectOptions(file); }),
            file + ": reconstruction.sample_every: 0 is outside [1, 1000000]");
  EXPECT_EQ(LoadInspectOptions(dir.Write("p.json", R"({"reconstruction": {"voxel_m": 0.05}})"))
                .reconstruction.voxel_m,
            0.05);
}

}  // namespace
}  // namespace asip
