// The pieces of the fc-style and hcpp-style baselines on hand-made cases (greedy set cover,
// surface samples, sub-space partition, hierarchical tour) and both methods on generated scenes.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "global/greedy_cover.h"
#include "global/planner.h"
#include "global/subspaces.h"
#include "testing/scenes.h"

namespace asip {
namespace {

// Cells 0..5 and four sets; the classic greedy example.
const std::vector<std::vector<uint32_t>> kSets = {{0, 1, 2, 3}, {0, 1, 4}, {2, 3, 5}, {4, 5}};

TEST(GreedySetCover, PicksLargestNewAreaFirst) {
  const std::vector<double> area(6, 1.0);
  std::vector<uint8_t> covered(6, 0);
  // A (4 new cells), then D (2 new: 4 and 5) rather than B or C (1 new each).
  EXPECT_EQ(GreedySetCover(kSets, {0, 1, 2, 3}, area, &covered), (std::vector<int>{0, 3}));
  EXPECT_EQ(covered, std::vector<uint8_t>(6, 1));
}

TEST(GreedySetCover, WeighsByAreaAndRespectsPoolAndCoveredCells) {
  // Cell 5 is large: C gains 5 m^2 first, then B (cells 0, 1, 4: 3 m^2) finishes the cover.
  const std::vector<double> area = {1, 1, 1, 1, 1, 3};
  std::vector<uint8_t> covered(6, 0);
  EXPECT_EQ(GreedySetCover(kSets, {0, 1, 2, 3}, area, &covered), (std::vector<int>{2, 1}));
  // Only B and D may be used, with cells 0 and 1 covered already: D (cells 4 and 5), after
  // which B adds nothing.
  std::vector<uint8_t> pre = {1, 1, 0, 0, 0, 0};
  EXPECT_EQ(GreedySetCover(kSets, {1, 3}, area, &pre), (std::vector<int>{3}));
  EXPECT_EQ(pre, (std::vector<uint8_t>{1, 1, 0, 0, 1, 1}));
}

TEST(GreedySetCover, TiesGoToTheLowerIndexAndSmallGainsStop) {
  const std::vector<std::vector<uint32_t>> sets = {{0}, {1}, {2, 3}};
  const std::vector<double> area = {1.0, 1.0, 0.4, 0.4};
  std::vector<uint8_t> covered(4, 0);
  GreedyCoverOptions o;
  o.min_gain_m2 = 0.9;  // the 0.8 m^2 set is not worth it
  EXPECT_EQ(GreedySetCover(sets, {2, 1, 0}, area, &covered, o), (std::vector<int>{0, 1}));
  o.max_picks = 1;
  std::vector<uint8_t> fresh(4, 0);
  EXPECT_EQ(GreedySetCover(sets, {0, 1, 2}, area, &fresh, o), (std::vector<int>{0}));
}

TEST(RemoveRedundant, DropsSetsOthersCover) {
  const std::vector<double> area(6, 1.0);
  // A is covered by B and C together; B and C each have a cell of their own.
  EXPECT_EQ(RemoveRedundant(kSets, {0, 1, 2}, area, 0.0), (std::vector<int>{1, 2}));
  // Allowing 1 m^2 of unique area to go, the smaller B and C (one unique cell each) go; A
  // then sees four cells alone and stays.
  EXPECT_EQ(RemoveRedundant(kSets, {0, 1, 2}, area, 1.0), (std::vector<int>{0}));
}

Scene Room(double w, double h) { return test::WithStart(test::RectRoom(w, h), {1, 1, 1}); }

TEST(SampleColumns, EvenlySpacedOnEveryFace) {
  const TargetSurface ts = BuildTargetSurface(Room(4, 4), 0.1);
  const std::vector<int> cols = SampleColumns(ts, 0.5);
  // Each 4 m face is its own chain (the corners turn by 90 degrees): 8 samples 0.5 m apart.
  ASSERT_EQ(cols.size(), 32u);
  for (size_t i = 0; i < cols.size(); ++i) {
    const CellColumn& c = ts.columns[cols[i]];
    const Face& f = ts.faces[c.face];
    const double s = (c.xy - f.a).dot((f.b - f.a).normalized());
    EXPECT_NEAR(s, 0.25 + 0.5 * (i % 8), 0.051) << i;
  }
}

TEST(Subspaces, TilesTheFreeSpaceOfAnEmptyRoom) {
  const FreeGrid grid(Room(20, 10), FreeGridOptions{.resolution_m = 0.1, .inflation_m = 0.3});
  const Subspaces s = DecomposeFreeSpace(grid, {.tile_m = 10.0, .min_area_m2 = 6.0});
  ASSERT_EQ(s.count(), 2);
  EXPECT_EQ(s.cells[0] + s.cells[1], grid.num_free());
  EXPECT_NEAR(static_cast<double>(s.cells[0]), static_cast<double>(s.cells[1]), 100.0);
  // Free cell centres run from x = 0.45 (0.3 m radius + half a cell diagonal from the wall)
  // to 9.95 in the first tile: their mean is 5.2, and the centre a cell next to it.
  EXPECT_NEAR(s.centre[0].x(), 5.2, 0.051);
  EXPECT_NEAR(s.centre[1].x(), 14.8, 0.051);
  EXPECT_NEAR(s.centre[0].y(), 5.0, 0.051);
  EXPECT_EQ(s.Of({3, 3}), 0);
  EXPECT_EQ(s.Of({17, 3}), 1);
  EXPECT_EQ(s.Of({0.1, 3}), -1);  // within the UAV radius of the boundary
  // Pieces below the minimum area merge: everything becomes one sub-space.
  EXPECT_EQ(DecomposeFreeSpace(grid, {.tile_m = 10.0, .min_area_m2 = 1e6}).count(), 1);
  EXPECT_THROW(DecomposeFreeSpace(grid, {.tile_m = 0.0}), std::invalid_argument);
}

TEST(Subspaces, PartitionTheFreeCellsOfGeneratedScenes) {
  for (int config : {3, 5}) {
    const Scene scene = test::GeneratedScene(config, 2);
    const FreeGrid grid(scene, FreeGridOptions{.resolution_m = 0.1, .inflation_m = 0.3});
    const SubspaceOptions o;
    const Subspaces s = DecomposeFreeSpace(grid, o);
    ASSERT_GE(s.count(), 4) << config;
    std::vector<int64_t> count(s.count(), 0);
    for (int iy = 0; iy < grid.ny(); ++iy) {
      for (int ix = 0; ix < grid.nx(); ++ix) {
        const int l = s.label[static_cast<size_t>(iy) * grid.nx() + ix];
        if (!grid.IsFree(Cell{ix, iy})) {
          ASSERT_EQ(l, -1);
          continue;
        }
        ASSERT_GE(l, 0);
        ASSERT_LT(l, s.count());
        ++count[l];
      }
    }
    int64_t total = 0;
    for (int k = 0; k < s.count(); ++k) {
      EXPECT_EQ(count[k], s.cells[k]);
      total += count[k];
      // Each sub-space is connected: a flood fill from one cell reaches all of them.
      std::vector<char> seen(s.label.size(), 0);
      const Cell c0 = grid.CellOf(s.centre[k]);
      ASSERT_EQ(s.Of(s.centre[k]), k);
      std::vector<Cell> stack = {c0};
      seen[static_cast<size_t>(c0.iy) * grid.nx() + c0.ix] = 1;
      int64_t reached = 0;
      while (!stack.empty()) {
        const Cell c = stack.back();
        stack.pop_back();
        ++reached;
        for (const Cell d : {Cell{1, 0}, Cell{-1, 0}, Cell{0, 1}, Cell{0, -1}}) {
          const Cell n{c.ix + d.ix, c.iy + d.iy};
          if (!grid.InGrid(n)) continue;
          const size_t j = static_cast<size_t>(n.iy) * grid.nx() + n.ix;
          if (seen[j] || s.label[j] != k) continue;
          seen[j] = 1;
          stack.push_back(n);
        }
      }
      EXPECT_EQ(reached, s.cells[k]) << "config " << config << " sub-space " << k;
    }
    EXPECT_EQ(total, grid.num_free());
  }
}

// Points on a line: node 0 the start, then viewpoints, then sub-space centres; cost |dx|.
std::vector<double> LineCosts(const std::vector<double>& x) {
  std::vector<double> c(x.size() * x.size());
  for (size_t i = 0; i < x.size(); ++i) {
    for (size_t j = 0; j < x.size(); ++j) c[i * x.size() + j] = std::abs(x[i] - x[j]);
  }
  return c;
}

TEST(SequenceBySubspace, VisitsSubspacesInOrderAndSortsInside) {
  // Start 0; viewpoints at 12, 3, 18, 7, 14 in sub-spaces 1, 0, 1, 0, 1; centres 5 and 15.
  const std::vector<double> x = {0, 12, 3, 18, 7, 14, 5, 15};
  const SubspaceTour t = SequenceBySubspace(LineCosts(x), {1, 0, 1, 0, 1}, 2);
  EXPECT_EQ(t.subspaces, (std::vector<int>{0, 1}));
  ASSERT_EQ(t.viewpoints.size(), 2u);
  EXPECT_EQ(t.viewpoints[0], (std::vector<int>{1, 3}));
  EXPECT_EQ(t.viewpoints[1], (std::vector<int>{0, 4, 2}));
  // A given order is kept.
  const SubspaceTour r = SequenceBySubspace(LineCosts(x), {1, 0, 1, 0, 1}, 2, {}, {1, 0});
  EXPECT_EQ(r.subspaces, (std::vector<int>{1, 0}));
  ASSERT_EQ(r.viewpoints.size(), 2u);
  EXPECT_EQ(r.viewpoints[0].size(), 3u);
  EXPECT_EQ(r.viewpoints[1].size(), 2u);
  EXPECT_THROW(SequenceBySubspace(LineCosts(x), {1, 0, 1, 0, 1}, 2, {}, {1}),
               std::invalid_argument);
}

TEST(SequenceBySubspace, EndsEachSubspaceTowardTheNext) {
  // Start 5.2; sub-space 0 holds 4 and 6, sub-space 1 holds 16; centres 5 and 15.
  const std::vector<double> x = {5.2, 4, 6, 16, 5, 15};
  const SubspaceTour toward = SequenceBySubspace(LineCosts(x), {0, 0, 1}, 2);
  EXPECT_EQ(toward.viewpoints[0], (std::vector<int>{0, 1}));  // 4 then 6, leaving toward 15
  SubspaceTourOptions o;
  o.exit_toward_next = false;
  const SubspaceTour open = SequenceBySubspace(LineCosts(x), {0, 0, 1}, 2, o);
  EXPECT_EQ(open.viewpoints[0], (std::vector<int>{1, 0}));  // 6 then 4: the shorter open path
}

TEST(Baselines, ClustersAreSubspacesVisitedOnceAndPlansRepeat) {
  const Scene scene = test::GeneratedScene(2, 3);
  for (const std::string method : {"fc-style", "hcpp-style"}) {
    const Plan plan = PlanScene(scene, method, GlobalPlanOptions{});
    EXPECT_EQ(plan.method, method);
    EXPECT_TRUE(plan.settings.contains(method));
    EXPECT_GE(plan.metrics["coverage"].get<double>(), 0.995) << method;
    std::set<int> subspaces;
    for (size_t c = 0; c < plan.clusters.size(); ++c) {
      EXPECT_EQ(plan.clusters[c].id, static_cast<int>(c));
      EXPECT_TRUE(subspaces.insert(plan.clusters[c].segment).second) << "visited twice";
      for (int v : plan.clusters[c].viewpoints) {
        EXPECT_EQ(plan.viewpoints[v].segment, plan.clusters[c].segment);
      }
    }
    EXPECT_GE(plan.clusters.size(), 4u);
    const Plan again = PlanScene(scene, method, GlobalPlanOptions{});
    ASSERT_EQ(again.viewpoints.size(), plan.viewpoints.size());
    for (size_t i = 0; i < plan.viewpoints.size(); ++i) {
      EXPECT_EQ(again.viewpoints[i].p, plan.viewpoints[i].p);
      EXPECT_EQ(again.viewpoints[i].yaw, plan.viewpoints[i].yaw);
    }
  }
}

TEST(Baselines, FcStyleTurnsTowardTheMeanSeenDirection) {
  // In a 5.5 m x 4 m room a candidate 1 m off the middle of the long wall (the sixth of its
  // 11 samples), facing it, sees a symmetric patch: its mean direction is the wall normal
  // reversed.
  const Scene room = Room(5.5, 4);
  const PlanningContext ctx(room, CommonPlanOptions{});
  SurfaceCandidateOptions o;
  o.distances_m = {1.0};
  o.heights_m = {1.5};
  int middle = 0;
  for (const CoverCandidate& c : SurfaceCandidates(ctx, o)) {
    if (std::abs(c.p.x() - 2.75) < 1e-6 && std::abs(c.p.y() - 1.0) < 1e-9) {
      EXPECT_NEAR(c.yaw, -kPi / 2, 1e-3);
      ++middle;
    }
    EXPECT_GE(ctx.solids().Clearance(Xy(c.p)), 0.4 - 1e-9);
    EXPECT_FALSE(c.seen.empty());
  }
  EXPECT_EQ(middle, 1);
}

}  // namespace
}  // namespace asip
