// The cracks of `asip generate --defects K`: K cracks on target faces within the ranges of
// DefectOptions, valid scenes, and the walls and boxes unchanged by them.
#include <gtest/gtest.h>

#include "testing/errors.h"
#include "testing/scenes.h"
#include "world/defects.h"
#include "world/generator.h"
#include "world/solids.h"

namespace asip {
namespace {

TEST(GeneratorDefects, PlacesValidCracksWithinTheRanges) {
  for (uint64_t seed = 1; seed <= 3; ++seed) {
    GeneratorOptions g;
    g.config = 5;
    g.seed = seed;
    g.obstacles = 3;
    g.defects = 12;
    const Scene s = GenerateScene(g);
    ASSERT_EQ(s.defects.size(), 12u);
    EXPECT_NO_THROW(ValidateScene(s));
    const std::vector<Face> faces = TargetFaces(Solids(s));
    for (const Crack& c : s.defects) {
      EXPECT_GE(c.width_mm, 0.3);
      EXPECT_LE(c.width_mm, 3.0);
      // A random walk ends early at a face's edge; it never runs longer than asked (plus the
      // 1 mm rounding of each point).
      EXPECT_LE(CrackLength(c), 1.5 + 1e-3 * c.points.size());
      double d = 0;
      CrackFace(faces, s.wall_height, c, &d);
      EXPECT_LE(d, 1e-3);  // on the face up to the rounding
      for (const Vec3& p : c.points) {
        EXPECT_GE(p.z(), 0.1 - 1e-3);
        EXPECT_LE(p.z(), s.wall_height - 0.1 + 1e-3);
      }
    }
  }
}

TEST(GeneratorDefects, LeaveWallsAndBoxesAsTheyWere) {
  GeneratorOptions g;
  g.config = 3;
  g.seed = 7;
  g.obstacles = 4;
  const Scene plain = GenerateScene(g);
  g.defects = 5;
  const Scene cracked = GenerateScene(g);
  ASSERT_EQ(plain.walls.size(), cracked.walls.size());
  for (size_t i = 0; i < plain.walls.size(); ++i) {
    EXPECT_EQ(plain.walls[i].points, cracked.walls[i].points);
  }
  ASSERT_EQ(plain.obstacles.size(), cracked.obstacles.size());
  for (size_t i = 0; i < plain.obstacles.size(); ++i) {
    EXPECT_EQ(plain.obstacles[i].min, cracked.obstacles[i].min);
  }
  EXPECT_TRUE(plain.defects.empty());
  // Same options, same cracks.
  const Scene again = GenerateScene(g);
  ASSERT_EQ(again.defects.size(), cracked.defects.size());
  for (size_t i = 0; i < again.defects.size(); ++i) {
    EXPECT_EQ(again.defects[i].points, cracked.defects[i].points);
  }
}

TEST(GeneratorDefects, SomeCracksBranchOffTheirPredecessor) {
  GeneratorOptions g;
  g.defects = 40;
  const Scene s = GenerateScene(g);
  int branches = 0;
  for (size_t i = 1; i < s.defects.size(); ++i) {
    // A branch starts on a vertex of the crack before it.
    for (const Vec3& p : s.defects[i - 1].points) {
      branches += (p - s.defects[i].points.front()).norm() < 1e-9;
    }
  }
  EXPECT_GT(branches, 3);
  EXPECT_LT(branches, 25);
}

TEST(GeneratorDefects, RefusesACountOutOfRange) {
  GeneratorOptions g;
  g.defects = 1001;
  EXPECT_EQ(test::ErrorText<std::invalid_argument>([&] { GenerateScene(g); }),
            "defects: 1001 is not in 0..1000");
}

}  // namespace
}  // namespace asip
