// The onboard node's view of a flight: coverage added in batches equals the coverage of all
// poses at once, and the markers carry one point per cell, viewpoint and voxel, coloured by
// their state.
#include "live_view.h"

#include <gtest/gtest.h>

#include "testing/scenes.h"

namespace asip::ros1 {
namespace {

TEST(CoverageSoFar, BatchesAddUpToTheCoverageOfAllPoses) {
  const Scene room = test::RectRoom(6, 4, 2.5);
  const EvalOptions o;
  const std::vector<CameraPose> a = {{Vec3(3, 2, 1.2), 0.0, 0.0}, {Vec3(3, 2, 1.2), kPi / 2, 0.0}};
  const std::vector<CameraPose> b = {{Vec3(3, 2, 1.2), kPi, 0.0}};
  CoverageSoFar so_far(room, o);
  EXPECT_EQ(so_far.coverage(), 0.0);
  so_far.Add(a);
  const double after_a = so_far.coverage();
  EXPECT_GT(after_a, 0.0);
  so_far.Add(b);
  std::vector<CameraPose> all = a;
  all.insert(all.end(), b.begin(), b.end());
  EXPECT_NEAR(so_far.coverage(), ComputeCoverage(room, all, false, o).coverage(), 1e-12);
  EXPECT_GT(so_far.coverage(), after_a);
  so_far.Add(a);  // seen again: nothing new
  EXPECT_NEAR(so_far.coverage(), ComputeCoverage(room, all, false, o).coverage(), 1e-12);
}

TEST(LiveMarkers, OnePointPerCellViewpointAndVoxel) {
  const Scene room = test::RectRoom(6, 4, 2.5);
  CoverageSoFar cov(room, EvalOptions{});
  cov.Add({{Vec3(3, 2, 1.2), 0.0, 0.0}});
  Plan plan;
  plan.viewpoints = {test::Vp(0, Vec3(2, 2, 1)), test::Vp(1, Vec3(4, 2, 1)),
                     test::Vp(2, Vec3(3, 1, 1))};
  const std::vector<VoxelMark> voxels = {{Vec3(1, 1, 1), false}, {Vec3(2, 1, 1), true}};
  const visualization_msgs::MarkerArray m =
      LiveMarkers(cov, plan, CameraModel{}, {0}, {2}, voxels, 0.1, "map", 5.0);
  ASSERT_EQ(m.markers.size(), 4u);
  const auto& cells = m.markers[0];
  EXPECT_EQ(cells.ns, "coverage");
  EXPECT_EQ(cells.points.size(), cov.surface().cell_count());
  size_t green = 0;
  for (const auto& c : cells.colors) green += c.g > c.r ? 1 : 0;
  size_t seen = 0;
  for (uint8_t s : cov.seen()) seen += s;
  EXPECT_EQ(green, seen);
  const auto& dots = m.markers[1];
  ASSERT_EQ(dots.points.size(), 3u);
  EXPECT_GT(dots.colors[0].g, dots.colors[0].r);    // visited: green
  EXPECT_EQ(dots.colors[1].r, dots.colors[1].g);    // ahead: grey
  EXPECT_GT(dots.colors[2].r, dots.colors[2].g);    // skipped: orange
  EXPECT_EQ(m.markers[2].points.size(), 3u * 16u);  // 4 rays and 4 edges, 2 ends, per frustum
  EXPECT_EQ(m.markers[3].points.size(), 2u);
  EXPECT_EQ(m.markers[3].header.frame_id, "map");
}

}  // namespace
}  // namespace asip::ros1
