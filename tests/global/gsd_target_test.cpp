// Planning to a ground sampling distance: the geometry by hand (reach, standoff, footprint,
// spacing, half-width), the refused target, the GSD-limited visibility against the formula on
// a brute-force grid of wall points, every method planning a room to the target with the
// record in its metrics, pitched edge rows, and the shortfall kinds on hand-made rooms (a wall
// too high for the flight heights, a slot too narrow for the UAV).
#include "global/gsd_target.h"

#include <gtest/gtest.h>

#include <cmath>

#include "testing/errors.h"
#include "testing/scenes.h"

namespace asip {
namespace {

// 90 x 90 degrees over 1000 x 1000 px: k = 2 / 1000 m per px per m.
CameraModel SquareCamera() {
  CameraModel c;
  c.hfov_deg = 90.0;
  c.vfov_deg = 90.0;
  c.image_width_px = 1000;
  c.image_height_px = 1000;
  return c;
}

TEST(GsdTarget, GeometryByHand) {
  // G = 2 mm/px: L = 2 / (1000 * 0.002) = 1 m, s_G = 1 / 3 m, footprint 2/3 m square.
  const GsdGeometry g = GsdGeometryOf(SquareCamera(), {2.0, 0.25});
  EXPECT_NEAR(g.reach_m, 1.0, 1e-12);
  EXPECT_NEAR(g.standoff_m, 1.0 / 3.0, 1e-12);
  EXPECT_NEAR(g.footprint_w_m, 2.0 / 3.0, 1e-12);
  EXPECT_NEAR(g.footprint_h_m, 2.0 / 3.0, 1e-12);
  EXPECT_NEAR(g.spacing_m, 0.5, 1e-12);
  EXPECT_NEAR(g.row_spacing_m, 0.5, 1e-12);
  // The corner of the footprint is exactly at G: 1000 k (s^2 + 2 s^2) / s = 1000 k 3 s.
  EXPECT_NEAR(1000 * 0.002 * 3 * g.standoff_m, 2.0, 1e-12);
  // Half-width at G: sqrt(s (L - s) - w^2) = sqrt(0.25 - 0.09) at s = 0.5, w = 0.3.
  EXPECT_NEAR(GsdHalfWidth(g, 0.5, 0.3), 0.4, 1e-12);
  EXPECT_DOUBLE_EQ(GsdHalfWidth(g, 0.5, 0.6), 0.0);
  // A coarse target stands off at most the camera's range.
  EXPECT_DOUBLE_EQ(GsdGeometryOf(SquareCamera(), {100.0, 0.2}).standoff_m, 4.0);
  EXPECT_EQ(test::OneLineErrorText<std::invalid_argument>([] {
              GsdGeometryOf(SquareCamera(), {0.5, 0.2});
            }),
            "0.5 mm/px needs a standoff of 0.083 m, nearer than the camera's range_min_m = 0.3 m");
}

TEST(GsdTarget, LimitedVisibilityKeepsTheCellsOfTheFormula) {
  // A camera 1 m in front of the x = 0 wall of a 6 x 4 room: a cell is kept at G = 2.5 mm/px
  // exactly when 1000 k (s^2 + u^2 + w^2) / s <= G (brute force over every seen cell).
  const Scene room = test::RectRoom(6, 4, 3.0);
  CommonPlanOptions any;
  any.camera = SquareCamera();
  CommonPlanOptions fine = any;
  fine.gsd.gsd_mm = 2.5;
  const PlanningContext all(room, any), at(room, fine);
  const CameraPose pose{Vec3(1.0, 2.0, 1.5), kPi, 0.0};
  std::vector<uint32_t> seen, kept;
  all.visibility().SeenCells(pose, &seen);
  at.visibility().SeenCells(pose, &kept);
  size_t expected = 0;
  for (uint32_t c : seen) {
    const Vec3 q = all.surface().CellCentre(c);
    if (std::abs(q.x()) > 1e-9) continue;  // other faces: too far for 2.5 mm/px anyway
    const double gsd = 1000 * 0.002 * (q - pose.p).squaredNorm() / 1.0;
    if (gsd <= 2.5) ++expected;
  }
  EXPECT_GT(expected, 10u);
  EXPECT_LT(expected, seen.size());
  EXPECT_EQ(kept.size(), expected);
}

TEST(GsdTarget, EveryMethodPlansARoomToTheTarget) {
  const Scene room = test::WithStart(test::RectRoom(6, 4, 3.0), Vec3(3, 2, 1));
  GlobalPlanOptions o;
  o.common.gsd = {3.0, 0.3};
  for (const std::string& method : PlannerMethods()) {
    const Plan plan = PlanScene(room, method, o);
    ASSERT_TRUE(plan.metrics.contains("gsd")) << method;
    const auto& g = plan.metrics["gsd"];
    EXPECT_EQ(g["target_mm"], 3.0);
    EXPECT_EQ(plan.settings["gsd"]["overlap"], 0.3);
    EXPECT_DOUBLE_EQ(g["coverage"].get<double>(), plan.metrics["coverage"].get<double>());
    // Nothing is out of reach in a plain 3 m room: what is left unseen is missed.
    EXPECT_EQ(g["unseen_share"]["too_high"], 0.0) << method;
    EXPECT_EQ(g["unseen_share"]["no_room"], 0.0) << method;
    EXPECT_GT(plan.metrics["coverage"].get<double>(), method == "asip" ? 0.99 : 0.8) << method;
  }
  // At 1.5 mm/px a level view at the highest (lowest) flight height does not reach the top
  // (bottom) cells: the asip pattern stands at s_G and pitches its edge rows to those bands.
  o.common.gsd = {1.5, 0.3};
  const Plan plan = PlanScene(room, "asip", o);
  EXPECT_GT(plan.metrics["coverage"].get<double>(), 0.97);  // the rest: inside corners
  const GsdGeometry g = GsdGeometryOf(o.common.camera, o.common.gsd);
  EXPECT_DOUBLE_EQ(plan.settings["asip"]["viewpoints"]["standoff_m"].get<double>(), g.standoff_m);
  int up = 0, down = 0;
  for (const Viewpoint& v : plan.viewpoints) {
    up += v.pitch > 0.05 ? 1 : 0;
    down += v.pitch < -0.05 ? 1 : 0;
  }
  EXPECT_GT(up, 0);
  EXPECT_GT(down, 0);
  // Without a target the plan records no GSD.
  EXPECT_FALSE(PlanScene(room, "asip", {}).metrics.contains("gsd"));
  EXPECT_FALSE(PlanScene(room, "asip", {}).settings.contains("gsd"));
}

TEST(GsdTarget, ShortfallNamesWallsTooHighAndSlotsTooNarrow) {
  // 6 m walls with the highest flight height at 4 m: cells above 4 + L / 2 are out of reach.
  Scene tall = test::WithStart(test::RectRoom(6, 4, 6.0), Vec3(3, 2, 1));
  GlobalPlanOptions o;
  o.common.camera = SquareCamera();
  o.common.gsd = {2.0, 0.2};  // L = 1 m
  o.asip.viewpoints.ceiling_margin_m = 2.0;
  const auto g = PlanScene(tall, "asip", o).metrics["gsd"];
  // Rows of 0.1 m cells centred at 0.05 .. 5.95; the 15 above 4.5 m are too high.
  EXPECT_NEAR(g["unseen_share"]["too_high"].get<double>(), 15.0 / 60.0, 1e-9);
  int too_high_faces = 0;
  for (const auto& f : g["faces"]) {
    if (f["kind"] == "too_high") {
      ++too_high_faces;
      EXPECT_EQ(f["reason"],
                "cells above z = 4.50 m: more than L / 2 = 0.50 m above the highest flight "
                "height 4.00 m (wall height - ceiling_margin_m), coarser than 2 mm/px from any "
                "standoff");
    }
  }
  EXPECT_EQ(too_high_faces, 4);
  // A wall 0.5 m in front of the y = 0 boundary: the slot behind it has no room for the UAV
  // (0.3 m radius + 0.1 m margin on both sides).
  Scene slot = test::WithStart(test::RectRoom(8, 6, 3.0), Vec3(4, 4, 1));
  slot.walls.push_back(test::OpenWall({{2, 0.5}, {6, 0.5}}));
  const auto s = PlanScene(slot, "asip", o).metrics["gsd"];
  EXPECT_GT(s["unseen_share"]["no_room"].get<double>(), 0.0);
  bool listed = false;
  for (const auto& f : s["faces"]) {
    if (f["kind"] != "no_room") continue;
    listed = true;
    EXPECT_EQ(f["reason"],
              "no room for the UAV within L cos(angle) of the face (L = 1.00 m, the distance at "
              "which one pixel spans 2 mm head-on): it needs 0.40 m of clearance");
  }
  EXPECT_TRUE(listed);
}

}  // namespace
}  // namespace asip
