// Hand-computed visibility cases (SPEC section 4): a 4 x 4 m room 2 m high, an occluding box, and
// each of FOV, range, incidence and occlusion on both sides of its edge.
#include "sensing/visibility.h"

#include <gtest/gtest.h>

#include <random>

#include "testing/scenes.h"
#include "world/occluders.h"

namespace asip {
namespace {

Scene Room4x4() { return test::RectRoom(4, 4, 2.0); }

double SeenFraction(const Scene& scene, const CameraPose& pose, WorldKind kind) {
  const TargetSurface surface = BuildTargetSurface(scene, 0.1);
  const OcclusionIndex occ = BuildOcclusion(scene, kind);
  const VisibilityEvaluator vis(surface, occ, CameraModel{});
  return vis.SeenArea(pose) / surface.TotalArea();
}

TEST(Visibility, RoomOfFourMetresSeesThreePointEightByTwo) {
  const Scene room = Room4x4();
  const TargetSurface surface = BuildTargetSurface(room, 0.1);
  EXPECT_NEAR(surface.TotalArea(), 32.0, 1e-9);
  // 2 tan(43.5 deg) * 2 m = 3.796 m wide: 38 columns of 0.1 m; all 20 rows of the 2 m wall.
  EXPECT_NEAR(SeenFraction(room, {Vec3(2, 2, 1), 0.0}, WorldKind::kTrue), 0.2375, 1e-9);
}

TEST(Visibility, BoxInFrontCastsItsShadow) {
  Scene room = Room4x4();
  // Near face at x = 2.9, half-width 0.5: the shadow on x = 4 spans |y - 2| <= 0.5 * 2 / 0.9
  // = 1.111 m, 22 columns; a box as tall as the room blocks all 20 rows: 4.4 m^2 of 7.6.
  room.obstacles.push_back({Vec3(2.9, 1.5, 0.0), Vec3(3.1, 2.5, 2.0)});
  const CameraPose pose{Vec3(2, 2, 1), 0.0};
  EXPECT_NEAR(SeenFraction(room, pose, WorldKind::kTrue), (7.6 - 4.4) / 32.0, 1e-9);
  // The reference map does not hold the box.
  EXPECT_NEAR(SeenFraction(room, pose, WorldKind::kReference), 0.2375, 1e-9);
}

// Sees(pose, cell) agrees with SeenCells for every cell, over fixed-seed random poses in a
// generated scene with hidden boxes, with and without a GSD limit.
TEST(Visibility, SeesAgreesWithSeenCells) {
  const Scene scene = test::GeneratedScene(2, 7, 4);
  const TargetSurface surface = BuildTargetSurface(scene, 0.2);
  const OcclusionIndex occ = BuildOcclusion(scene, WorldKind::kTrue);
  std::mt19937 rng(5);
  Vec2 lo = scene.boundary.front(), hi = lo;
  for (const Vec2& p : scene.boundary) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  std::uniform_real_distribution<double> ux(lo.x(), hi.x()), uy(lo.y(), hi.y()),
      uz(0.3, scene.wall_height - 0.3), uyaw(-3.1, 3.1), upitch(-0.4, 0.4);
  int seen_total = 0;
  for (int k = 0; k < 40; ++k) {
    // Every other pose with a GSD limit of 1.5 mm/px.
    const VisibilityEvaluator vis(surface, occ, CameraModel{}, k % 4 < 2 ? 0.0 : 1.5);
    const CameraPose pose{Vec3(ux(rng), uy(rng), uz(rng)), uyaw(rng), k % 2 ? upitch(rng) : 0.0};
    std::vector<uint32_t> cells;
    vis.SeenCells(pose, &cells);
    std::vector<uint8_t> flag(surface.cell_count(), 0);
    for (uint32_t c : cells) flag[c] = 1;
    for (uint32_t c = 0; c < surface.cell_count(); ++c) {
      ASSERT_EQ(vis.Sees(pose, c), flag[c] == 1) << "pose " << k << " cell " << c;
    }
    seen_total += static_cast<int>(cells.size());
  }
  EXPECT_GT(seen_total, 1000) << "the poses see something";
}

TEST(Visibility, LowBoxShadowsOnlyTheLowRows) {
  Scene room = Room4x4();
  room.obstacles.push_back({Vec3(2.9, 1.5, 0.0), Vec3(3.1, 2.5, 0.5)});
  const CameraPose pose{Vec3(2, 2, 1), 0.0};
  const double f = SeenFraction(room, pose, WorldKind::kTrue);
  EXPECT_LT(f, 0.2375);
  EXPECT_GT(f, 0.2375 - 4.4 / 32.0);
}

// A single point in front of a face with normal -x, seen from a camera at the origin.
class InViewEdges : public ::testing::Test {
 protected:
  CameraFrustum f{CameraModel{}};
  Vec2 n{-1.0, 0.0};
  bool Seen(const Vec3& q, double yaw = 0.0, Vec2 normal = {-1, 0}) {
    return InView(f, {Vec3::Zero(), yaw}, q, normal);
  }
};

TEST_F(InViewEdges, HorizontalFov) {
  const double x = 2.0;
  EXPECT_TRUE(Seen({x, x * std::tan(DegToRad(43.4)), 0}));
  EXPECT_FALSE(Seen({x, x * std::tan(DegToRad(43.6)), 0}));
  EXPECT_TRUE(Seen({x, -x * std::tan(DegToRad(43.4)), 0}));
}

TEST_F(InViewEdges, VerticalFov) {
  const double x = 2.0;
  EXPECT_TRUE(Seen({x, 0, x * std::tan(DegToRad(28.9))}));
  EXPECT_FALSE(Seen({x, 0, x * std::tan(DegToRad(29.1))}));
  EXPECT_FALSE(Seen({x, 0, -x * std::tan(DegToRad(29.1))}));
}

TEST_F(InViewEdges, Range) {
  EXPECT_TRUE(Seen({3.99, 0, 0}));
  EXPECT_FALSE(Seen({4.01, 0, 0}));
  EXPECT_TRUE(Seen({0.31, 0, 0}));
  EXPECT_FALSE(Seen({0.29, 0, 0}));
}

TEST_F(InViewEdges, Incidence) {
  // The face normal turned away from the ray by 74.9 and 75.1 degrees.
  const auto normal = [](double deg) {
    return Vec2(-std::cos(DegToRad(deg)), std::sin(DegToRad(deg)));
  };
  EXPECT_TRUE(Seen({2, 0, 0}, 0.0, normal(74.9)));
  EXPECT_FALSE(Seen({2, 0, 0}, 0.0, normal(75.1)));
  EXPECT_FALSE(Seen({2, 0, 0}, 0.0, Vec2(1, 0)));  // the back of the face
}

TEST_F(InViewEdges, YawTurnsTheFrustum) {
  EXPECT_FALSE(Seen({2, 0, 0}, kPi));
  EXPECT_TRUE(Seen({0, 2, 0}, kPi / 2, Vec2(0, -1)));
}

TEST(Visibility, OcclusionEdgeOnBothSides) {
  // A 4 x 4 room and a thin interior wall (2 cm) whose tip stops just short of, or just
  // past, the ray from (1, 2) to the face cell at (4, 2.05).
  for (double tip : {2.0 - 0.01, 2.1}) {
    Scene s = Room4x4();
    s.walls.push_back({{{3.0, 0.5}, {3.0, tip}}, false, 0.02, ""});
    const TargetSurface surface = BuildTargetSurface(s, 0.1);
    const OcclusionIndex occ = BuildOcclusion(s, WorldKind::kReference);
    const VisibilityEvaluator vis(surface, occ, CameraModel{});
    std::vector<uint32_t> seen;
    vis.SeenCells({Vec3(1, 2, 1.05), 0.0}, &seen);
    bool cell_seen = false;
    for (uint32_t c : seen) {
      const Vec3 q = surface.CellCentre(c);
      cell_seen |= std::abs(q.x() - 4) < 1e-9 && std::abs(q.y() - 2.05) < 1e-9 &&
                   std::abs(q.z() - 1.05) < 1e-9;
    }
    // The ray crosses x = 3 at y = 2.0333.
    EXPECT_EQ(cell_seen, tip < 2.0333) << "tip at y = " << tip;
  }
}

}  // namespace
}  // namespace asip
