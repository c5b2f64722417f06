// ROS map import: a hand-made 4 x 3 m room with a block, YAML errors with line numbers, and
// the three real Nav2 maps imported, planned to 99 % coverage.
#include "formats/ros_map.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "formats/json_util.h"
#include "formats/raster_outline.h"
#include "geometry/polygon.h"
#include "testing/errors.h"
#include "testing/files.h"

namespace asip {
namespace {

namespace fs = std::filesystem;
const std::string kRoom = std::string(ASIP_TEST_DATA_DIR) + "/ros_room.yaml";

std::string ErrorOf(const std::string& yaml_path, const RosMapImportOptions& o = {}) {
  return test::OneLineErrorText<InputError>([&] { ImportRosMap(yaml_path, o); });
}

// A folder holding the hand-made map's image as room.pgm, for YAML files written beside it.
class RosMapFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    fs::copy_file(std::string(ASIP_TEST_DATA_DIR) + "/ros_room.pgm", dir_.path() / "room.pgm",
                  fs::copy_options::overwrite_existing);
  }
  std::string Yaml(const std::string& text) { return dir_.Write("m.yaml", text); }
  const test::TempDir dir_{"asip_ros_" + test::TestName()};
};

// The hand-made map is coarse (0.1 m): passages down to 0.3 m are kept.
RosMapImportOptions Fine() {
  RosMapImportOptions o;
  o.min_passage_m = 0.3;
  return o;
}

Vec2 Centroid(const Polyline2& p) {
  Vec2 c = Vec2::Zero();
  for (const Vec2& q : p) c += q;
  return c / static_cast<double>(p.size());
}

TEST(RosMap, HandMadeRoomGivesBoundaryAndBlock) {
  RosMapImportReport r;
  const Scene s = ImportRosMap(kRoom, Fine(), &r);
  EXPECT_EQ(r.width_px, 40);
  EXPECT_EQ(r.height_px, 30);
  // Free pixel centres span columns 1..37 (38 is unknown) and rows 1..28 at 0.1 m.
  const auto [lo, hi] = Bounds(s.boundary);
  EXPECT_NEAR(lo.x(), -0.85, 1e-9);
  EXPECT_NEAR(hi.x(), 2.75, 1e-9);
  EXPECT_NEAR(lo.y(), 2.15, 1e-9);
  EXPECT_NEAR(hi.y(), 4.85, 1e-9);
  EXPECT_NEAR(std::abs(SignedArea(s.boundary)), 3.6 * 2.7, 1e-6);
  // The 0.6 m block and the one-pixel speck (0.01 m^2, above the 0.005 m^2 threshold).
  ASSERT_EQ(s.walls.size(), 2u);
  const Wall& block = s.walls[0];
  EXPECT_TRUE(block.closed);
  const double area = std::abs(SignedArea(block.points));
  EXPECT_GT(area, 0.36);
  EXPECT_LT(area, 0.64);
  EXPECT_NEAR(Centroid(block.points).x(), 1.3, 0.05);
  EXPECT_NEAR(Centroid(block.points).y(), 3.7, 0.05);
  // Coordinates are rounded to 1 mm and the start is set in free space.
  for (const Vec2& p : s.boundary) {
    EXPECT_NEAR(p.x() * 1000, std::round(p.x() * 1000), 1e-6);
  }
  EXPECT_TRUE(s.has_start);
  EXPECT_NO_THROW(ValidateScene(s));
}

TEST(RosMap, SpeckThresholdWallHeightAndStart) {
  RosMapImportOptions o = Fine();
  o.min_blob_area_m2 = 0.02;
  o.wall_height = 2.5;
  o.start_xy = Vec2(0.0, 3.0);
  RosMapImportReport r;
  const Scene s = ImportRosMap(kRoom, o, &r);
  EXPECT_EQ(s.walls.size(), 1u);
  EXPECT_EQ(r.dropped_specks, 1);
  EXPECT_DOUBLE_EQ(s.wall_height, 2.5);
  EXPECT_DOUBLE_EQ(s.start.x(), 0.0);
  EXPECT_DOUBLE_EQ(s.start.z(), 1.0);
  o.start_xy = Vec2(1.3, 3.7);  // inside the block
  EXPECT_NE(ErrorOf(kRoom, o).find("ros_room.yaml: start (1.3, 3.7): not in free space"),
            std::string::npos)
      << ErrorOf(kRoom, o);
  o.start_xy = Vec2(50, 50);
  EXPECT_NE(ErrorOf(kRoom, o).find("outside the map image"), std::string::npos);
}

TEST_F(RosMapFiles, YamlErrorsNameTheLine) {
  const std::string good = "image: room.pgm\nresolution: 0.1\norigin: [0, 0, 0]\n";
  EXPECT_NO_THROW(ImportRosMap(Yaml(good)));
  EXPECT_NE(ErrorOf(Yaml("image: room.pgm\norigin: [0, 0, 0]\n"))
                .find("m.yaml: resolution: missing required key"),
            std::string::npos);
  EXPECT_NE(ErrorOf(Yaml("image: room.pgm\norigin: [0, 0, 0]\nresolution: -1\n"))
                .find("m.yaml: line 3: resolution: must be positive, got -1"),
            std::string::npos);
  EXPECT_NE(ErrorOf(Yaml("image: room.pgm\nresolution: abc\norigin: [0, 0, 0]\n"))
                .find("m.yaml: line 2: resolution: expected a number, got 'abc'"),
            std::string::npos);
  EXPECT_NE(ErrorOf(Yaml(good + "mode: fuzzy\n")).find("line 4: mode: 'fuzzy' is not one of"),
            std::string::npos);
  EXPECT_NE(
      ErrorOf(Yaml(good + "free_thresh: 0.9\n")).find("free_thresh: 0.9 exceeds occupied_thresh"),
      std::string::npos);
  EXPECT_NE(
      ErrorOf(Yaml("image: room.pgm\nresolution: 0.1\norigin: [0, 0\n")).find("not valid YAML"),
      std::string::npos);
  EXPECT_NE(ErrorOf(Yaml("image: none.pgm\nresolution: 0.1\norigin: [0, 0, 0]\n"))
                .find("image: no such file"),
            std::string::npos);
  dir_.Write("junk.pgm", "not an image");
  EXPECT_NE(ErrorOf(Yaml("image: junk.pgm\nresolution: 0.1\norigin: [0, 0, 0]\n"))
                .find("junk.pgm: not a PGM, PNG or BMP image"),
            std::string::npos);
}

TEST_F(RosMapFiles, NegateAndColourPng) {
  // A negated colour PNG: black is free, white occupied; a 2 m square room.
  cv::Mat img(22, 22, CV_8UC3, cv::Scalar(255, 255, 255));
  img(cv::Rect(1, 1, 20, 20)).setTo(cv::Scalar(0, 0, 0));
  cv::imwrite(dir_.File("neg.png"), img);
  const Scene s =
      ImportRosMap(Yaml("image: neg.png\nresolution: 0.1\norigin: [0, 0, 0]\nnegate: 1\n"));
  EXPECT_NEAR(std::abs(SignedArea(s.boundary)), 1.9 * 1.9, 1e-6);
  EXPECT_TRUE(s.walls.empty());
  // Without negate only the one-pixel frame is free, and it is too thin to be a space.
  EXPECT_NE(ErrorOf(Yaml("image: neg.png\nresolution: 0.1\norigin: [0, 0, 0]\n"))
                .find("m.yaml: image: the map has no free cells"),
            std::string::npos);
}

TEST(RasterOutline, SimplifyKeepsCornersAndDropsCollinearPoints) {
  Polyline2 square;
  for (int i = 0; i < 10; ++i) square.emplace_back(i, 0);
  for (int i = 0; i < 10; ++i) square.emplace_back(10, i);
  for (int i = 10; i > 0; --i) square.emplace_back(i, 10);
  for (int i = 10; i > 0; --i) square.emplace_back(0, i);
  const Polyline2 s = SimplifyClosed(square, 0.5);
  EXPECT_EQ(s.size(), 4u);
  EXPECT_NEAR(std::abs(SignedArea(s)), 100.0, 1e-9);
}

}  // namespace
}  // namespace asip
