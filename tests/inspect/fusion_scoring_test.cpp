// Lifting a known pixel onto its wall, fusing overlapping detections of two frames, and
// precision / recall / localisation on a hand-made case.
#include <gtest/gtest.h>

#include "inspect/defect_fusion.h"
#include "inspect/scoring.h"
#include "testing/scenes.h"
#include "world/solids.h"

namespace asip {
namespace {

// The 10 x 8 room's faces: face 0 is the wall y = 0, seen from +y.
FaceIndex RoomFaces() {
  const Scene s = test::RectRoom(10, 8);
  return FaceIndex(TargetFaces(Solids(s)), s.wall_height);
}

// A 320 x 180 camera at (5, 4, 1.5) facing -y, fronto-parallel to the wall y = 0 at 4 m,
// with the depth image of that wall.
struct FrontView {
  Intrinsics k;
  CameraPose pose;
  std::vector<float> depth;
};

FrontView FacingTheWall() {
  CameraModel c;
  c.image_width_px = 320;
  c.image_height_px = 180;
  CameraPose pose;
  pose.p = Vec3(5, 4, 1.5);
  pose.yaw = -kPi / 2;
  return {IntrinsicsOf(c), pose, std::vector<float>(320 * 180, 4.0f)};
}

TEST(Lifting, APixelLandsOnItsWall) {
  const FaceIndex faces = RoomFaces();
  const auto [k, pose, depth] = FacingTheWall();
  const std::vector<int> regions = FaceRegions(faces, k, pose, depth, 0.05, 4.0);
  EXPECT_EQ(regions[90 * 320 + 160], 1);
  DetectionResult det;
  det.width = 320;
  det.height = 180;
  CrackDetection d;
  d.polyline = {Vec2(160, 90), Vec2(100.5, 40.5)};
  d.region = 1;
  d.width_px = 0.5;
  d.contrast = 0.3;
  det.cracks.push_back(d);
  const std::vector<FrameCrack> lifted = LiftCracks(det, depth, k, pose, faces, 3);
  ASSERT_EQ(lifted.size(), 1u);
  EXPECT_EQ(lifted[0].frame, 3);
  EXPECT_EQ(lifted[0].face, 0);
  // (160, 90) is the principal point: straight ahead on the wall.
  EXPECT_NEAR((lifted[0].points[0] - Vec3(5, 0, 1.5)).norm(), 0, 1e-9);
  // (100.5, 40.5): 59.5 px left and 49.5 px up of it at 4 m; left is +x facing -y.
  const Vec3 q(5 + 59.5 / k.fx * 4, 0, 1.5 + 49.5 / k.fy * 4);
  EXPECT_NEAR((lifted[0].points[1] - q).norm(), 0, 1e-9);
  EXPECT_NEAR(lifted[0].width_mm, 0.5 * 4 / k.fx * 1000, 1e-9);
}

FrameCrack Line(int frame, double x0, double x1, double z, double off = 0.0) {
  FrameCrack c;
  c.frame = frame;
  c.face = 0;
  c.points = {Vec3(x0, 0, z + off), Vec3(x1, 0, z + off)};
  c.width_mm = 1.0;
  c.contrast = 0.1;
  return c;
}

TEST(Fusion, TwoOverlappingDetectionsBecomeOneDefect) {
  const FaceIndex faces = RoomFaces();
  // Frames 1 and 2 see the same crack 1 cm apart, overlapping on [2.3, 2.5]; frame 2 also a
  // crack 30 cm above it.
  const std::vector<FrameCrack> cracks = {Line(1, 2.0, 2.5, 1.0), Line(2, 2.3, 2.9, 1.0, 0.01),
                                          Line(2, 2.0, 2.4, 1.3)};
  const std::vector<Defect> d = FuseCracks(cracks, faces, FusionOptions{});
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d[0].frames, (std::vector<int>{1, 2}));
  EXPECT_NEAR(d[0].length_m, 0.9, 0.03);
  for (const Vec3& p : d[0].points) EXPECT_NEAR(p.z(), 1.005, 0.01);
  EXPECT_NEAR(d[0].confidence, 1 - 0.5 * 0.5, 1e-12);
  EXPECT_EQ(d[1].frames, (std::vector<int>{2}));
  EXPECT_NEAR(d[1].length_m, 0.4, 0.03);
  EXPECT_EQ(d[0].id, 0);
  EXPECT_EQ(d[1].id, 1);
}

Defect MakeDefect(std::vector<Vec3> pts, double width_mm) {
  Defect d;
  d.points = std::move(pts);
  d.length_m = PolylineLength3(d.points);
  d.width_mm = width_mm;
  return d;
}

TEST(Scoring, PrecisionRecallAndLocalisationByHand) {
  // Two true cracks on the wall y = 0: A 1 m long at z = 1 (2 mm), B 0.5 m at z = 2 (0.5 mm).
  const std::vector<Crack> truth = {{{Vec3(1, 0, 1), Vec3(2, 0, 1)}, 2.0},
                                    {{Vec3(5, 0, 2), Vec3(5.5, 0, 2)}, 0.5}};
  std::vector<CrackSighting> seen(2);
  seen[0].best_gsd_mm = 1.5;
  seen[1].best_gsd_mm = 3.0;
  // D0: on A, 2 cm off, its first 0.8 m. D1: 10 cm above B (no match). D2: on A for 0.2 m of
  // its 0.6 m (a third: below the half needed, no match).
  const std::vector<Defect> d = {MakeDefect({Vec3(1, 0, 1.02), Vec3(1.8, 0, 1.02)}, 1.8),
                                 MakeDefect({Vec3(5, 0, 2.1), Vec3(5.5, 0, 2.1)}, 0.5),
                                 MakeDefect({Vec3(1.8, 0, 1), Vec3(2.4, 0, 1)}, 2.0)};
  const ScoreOptions o;
  const InspectionScore s = ScoreDefects(truth, seen, d, o);
  EXPECT_EQ(s.detections, 3);
  EXPECT_EQ(s.matched_detections, 1);
  EXPECT_EQ(s.detection_truth, (std::vector<int>{0, -1, -1}));
  InspectionScore both = s;
  MergeScores(&both, s);  // a second scene's truths come after the first's
  EXPECT_EQ(both.detection_truth, (std::vector<int>{0, -1, -1, 2, -1, -1}));
  ASSERT_EQ(s.truths.size(), 2u);
  EXPECT_TRUE(s.truths[0].recalled);
  EXPECT_FALSE(s.truths[1].recalled);
  EXPECT_NEAR(s.truths[0].localisation_m, 0.02, 1e-9);
  EXPECT_NEAR(s.truths[0].length_error_m, -0.2, 1e-9);
  EXPECT_NEAR(s.truths[0].width_error_mm, -0.2, 1e-9);
  const nlohmann::ordered_json j = ScoreToJson(s, o);
  EXPECT_NEAR(j["precision"].get<double>(), 1.0 / 3, 1e-12);
  EXPECT_EQ(j["classes"][0]["class"], "all");
  EXPECT_NEAR(j["classes"][0]["recall"].get<double>(), 0.5, 1e-12);
  EXPECT_EQ(j["classes"][1]["class"], "target");  // >= 1 mm at GSD <= 2 mm: A only
  EXPECT_EQ(j["classes"][1]["cracks"], 1);
  EXPECT_NEAR(j["classes"][1]["recall"].get<double>(), 1.0, 1e-12);
}

TEST(Scoring, SightingsNeedHalfTheCrackInView) {
  const auto [k, pose, depth] = FacingTheWall();
  // In view at 4 m; the second crack lies mostly beyond the left edge of the image.
  const std::vector<std::vector<Vec3>> samples = {
      SamplePolyline({Vec3(5, 0, 1.4), Vec3(5.2, 0, 1.6)}, 0.01),
      SamplePolyline({Vec3(8, 0, 1.5), Vec3(20, 0, 1.5)}, 0.01)};
  std::vector<CrackSighting> s;
  AddSightings(samples, k, pose, depth, ScoreOptions{}, &s);
  EXPECT_EQ(s[0].frames, 1);
  EXPECT_NEAR(s[0].best_gsd_mm, 4000 / k.fx, 1e-9);
  EXPECT_EQ(s[1].frames, 0);
  // A wall 1 m nearer hides the cracks.
  const std::vector<float> nearer(320 * 180, 3.0f);
  AddSightings(samples, k, pose, nearer, ScoreOptions{}, &s);
  EXPECT_EQ(s[0].frames, 1);
}

}  // namespace
}  // namespace asip
