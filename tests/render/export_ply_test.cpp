// The coverage mesh (PLY): header, element counts and the colour of covered cells.
#include "render/export_ply.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>

#include "testing/scenes.h"

namespace asip {
namespace {

TEST(ExportPly, HeaderAndElementCounts) {
  const Scene s = test::RectRoom(4, 4, 2.0);
  const Plan plan = [] {
    Plan p;
    p.viewpoints = {{0, -1, -1, {2, 2, 1}, 0.0, 0.0}, {1, -1, -1, {2, 2, 1}, kPi, 0.0}};
    return p;
  }();
  const std::string ply = ExportPly(s, plan, {});
  // 4 faces of 4 m, 40 columns each, 20 rows of 0.1 m: 3200 cells.
  const size_t cells = 3200;
  std::istringstream in(ply);
  std::string line;
  std::vector<std::string> header;
  while (std::getline(in, line) && line != "end_header") header.push_back(line);
  ASSERT_GE(header.size(), 3u);
  EXPECT_EQ(header[0], "ply");
  EXPECT_EQ(header[1], "format ascii 1.0");
  const auto has = [&](const std::string& h) {
    return std::find(header.begin(), header.end(), h) != header.end();
  };
  EXPECT_TRUE(has(fmt::format("element vertex {}", 4 * cells + 2)));
  EXPECT_TRUE(has(fmt::format("element face {}", 2 * cells)));
  EXPECT_TRUE(has("element edge 1"));
  EXPECT_TRUE(has("property list uchar int vertex_indices"));
  size_t vertices = 0, faces = 0, edges = 0, green = 0;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    std::vector<std::string> tok;
    for (std::string t; ls >> t;) tok.push_back(t);
    if (vertices < 4 * cells + 2) {
      ASSERT_EQ(tok.size(), 6u) << line;
      green += tok[3] == "26" ? 1 : 0;
      ++vertices;
    } else if (faces < 2 * cells) {
      ASSERT_EQ(tok.size(), 4u) << line;
      EXPECT_EQ(tok[0], "3");
      ++faces;
    } else {
      ASSERT_EQ(tok.size(), 5u) << line;
      ++edges;
    }
  }
  EXPECT_EQ(edges, 1u);
  // Two opposite viewpoints see part of two walls: some cells green, not all.
  EXPECT_GT(green, 0u);
  EXPECT_LT(green, 4 * cells);
}

}  // namespace
}  // namespace asip
