// The adaptive view-angle planner: the weight, the candidate sums against a brute-force reading
// of the camera model, blocked viewpoints behind an unmapped box, and the turn toward the cells
// it hides.
#include "local/view_angle.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "testing/scenes.h"
#include "world/occluders.h"

namespace asip {
namespace {

// A 10 x 6 m room, 3 m high. The inspected wall is y = 6 (normal -y); the viewpoint stands
// 2 m in front of it looking up the y axis (yaw pi / 2).
Scene Room() { return test::RectRoom(10, 6); }

struct Fixture {
  Scene scene = Room();
  TargetSurface surface = BuildTargetSurface(scene, 0.1);
  OcclusionIndex reference = BuildOcclusion(scene, WorldKind::kReference);
  VoxelMap map = MakeSceneMap(scene);
  // The walls seeded, the room's air observed free (as after a few LiDAR sweeps).
  Fixture() {
    map.SeedFromScene(scene);
    const double r = map.resolution();
    for (double z = r / 2; z < 3.0; z += r)
      for (double y = r / 2; y < 6.0; y += r)
        for (double x = r / 2; x < 10.0; x += r) {
          const Vec3i i = map.IndexOf(Vec3(x, y, z));
          if (map.StateAt(i) != VoxelState::kOccupied) map.SetLogOdds(i, map.min_log_odds());
        }
  }
  // Marks the voxels of an axis-aligned box occupied, as the LiDAR would.
  void Occupy(const Vec3& lo, const Vec3& hi) {
    const double r = map.resolution();
    for (double z = lo.z() + r / 2; z < hi.z(); z += r)
      for (double y = lo.y() + r / 2; y < hi.y(); y += r)
        for (double x = lo.x() + r / 2; x < hi.x(); x += r) {
          map.SetLogOdds(map.IndexOf(Vec3(x, y, z)), map.max_log_odds());
        }
  }
};

const CameraPose kNominal{Vec3(5, 4, 1.5), kPi / 2};

TEST(ViewAngle, NothingBlockedKeepsTheNominalAngle) {
  Fixture f;
  ViewAnglePlanner planner(f.surface, f.reference, CameraModel{});
  EXPECT_FALSE(planner.MarkBlocked(f.map, 0, kNominal));
  const ViewDecision d = planner.Decide(f.map, kNominal.p, kNominal.yaw);
  EXPECT_FALSE(d.adapted);
  EXPECT_DOUBLE_EQ(d.yaw, kNominal.yaw);
  EXPECT_EQ(d.occluded_score, 0.0);
  EXPECT_GT(d.cells_considered, 100);
}

TEST(ViewAngle, WeightPrefersTheNominalAngle) {
  Fixture f;
  ViewAngleOptions o;
  o.candidates = 8;  // 45 degree bins
  ViewAnglePlanner planner(f.surface, f.reference, CameraModel{}, o);
  std::vector<double> total, occluded;
  // From the room's centre with equal scores the two long walls look alike; only the weight
  // (cos(phi - phi_i) + 1) / 2 tells them apart: 1 toward y = 6, 0 toward y = 0.
  planner.CandidateScores(f.map, Vec3(5, 3, 1.5), kPi / 2, &total, &occluded);
  ASSERT_EQ(total.size(), 8u);
  EXPECT_GT(total[2], 0.0);               // pi / 2
  EXPECT_NEAR(total[6], 0.0, 1e-12);      // 3 pi / 2: weight 0
  EXPECT_NEAR(total[0], total[4], 1e-9);  // symmetric room, weights 1/2 both
}

// Candidate sums agree with InView + the planner's ray test per candidate, at random positions.
TEST(ViewAngle, CandidateSumsMatchBruteForce) {
  Fixture f;
  f.Occupy(Vec3(4.0, 4.6, 0.0), Vec3(5.0, 5.0, 2.0));
  ViewAngleOptions o;
  o.candidates = 72;
  o.cell_stride = 3;
  ViewAnglePlanner planner(f.surface, f.reference, CameraModel{}, o);
  planner.MarkBlocked(f.map, 0, kNominal);
  const CameraFrustum frustum{CameraModel{}};
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> ux(1.0, 9.0), uy(1.0, 4.2), uz(0.5, 2.5);
  for (int trial = 0; trial < 5; ++trial) {
    const Vec3 p(ux(rng), uy(rng), uz(rng));
    std::vector<double> total, occluded;
    planner.CandidateScores(f.map, p, 0.3, &total, &occluded);
    for (int k = 0; k < o.candidates; k += 5) {
      const double yaw = 2 * kPi * k / o.candidates;
      double sum = 0.0;
      for (size_t s = 0; s < planner.sample_count(); ++s) {
        const uint32_t cell = planner.SampleCell(s);
        const Vec3 q = f.surface.CellCentre(cell);
        if (!InView(frustum, {p, yaw}, q, f.surface.CellNormal(cell))) continue;
        const Vec3 d = q - p;
        const Vec2& n = f.surface.CellNormal(cell);
        const double cos_inc = -(n.x() * d.x() + n.y() * d.y()) / d.norm();
        const double back = std::min(0.5 * d.norm(), o.ray_end_margin_m / std::max(cos_inc, 0.2));
        if (!f.map.RayFree(p, q - d * (back / d.norm()))) continue;
        sum += planner.Score(s);
      }
      const double w = (std::cos(yaw - 0.3) + 1) / 2;
      EXPECT_NEAR(total[k], w * sum, 1e-6 * (1 + sum)) << "trial " << trial << " k " << k;
    }
  }
}

TEST(ViewAngle, UnmappedBoxBlocksTheViewAndTheNeighbourTurnsToward) {
  Fixture f;
  // A box 0.4 m in front of the wall, 1 m wide, 2 m tall, right in the nominal view.
  f.Occupy(Vec3(4.5, 5.2, 0.0), Vec3(5.5, 5.6, 2.0));
  ViewAnglePlanner planner(f.surface, f.reference, CameraModel{});
  EXPECT_TRUE(planner.MarkBlocked(f.map, 7, kNominal));
  const int open = planner.OpenOccludedCells(7);
  EXPECT_GT(open, 10);
  // From (2.5, 4.5) the region behind the box lies at bearings of 27 to 37 degrees, outside
  // the nominal view (90 +- 43.5 degrees); the planner turns toward it (the yaw drops).
  const Vec3 side(2.5, 4.5, 1.5);
  const ViewDecision d = planner.Decide(f.map, side, kPi / 2);
  EXPECT_TRUE(d.adapted);
  EXPECT_LT(d.yaw, DegToRad(37 + 43.5));
  EXPECT_GT(d.yaw, DegToRad(27 - 43.5));
  EXPECT_GT(d.score, d.nominal_score);
  // Looking that way scans occluded cells; the open count falls.
  EXPECT_GT(planner.MarkScanned(f.map, {side, d.yaw}), 0);
  EXPECT_LT(planner.OpenOccludedCells(7), open);
}

TEST(ViewAngle, ScannedCellsLoseTheirScore) {
  Fixture f;
  ViewAngleOptions o;
  ViewAnglePlanner planner(f.surface, f.reference, CameraModel{}, o);
  const int marked = planner.MarkScanned(f.map, kNominal);
  EXPECT_GT(marked, 50);
  EXPECT_EQ(planner.MarkScanned(f.map, kNominal), 0);  // already scanned
  int scanned = 0;
  for (size_t s = 0; s < planner.sample_count(); ++s) {
    if (planner.IsScanned(s)) {
      ++scanned;
      EXPECT_DOUBLE_EQ(planner.Score(s), o.score_scanned);
    } else {
      EXPECT_DOUBLE_EQ(planner.Score(s), o.score_initial);
    }
  }
  EXPECT_EQ(scanned, marked);
}

// Through unobserved voxels a cell is not counted as scanned, unless the option says so.
TEST(ViewAngle, ScannedNeedsObservedSpace) {
  const Scene room = Room();
  const TargetSurface surface = BuildTargetSurface(room, 0.1);
  const OcclusionIndex reference = BuildOcclusion(room, WorldKind::kReference);
  VoxelMap unknown = MakeSceneMap(room);
  unknown.SeedFromScene(room);  // walls only: the air is unobserved
  ViewAnglePlanner strict(surface, reference, CameraModel{});
  EXPECT_EQ(strict.MarkScanned(unknown, kNominal), 0);
  ViewAngleOptions o;
  o.scanned_needs_observed = false;
  ViewAnglePlanner lax(surface, reference, CameraModel{}, o);
  EXPECT_GT(lax.MarkScanned(unknown, kNominal), 50);
}

// The chosen angle is the weighted argmax among the candidates that see occluded cells, even
// when another angle, seeing only ordinary cells, sums more (a gate tested on the global argmax
// alone would keep the nominal angle here).
TEST(ViewAngle, TurnsTowardOccludedCellsWhenTheGlobalArgmaxSeesNone) {
  Fixture f;
  f.Occupy(Vec3(4.5, 5.2, 0.0), Vec3(5.5, 5.6, 2.0));
  ViewAngleOptions o;
  o.cell_stride = 2;  // fewer occluded samples: the case needs them to sum less than the wall
  ViewAnglePlanner planner(f.surface, f.reference, CameraModel{}, o);
  ASSERT_TRUE(planner.MarkBlocked(f.map, 7, kNominal));
  // From (3, 3) facing the wall y = 0, its cells already scanned; the box's shadow on y = 6
  // (x = 4.4 to 5.6) lies at bearings of 49 to 65 degrees, the unscanned wall x = 0 at 180.
  const Vec3 p(3, 3, 1.5);
  const double nominal = -kPi / 2;
  planner.MarkScanned(f.map, {p, nominal});
  std::vector<double> total, occluded;
  planner.CandidateScores(f.map, p, nominal, &total, &occluded);
  const size_t global = std::max_element(total.begin(), total.end()) - total.begin();
  ASSERT_LT(occluded[global], o.min_score);  // the precondition of the case
  const ViewDecision d = planner.Decide(f.map, p, nominal);
  EXPECT_TRUE(d.adapted);
  EXPECT_GE(d.occluded_score, o.min_score);
  EXPECT_LT(d.score, total[global]);
  EXPECT_GE(d.score, o.min_gain * d.nominal_score);
  EXPECT_LE(std::abs(WrapAngle(d.yaw - DegToRad(57))), DegToRad(43.5));
}

TEST(ViewAngle, RejectsBadOptions) {
  Fixture f;
  ViewAngleOptions o;
  o.candidates = 2;
  EXPECT_THROW(ViewAnglePlanner(f.surface, f.reference, CameraModel{}, o), std::invalid_argument);
  o = {};
  o.min_gain = 0.5;
  EXPECT_THROW(ViewAnglePlanner(f.surface, f.reference, CameraModel{}, o), std::invalid_argument);
}

}  // namespace
}  // namespace asip
