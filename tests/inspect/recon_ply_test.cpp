// The reconstruction's PLY files: header, counts and values survive a round trip, and a file of
// another layout or a short one is refused with its one-line error.
#include "inspect/recon_ply.h"

#include <gtest/gtest.h>

#include "common/error.h"
#include "testing/errors.h"
#include "testing/files.h"

namespace asip {
namespace {

// Two triangles over four coloured vertices with normals.
ColouredGeometry Quad() {
  ColouredGeometry g;
  g.points = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 0, 1), Vec3(0, 0, 1.5)};
  g.normals.assign(4, Vec3(0, 1, 0));
  g.rgb = {{180, 180, 180}, {220, 30, 30}, {180, 180, 180}, {1, 2, 3}};
  g.triangles = {{0, 1, 2}, {0, 2, 3}};
  return g;
}

TEST(Ply, HeaderAndCounts) {
  const std::string bytes = PlyBytes(Quad(), "a quad");
  const std::string header =
      "ply\nformat binary_little_endian 1.0\ncomment a quad\nelement vertex 4\n"
      "property float x\nproperty float y\nproperty float z\nproperty float nx\n"
      "property float ny\nproperty float nz\nproperty uchar red\nproperty uchar green\n"
      "property uchar blue\nelement face 2\nproperty list uchar int vertex_indices\nend_header\n";
  ASSERT_EQ(bytes.substr(0, header.size()), header);
  // 4 vertices of 6 floats and 3 bytes, 2 faces of a byte and 3 ints.
  EXPECT_EQ(bytes.size(), header.size() + 4 * (24 + 3) + 2 * 13);
}

TEST(Ply, RoundTrip) {
  const ColouredGeometry g = Quad();
  const ColouredGeometry back = ParsePly(PlyBytes(g), "quad.ply");
  EXPECT_EQ(back.points, g.points);  // these coordinates are exact in float
  EXPECT_EQ(back.normals, g.normals);
  EXPECT_EQ(back.rgb, g.rgb);
  EXPECT_EQ(back.triangles, g.triangles);
  // A cloud: no normals, no colours, no faces.
  ColouredGeometry c;
  c.points = {Vec3(0.25, -2, 3)};
  const std::string bytes = PlyBytes(c);
  EXPECT_EQ(bytes.find("element face"), std::string::npos);
  EXPECT_EQ(bytes.find("property float nx"), std::string::npos);
  const ColouredGeometry cb = ParsePly(bytes, "c.ply");
  EXPECT_EQ(cb.points, c.points);
  EXPECT_TRUE(cb.normals.empty());
  EXPECT_TRUE(cb.rgb.empty());
}

TEST(Ply, WrittenFilesReadBack) {
  Reconstruction r;
  r.mesh = Quad();
  r.mesh.normals.clear();
  r.cloud.points = {Vec3(1, 2, 3), Vec3(4, 5, 6)};
  r.cloud.rgb = {{180, 180, 180}, {220, 30, 30}};
  const test::TempDir dir("recon_ply");
  WriteReconstructionPly(r, dir.path().string());
  const ColouredGeometry cloud = ParsePly(test::Slurp(dir.File("cloud.ply")), "cloud.ply");
  const ColouredGeometry mesh = ParsePly(test::Slurp(dir.File("mesh.ply")), "mesh.ply");
  EXPECT_EQ(cloud.points.size(), 2u);
  EXPECT_EQ(cloud.rgb[1], (std::array<uint8_t, 3>{220, 30, 30}));
  EXPECT_EQ(mesh.points.size(), 4u);
  EXPECT_EQ(mesh.triangles.size(), 2u);
}

TEST(Ply, Errors) {
  const std::string bytes = PlyBytes(Quad());
  auto error = [](const std::string& b) {
    return test::OneLineErrorText<InputError>([&] { ParsePly(b, "m.ply"); });
  };
  EXPECT_EQ(error("solid x\n"), "m.ply: not a PLY file (no 'ply' ... 'end_header')");
  EXPECT_EQ(error(bytes.substr(0, bytes.size() - 1)), "m.ply: the data ends at byte " +
                                                          std::to_string(bytes.size() - 1) +
                                                          ", before the counts of the header");
  EXPECT_EQ(error(bytes + "x"), "m.ply: 1 bytes after the data the header counts");
  std::string ascii = bytes;
  ascii.replace(ascii.find("binary_little_endian"), 20, "ascii");
  EXPECT_EQ(error(ascii), "m.ply: 'format ascii 1.0': only binary_little_endian 1.0 is read");
  // The last face's last index (the file's last 4 bytes) set to 9 of 4 vertices.
  std::string bad = bytes;
  bad[bad.size() - 4] = 9;
  EXPECT_EQ(error(bad), "m.ply: face 1: vertex 9 is outside [0, 4)");
}

}  // namespace
}  // namespace asip
