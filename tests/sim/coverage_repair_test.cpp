// Coverage repair: the cheapest insertion on hand-computed routes, the cells lost with a
// viewpoint (expected elsewhere, seen so far, blocked), replacement poses that keep clear and
// see what they claim, and a mission that replaces a viewpoint inside a hidden box.
#include "sim/coverage_repair.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <set>

#include "sim/map_field.h"
#include "sim/mission.h"
#include "testing/scenes.h"
#include "world/occluders.h"

namespace asip {
namespace {

using test::Vp;

constexpr double kPi = 3.14159265358979323846;

TEST(CheapestInsertion, PicksTheLeastDetourAndAvoidsBlockedLegs) {
  const OcclusionIndex open({}, {});
  const std::vector<Vec3> seq = {Vec3(10, 0, 1), Vec3(20, 0, 1)};
  // Detours: before 10: |q| + |q-10| - 10; between: |q-10| + |q-20| - 10; after 20: |q-20|.
  EXPECT_EQ(CheapestInsertion(Vec3(0, 0, 1), seq, Vec3(15, 1, 1), open), 1u);
  EXPECT_EQ(CheapestInsertion(Vec3(0, 0, 1), seq, Vec3(3, 1, 1), open), 0u);
  EXPECT_EQ(CheapestInsertion(Vec3(0, 0, 1), seq, Vec3(24, 0, 1), open), 2u);
  // A wall across y = 0.5 between x = 12 and 30 blocks the legs to q = (15, 1) from 20 and 10
  // ... except from 10 (the wall starts at x = 12): only the end and before-10 places remain
  // with unblocked legs on both sides; from (0, 0) and to (10, 0) is open.
  const OcclusionIndex wall({Segment2{Vec2(12, 0.5), Vec2(30, 0.5)}}, {});
  EXPECT_EQ(CheapestInsertion(Vec3(0, 0, 1), seq, Vec3(15, 1, 1), wall), 0u);
  // Every place blocked: 0.
  const OcclusionIndex fence({Segment2{Vec2(-5, 0.5), Vec2(30, 0.5)}}, {});
  EXPECT_EQ(CheapestInsertion(Vec3(0, 0, 1), seq, Vec3(15, 1, 1), fence), 0u);
}

// A 10 x 6 m room; viewpoint A 2 m in front of the x = 0 wall, facing it.
class RepairTest : public ::testing::Test {
 protected:
  RepairTest()
      : room_(test::RectRoom(10, 6)),
        map_(Vec3(-0.5, -0.5, -0.5), Vec3(10.5, 6.5, 3.5)),
        hits_(Vec3(-0.5, -0.5, -0.5), Vec3(10.5, 6.5, 3.5)) {}

  // Marks the voxels of the box [lo, hi] occupied in the unexplained and hit maps.
  void Occupy(const Vec3& lo, const Vec3& hi) {
    for (double x = lo.x() + 0.05; x < hi.x(); x += 0.1) {
      for (double y = lo.y() + 0.05; y < hi.y(); y += 0.1) {
        for (double z = lo.z() + 0.05; z < hi.z(); z += 0.1) {
          map_.SetLogOdds(map_.IndexOf(Vec3(x, y, z)), map_.max_log_odds());
          hits_.SetLogOdds(hits_.IndexOf(Vec3(x, y, z)), hits_.max_log_odds());
        }
      }
    }
  }

  std::vector<uint32_t> Nominal(const CoverageRepair& r, const Viewpoint& vp) const {
    const OcclusionIndex walls = BuildOcclusion(room_, WorldKind::kReference);
    const VisibilityEvaluator vis(r.surface(), walls, CameraModel{});
    std::vector<uint32_t> cells;
    vis.SeenCells(CameraPose{vp.p, vp.yaw, 0.0}, &cells);
    return cells;
  }

  Scene room_;
  VoxelMap map_, hits_;
  const Viewpoint a_ = Vp(0, Vec3(2, 3, 1.5), kPi);
};

TEST_F(RepairTest, LostCellsAreThoseNoLongerExpectedAndNotSeen) {
  CoverageRepair r(room_, CameraModel{}, 0.1, CoverageRepairOptions{});
  const Viewpoint twin = Vp(1, a_.p, a_.yaw);
  r.Expect(a_);
  r.Expect(twin);
  r.Done(a_.id);
  EXPECT_TRUE(r.LostCells(a_, map_, false).empty());  // the twin still sees them
  r.Done(twin.id);
  const std::vector<uint32_t> nominal = Nominal(r, a_);
  ASSERT_GT(nominal.size(), 500u);
  EXPECT_EQ(r.LostCells(a_, map_, false), nominal);
  r.Track(CameraPose{a_.p, a_.yaw, 0.0}, map_);
  EXPECT_TRUE(r.LostCells(a_, map_, false).empty());
}

TEST_F(RepairTest, BlockedOnlyKeepsTheCellsBehindTheObstacle) {
  Occupy(Vec3(0.8, 2.6, 1.2), Vec3(1.2, 3.4, 1.8));
  CoverageRepair r(room_, CameraModel{}, 0.1, CoverageRepairOptions{});
  r.Expect(a_);
  r.Done(a_.id);
  const std::vector<uint32_t> lost = r.LostCells(a_, map_, true);
  ASSERT_FALSE(lost.empty());
  // The box spans y 2.6-3.4 and z 1.2-1.8 at 0.8-1.2 m from the wall, seen from 2 m: its
  // shadow on the wall spans at most y 3 +- 0.4 x 2 / 0.8 = 2-4 and z 1.5 +- 0.75.
  std::set<uint32_t> in(lost.begin(), lost.end());
  bool centre = false;
  for (uint32_t c : lost) {
    const Vec3 q = r.surface().CellCentre(c);
    EXPECT_NEAR(q.x(), 0.0, 1e-9);
    EXPECT_LE(std::abs(q.y() - 3.0), 1.0 + 0.05) << q.transpose();
    EXPECT_LE(std::abs(q.z() - 1.5), 0.75 + 0.05) << q.transpose();
    centre = centre || (std::abs(q.y() - 3.0) < 0.1 && std::abs(q.z() - 1.5) < 0.1);
  }
  EXPECT_TRUE(centre) << "the cell straight behind the box is lost";
}

TEST_F(RepairTest, ReplacementsKeepClearAndSeeTheCellsTheyClaim) {
  // A box around viewpoint A: it is skipped, and every cell it was to see is lost.
  const Vec3 lo(1.5, 2.5, 0.0), hi(2.5, 3.5, 2.4);
  Occupy(lo, hi);
  const ShapeField field({Box3{lo, hi}}, {});
  CoverageRepairOptions o;
  CoverageRepair r(room_, CameraModel{}, 0.1, o);
  r.Expect(a_);
  r.Done(a_.id);
  const std::vector<uint32_t> lost = r.LostCells(a_, map_, false);
  const LiveView live{&map_, &hits_, &field, 0.3, room_.wall_height};
  const auto anywhere = [](const Vec3&) { return true; };
  const std::vector<Replacement> found = r.Propose(a_, lost, live, anywhere);
  ASSERT_FALSE(found.empty());
  ASSERT_LE(found.size(), static_cast<size_t>(o.max_per_viewpoint));
  const std::set<uint32_t> lost_set(lost.begin(), lost.end());
  const OcclusionIndex walls = BuildOcclusion(room_, WorldKind::kReference);
  const VisibilityEvaluator vis(r.surface(), walls, CameraModel{});
  int total = 0;
  for (size_t k = 0; k < found.size(); ++k) {
    const Viewpoint& v = found[k].viewpoint;
    EXPECT_GE(field.Distance(v.p), 0.3 + o.clearance_m);
    EXPECT_FALSE(AnyOccupiedWithin(hits_, v.p, 0.3 + o.clearance_m));
    EXPECT_GE(found[k].cells, o.min_cells);
    if (k > 0) {
      EXPECT_LE(found[k].cells, found[k - 1].cells);
    }
    // It sees, through the box's voxels, at least the cells it claims of those lost.
    std::vector<uint32_t> seen;
    vis.SeenCells(CameraPose{v.p, v.yaw, 0.0}, &seen);
    int visible = 0;
    for (uint32_t c : seen)
      visible +=
          lost_set.count(c) && map_.RayFree(v.p, r.surface().CellCentre(c) + Vec3(0.12, 0, 0));
    EXPECT_GE(visible, found[k].cells);
    total += found[k].cells;
  }
  EXPECT_LE(total, static_cast<int>(lost.size()));
  EXPECT_GT(total, static_cast<int>(lost.size()) / 2) << "most of the wall is recovered";
  // Nothing reachable: nothing proposed; the best one unreachable: another one first.
  EXPECT_TRUE(r.Propose(a_, lost, live, [](const Vec3&) { return false; }).empty());
  const Vec3 best = found.front().viewpoint.p;
  const std::vector<Replacement> other =
      r.Propose(a_, lost, live, [&](const Vec3& q) { return (q - best).norm() > 1e-9; });
  ASSERT_FALSE(other.empty());
  EXPECT_GT((other.front().viewpoint.p - best).norm(), 1e-9);
}

TEST(CoverageRepairOptions, BadValuesThrowWithTheirNames) {
  CoverageRepairOptions o;
  o.step_m = 0;
  EXPECT_THROW(ValidateCoverageRepairOptions(o), std::invalid_argument);
  o = {};
  o.min_cells = 0;
  try {
    ValidateCoverageRepairOptions(o);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(),
                 "simulate: repair max_per_viewpoint, clearance_m and ray_margin_m must not be "
                 "negative, min_cells must be positive");
  }
}

// Cells of the x = 0 wall seen in the true world along the flown trajectory.
int WallCellsSeen(const Scene& s, const SimResult& r) {
  const TargetSurface surface = BuildTargetSurface(s, 0.1);
  const OcclusionIndex truth = BuildOcclusion(s, WorldKind::kTrue);
  const VisibilityEvaluator vis(surface, truth, CameraModel{});
  std::vector<uint8_t> seen(surface.cell_count(), 0);
  for (const TrajectorySample& t : r.run.trajectory) vis.MarkSeen({t.p, t.yaw, 0.0}, &seen);
  int wall_seen = 0;
  for (size_t c = 0; c < surface.cell_count(); ++c) {
    if (std::abs(surface.CellCentre(c).x()) < 1e-9) wall_seen += seen[c];
  }
  return wall_seen;
}

// A viewpoint 2 m in front of a wall inside a hidden box: skipped, then replaced; the
// replacements are visited and see much more of the wall than the flight without repair.
TEST(Mission, ViewpointInsideHiddenBoxIsReplaced) {
  Scene s = test::WithStart(test::RectRoom(12, 6), Vec3(8.0, 3.0, 1.0));
  s.obstacles.push_back({Vec3(1.5, 2.4, 0.0), Vec3(2.6, 3.6, 2.4)});
  Plan plan;
  plan.method = "test";
  plan.path = {s.start, Vec3(2, 3, 1.5), Vec3(9, 3, 1.5)};
  plan.viewpoints = {Vp(0, Vec3(2, 3, 1.5), kPi), Vp(1, Vec3(9, 3, 1.5), 0.0)};
  for (const ExecutionMode mode : {ExecutionMode::kStop, ExecutionMode::kClusters}) {
    SimOptions o;
    o.control.execution = mode;
    const SimResult r = RunMission(s, plan, o);
    ASSERT_EQ(r.unreachable.size(), 1u) << ToString(mode);
    EXPECT_EQ(r.unreachable[0].viewpoint, 0);
    ASSERT_FALSE(r.replacements.empty()) << ToString(mode);
    std::set<int> visited;
    for (const Visit& v : r.run.visits) visited.insert(v.viewpoint);
    for (const Replacement& x : r.replacements) {
      EXPECT_EQ(x.replaces, 0);
      EXPECT_TRUE(x.skipped);
      EXPECT_GE(x.viewpoint.id, 2);
      EXPECT_TRUE(visited.count(x.viewpoint.id)) << "replacement " << x.viewpoint.id;
    }
    EXPECT_EQ(r.run.metrics["replacement_viewpoints"], r.replacements.size());
    EXPECT_EQ(r.run.metrics["replacements"].size(), r.replacements.size());
    EXPECT_EQ(r.collisions, 0);
    SimOptions off = o;
    off.repair.enabled = false;
    const SimResult without = RunMission(s, plan, off);
    EXPECT_TRUE(without.replacements.empty());
    const int with_repair = WallCellsSeen(s, r), without_repair = WallCellsSeen(s, without);
    // The viewpoint's own view is about 8 m^2 of the wall. In stop mode the UAV turns to the
    // viewpoint's yaw only at it, so without repair the wall is hardly seen; cluster flight
    // turns on the approach and sees most of it already. Repair never costs coverage.
    EXPECT_GE(with_repair, 600) << ToString(mode);
    EXPECT_GE(with_repair, without_repair - 50) << ToString(mode);
    if (mode == ExecutionMode::kStop) {
      EXPECT_GT(with_repair, without_repair + 200);
    }
    std::printf("%s: wall cells seen %d with repair, %d without\n", ToString(mode).c_str(),
                with_repair, without_repair);
  }
}

}  // namespace
}  // namespace asip
