// Viewpoints per segment: hand-computed column and row counts, facing yaw, and the standoff
// reduced or viewpoints dropped where the nominal standoff has no room.
#include "global/viewpoints.h"

#include <gtest/gtest.h>

#include "testing/scenes.h"
#include "world/uav.h"

namespace asip {
namespace {

TEST(Viewpoints, HandComputedPatternOnAStraightWall) {
  const Scene s = test::RectRoom(10, 8);
  const TargetSurface ts = BuildTargetSurface(s, 0.1);
  const auto segs = SegmentSurface(ts);
  const Solids solids(s);
  ViewpointOptions o;
  o.standoff_m = 2.0;  // overlap 0.2 along, 0.02 up
  const ViewpointSet set = GenerateViewpoints(segs, ClearanceCheck(solids, UavLimits{}.radius_m, o),
                                              3.0, CameraModel{}, o);
  // Along: 2 * 2 * tan(43.5 deg) * 0.8 = 3.04 m; the 10 m wall needs 4 columns (8 m: 3).
  // Up: 2 * 2 * tan(29 deg) * 0.98 = 2.17 m for the cell centres from 0.05 to 2.95 m (2.9 m):
  // 2 rows, at the centres of its halves, z = 0.775 and 2.225.
  int bottom = 0;
  for (const auto& v : set.viewpoints) {
    const auto& seg = segs[v.segment];
    if (seg.normal.y() > 0.5) {  // the wall at y = 0, facing +y
      ++bottom;
      EXPECT_NEAR(v.p.y(), 2.0, 1e-9);
      EXPECT_NEAR(v.yaw, -kPi / 2, 1e-9);
      EXPECT_TRUE(std::abs(v.p.z() - 0.775) < 1e-9 || std::abs(v.p.z() - 2.225) < 1e-9) << v.p.z();
    }
  }
  EXPECT_EQ(bottom, 4 * 2);
  EXPECT_EQ(set.viewpoints.size(), 2u * (4 + 4 + 3 + 3));
  EXPECT_EQ(set.dropped, 0);
}

TEST(Viewpoints, OneRowCoversTheWallFromTheDefaultStandoff) {
  const Scene s = test::RectRoom(10, 8);
  const auto segs = SegmentSurface(BuildTargetSurface(s, 0.1));
  const Solids solids(s);
  const ViewpointOptions o;  // 2.7 m: 2 * 2.7 * tan(29 deg) * 0.98 = 2.93 m >= 2.9 m
  const ViewpointSet set = GenerateViewpoints(segs, ClearanceCheck(solids, UavLimits{}.radius_m, o),
                                              3.0, CameraModel{}, o);
  // Along: 2 * 2.7 * tan(43.5 deg) * 0.8 = 4.10 m: 3 columns on 10 m, 2 on 8 m.
  EXPECT_EQ(set.viewpoints.size(), 3u + 3u + 2u + 2u);
  for (const auto& v : set.viewpoints) EXPECT_NEAR(v.p.z(), 1.5, 1e-9);
}

TEST(Viewpoints, NarrowPassageReducesTheStandoff) {
  // A wall 1.5 m in front of the bottom boundary: no room at 2 m, room at 1.1 m or less.
  Scene s = test::RectRoom(10, 8);
  s.walls.push_back(test::OpenWall({{0.5, 1.6}, {9.5, 1.6}}));
  const TargetSurface ts = BuildTargetSurface(s, 0.1);
  const auto segs = SegmentSurface(ts);
  const Solids solids(s);
  ViewpointOptions o;
  const ViewpointSet set = GenerateViewpoints(segs, ClearanceCheck(solids, UavLimits{}.radius_m, o),
                                              3.0, CameraModel{}, o);
  EXPECT_GT(set.moved, 0);
  for (const auto& v : set.viewpoints) {
    EXPECT_GE(solids.Clearance(Xy(v.p)), UavLimits{}.radius_m + o.margin_m - 1e-9);
  }
}

}  // namespace
}  // namespace asip
