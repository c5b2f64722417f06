// Coverage rectangles of the 3D viewer: hand-made seen patterns merge into the expected few
// rectangles, every rectangle faces its target face's normal, and on a planned scene the
// rectangles cover the target area exactly with the seen area where the evaluator says.
#include "render/viewer_mesh.h"

#include <gtest/gtest.h>

#include <limits>
#include <map>

#include "render/figure_layout.h"
#include "testing/scenes.h"

namespace asip {
namespace {

// A 2 m x 2 m room, 1 m high, cut into 0.5 m cells: 4 faces x 4 columns x 2 rows.
CoverageMap SmallRoom() {
  CoverageMap m;
  m.surface = BuildTargetSurface(test::RectRoom(2, 2, 1.0), 0.5);
  m.seen.assign(m.surface.cell_count(), 0);
  return m;
}

double Width(const WallQuad& q) { return (q.b - q.a).norm(); }
double Area(const WallQuad& q) { return Width(q) * (q.z1 - q.z0); }

// The face a quad lies on, by its midpoint's distance to each face's line.
int FaceOf(const TargetSurface& ts, const WallQuad& q, double offset) {
  const Vec2 mid = 0.5 * (q.a + q.b);
  for (size_t f = 0; f < ts.faces.size(); ++f) {
    const Face& face = ts.faces[f];
    const Vec2 d = (face.b - face.a).normalized();
    const Vec2 rel = mid - face.a;
    const double along = rel.dot(d), off = rel.dot(face.normal);
    if (std::abs(off - offset) < 1e-9 && along > 0 && along < (face.b - face.a).norm()) {
      return static_cast<int>(f);
    }
  }
  return -1;
}

TEST(ViewerMesh, RoomHasFourFacesOfFourColumnsAndTwoRows) {
  const CoverageMap m = SmallRoom();
  ASSERT_EQ(m.surface.faces.size(), 4u);
  ASSERT_EQ(m.surface.columns.size(), 16u);
  ASSERT_EQ(m.surface.rows(), 2);
}

TEST(ViewerMesh, UnseenRoomIsOneRectanglePerFace) {
  const CoverageMap m = SmallRoom();
  const auto cells = CellQuads(m);
  ASSERT_EQ(cells.size(), 4u);
  for (const WallQuad& q : cells) {
    EXPECT_EQ(q.state, QuadState::kUnseen);
    EXPECT_NEAR(Width(q), 2.0, 1e-9);
    EXPECT_DOUBLE_EQ(q.z0, 0.0);
    EXPECT_DOUBLE_EQ(q.z1, 1.0);
  }
  EXPECT_EQ(ColumnQuads(m).size(), 4u);
  WallQuadOptions o;
  o.targets_only = true;
  for (const WallQuad& q : CellQuads(m, o)) EXPECT_EQ(q.state, QuadState::kTarget);
}

TEST(ViewerMesh, RunsMergeAcrossTouchingColumnsOnly) {
  CoverageMap m = SmallRoom();
  const int rows = m.surface.rows();
  // Face 0 (y = 0): the lower cell of its first two columns seen.
  ASSERT_EQ(m.surface.columns[0].face, 0);
  ASSERT_EQ(m.surface.columns[1].face, 0);
  m.seen[0 * rows + 0] = 1;
  m.seen[1 * rows + 0] = 1;
  const double offset = 0.02;
  const auto cells = CellQuads(m, {offset, false});
  // Face 0: seen 1 m x 0.5 m, unseen above it, unseen 1 m x 1 m beside; 1 per other face.
  ASSERT_EQ(cells.size(), 6u);
  std::map<int, int> per_face;
  double seen_area = 0.0, area = 0.0;
  for (const WallQuad& q : cells) {
    const int f = FaceOf(m.surface, q, offset);
    ASSERT_GE(f, 0) << q.a.transpose() << " -> " << q.b.transpose();
    ++per_face[f];
    area += Area(q);
    if (q.state == QuadState::kSeen) {
      seen_area += Area(q);
      EXPECT_NEAR(Width(q), 1.0, 1e-9);
      EXPECT_DOUBLE_EQ(q.z0, 0.0);
      EXPECT_DOUBLE_EQ(q.z1, 0.5);
      EXPECT_EQ(f, 0);
    }
  }
  EXPECT_EQ(per_face[0], 3);
  EXPECT_NEAR(seen_area, 0.5, 1e-9);
  EXPECT_NEAR(area, m.surface.TotalArea(), 1e-9);
  // Per column: face 0 is half seen in its first metre (over half: 0.5), unseen after it.
  const auto columns = ColumnQuads(m, {offset, false});
  ASSERT_EQ(columns.size(), 5u);
  int over_half = 0;
  for (const WallQuad& q : columns) {
    if (q.state == QuadState::kOverHalf) {
      ++over_half;
      EXPECT_NEAR(Width(q), 1.0, 1e-9);
      EXPECT_DOUBLE_EQ(q.z1 - q.z0, 1.0);
    } else {
      EXPECT_EQ(q.state, QuadState::kUnseen);
    }
  }
  EXPECT_EQ(over_half, 1);
}

TEST(ViewerMesh, GsdRectanglesRunByBand) {
  CoverageMap m = SmallRoom();
  const int rows = m.surface.rows();
  m.gsd_mm.assign(m.surface.cell_count(), std::numeric_limits<float>::infinity());
  // Face 0: both cells of its first two columns at 1 mm/px, the lower of the third at 4.
  for (int k : {0, 1}) m.gsd_mm[k * rows] = m.gsd_mm[k * rows + 1] = 1.0f;
  m.gsd_mm[2 * rows] = 4.0f;
  const auto quads = GsdQuads(m, 1.5, {0.02, false});
  // Face 0: 1 m x 1 m within, 0.5 x 0.5 coarse, 0.5 x 0.5 unseen above it, 0.5 x 1 unseen
  // beside; one unseen rectangle per other face.
  ASSERT_EQ(quads.size(), 7u);
  std::map<int, double> area_of_band;
  for (const WallQuad& q : quads) {
    area_of_band[q.band] += Area(q);
    EXPECT_EQ(q.state,
              q.band == static_cast<int>(GsdBand::kUnseen) ? QuadState::kUnseen : QuadState::kSeen);
  }
  EXPECT_NEAR(area_of_band[static_cast<int>(GsdBand::kWithin)], 1.0, 1e-9);
  EXPECT_NEAR(area_of_band[static_cast<int>(GsdBand::kTooCoarse)], 0.25, 1e-9);
  EXPECT_NEAR(area_of_band[static_cast<int>(GsdBand::kUnseen)], m.surface.TotalArea() - 1.25, 1e-9);
  // The top view's column band: the 90th percentile of two cells is the larger one.
  EXPECT_EQ(ColumnGsdBand(m.gsd_mm, 0, rows, 1.5), GsdBand::kWithin);
  EXPECT_EQ(ColumnGsdBand(m.gsd_mm, 2, rows, 1.5), GsdBand::kUnseen);
  m.gsd_mm[2 * rows + 1] = 0.5f;
  EXPECT_EQ(ColumnGsdBand(m.gsd_mm, 2, rows, 1.5), GsdBand::kTooCoarse);
  EXPECT_EQ(GsdBandLabels(1.5)[0], "GSD <= 0.75 mm/px");
  EXPECT_EQ(GsdBandLabels(1.5)[4], "over 3 mm/px");
}

TEST(ViewerMesh, RectanglesFaceTheirNormalAndStandOffIt) {
  CoverageMap m = SmallRoom();
  for (size_t i = 0; i < m.seen.size(); i += 3) m.seen[i] = 1;
  for (const auto& quads : {CellQuads(m, {0.05, false}), ColumnQuads(m, {0.05, false})}) {
    for (const WallQuad& q : quads) {
      const int f = FaceOf(m.surface, q, 0.05);
      ASSERT_GE(f, 0);
      const Vec2 right = -Perp(q.b - q.a);  // (b - a) turned by -90 degrees
      EXPECT_GT(right.dot(m.surface.faces[f].normal), 0.0);
    }
  }
}

TEST(ViewerMesh, ShareStatesFollowTheFigureRamp) {
  EXPECT_EQ(StateOfShare(0.0), QuadState::kUnseen);
  EXPECT_EQ(StateOfShare(0.2), QuadState::kUnderHalf);
  EXPECT_EQ(StateOfShare(0.5), QuadState::kOverHalf);
  EXPECT_EQ(StateOfShare(0.99), QuadState::kOverHalf);
  EXPECT_EQ(StateOfShare(1.0), QuadState::kSeen);
}

TEST(ViewerMesh, PlannedSceneRectanglesCoverTargetsWithTheEvaluatorsSeenArea) {
  Scene s = test::BlockRoom();
  s.walls.push_back(test::OpenWall({{1, 3}, {2.5, 3}}));
  Plan plan;
  plan.viewpoints = {{0, -1, -1, {1.5, 1.0, 1.0}, 0.3, 0.0},
                     {1, -1, -1, {5.0, 3.0, 1.0}, 2.5, 0.0}};
  EvalOptions eval;
  CoverageMap map;
  const PlanMetrics pm = EvaluatePlan(s, plan, eval, &map);
  ASSERT_GT(pm.coverage, 0.05);
  ASSERT_LT(pm.coverage, 0.95);
  const auto cells = CellQuads(map, {0.0, false});
  double area = 0.0, seen = 0.0;
  for (const WallQuad& q : cells) {
    area += Area(q);
    if (q.state == QuadState::kSeen) seen += Area(q);
  }
  EXPECT_NEAR(area, map.target_area_m2, 1e-6);
  EXPECT_NEAR(seen, map.seen_area_m2, 1e-6);
  // Merging pays: far fewer rectangles than cells.
  EXPECT_LT(cells.size() * 20, map.surface.cell_count());
}

}  // namespace
}  // namespace asip
