// The `defects` key of a scene: cracks as polylines on a target face with a width, read,
// validated (one-line errors naming the JSON path) and written back.
#include <gtest/gtest.h>

#include "formats/json_util.h"
#include "formats/scene_json.h"
#include "testing/errors.h"
#include "world/defects.h"
#include "world/solids.h"

namespace asip {
namespace {

// A 10 x 8 room; the crack lies on the boundary face y = 0 (the points 5 mm off it).
std::string SceneWith(const std::string& defects) {
  return R"({"format": "asip-scene/1", "wall_height": 3.0,
  "boundary": [[0,0],[10,0],[10,8],[0,8]], "start": [1, 1, 1])" +
         (defects.empty() ? std::string() : ", \"defects\": " + defects) + "}";
}

std::string ErrorOf(const std::string& defects) {
  return test::OneLineErrorText<InputError>(
      [&] { SceneFromJsonText(SceneWith(defects), "s.json"); });
}

TEST(SceneDefects, ReadsCracksAndDerivesTheirFace) {
  const Scene s = SceneFromJsonText(
      SceneWith(R"([{"points": [[2,0.005,1],[2.5,0,1.2],[2.6,0,1.5]], "width_mm": 0.8}])"),
      "s.json");
  ASSERT_EQ(s.defects.size(), 1u);
  EXPECT_EQ(s.defects[0].points.size(), 3u);
  EXPECT_DOUBLE_EQ(s.defects[0].width_mm, 0.8);
  const std::vector<Face> faces = TargetFaces(Solids(s));
  double d = 0;
  const int f = CrackFace(faces, s.wall_height, s.defects[0], &d);
  // The boundary's first edge (0,0)-(10,0) is face 0.
  EXPECT_EQ(f, 0);
  EXPECT_NEAR(d, 0.005, 1e-12);
  // Length: 0.5 m and 0.1 in x, 0.2 and 0.3 in z (plus the 5 mm offset of the first point).
  EXPECT_NEAR(CrackLength(s.defects[0]),
              std::sqrt(0.25 + 0.005 * 0.005 + 0.04) + std::sqrt(0.01 + 0.09), 1e-12);
}

TEST(SceneDefects, RoundTripsAndIsLeftOutWhenEmpty) {
  const Scene s = SceneFromJsonText(
      SceneWith(R"([{"points": [[2,0,1],[2.5,0,1.25]], "width_mm": 1.5}])"), "s.json");
  const Scene t = SceneFromJsonText(SceneToJsonText(s), "t.json");
  ASSERT_EQ(t.defects.size(), 1u);
  EXPECT_EQ(t.defects[0].points[1], Vec3(2.5, 0, 1.25));
  EXPECT_DOUBLE_EQ(t.defects[0].width_mm, 1.5);
  const Scene none = SceneFromJsonText(SceneWith(""), "s.json");
  EXPECT_EQ(SceneToJsonText(none).find("defects"), std::string::npos);
}

TEST(SceneDefects, RefusesACrackOffItsWall) {
  EXPECT_EQ(ErrorOf(R"([{"points": [[2,0,1],[2.5,0.05,1]], "width_mm": 1}])"),
            "s.json: defects[0].points[1]: 0.050 m from target face 0, the nearest to the whole "
            "crack (every point lies within 0.01 m of one face)");
  // Each point on a face, but not the same one: (9.9, 0) is on face 0 (y = 0), (10, 4) on
  // face 1 (x = 10), which is the nearer to the whole crack.
  EXPECT_EQ(ErrorOf(R"([{"points": [[9.9,0,1],[10,4,1]], "width_mm": 1}])"),
            "s.json: defects[0].points[0]: 0.100 m from target face 1, the nearest to the whole "
            "crack (every point lies within 0.01 m of one face)");
  EXPECT_EQ(ErrorOf(R"([{"points": [[2,0,3.5],[2.5,0,2]], "width_mm": 1}])"),
            "s.json: defects[0].points[0]: 0.500 m from target face 0, the nearest to the whole "
            "crack (every point lies within 0.01 m of one face)");
}

TEST(SceneDefects, RefusesBadWidthsPointsAndTypes) {
  EXPECT_EQ(ErrorOf(R"([{"points": [[2,0,1],[2.5,0,1]], "width_mm": 0}])"),
            "s.json: defects[0].width_mm: 0 mm is not in (0, 100]");
  EXPECT_EQ(ErrorOf(R"([{"points": [[2,0,1],[2.5,0,1]], "width_mm": 150}])"),
            "s.json: defects[0].width_mm: 150 mm is not in (0, 100]");
  EXPECT_EQ(ErrorOf(R"([{"points": [[2,0,1]], "width_mm": 1}])"),
            "s.json: defects[0].points: a crack needs at least 2 points, got 1");
  EXPECT_EQ(ErrorOf(R"([{"points": [[2,0,1],[2.5,0,1]]}])"),
            "s.json: defects[0].width_mm: missing required key");
  EXPECT_EQ(ErrorOf(R"({"points": []})"), "s.json: defects: expected an array, got an object");
  EXPECT_EQ(ErrorOf(R"([{"points": [[2,0],[2.5,0,1]], "width_mm": 1}])"),
            "s.json: defects[0].points[0]: expected [x, y, z]");
}

}  // namespace
}  // namespace asip
