// PNG figures: same layout and size as the SVG, decodable, with the colours of the legend
// where the plan's seen faces and the walls are; WriteFigure dispatches on the extension.
#include "render/render_png.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <regex>

#include "formats/json_util.h"
#include "render/figure.h"
#include "render/render_svg.h"
#include "testing/files.h"
#include "testing/scenes.h"

namespace asip {
namespace {

namespace fs = std::filesystem;

Scene RoomWithBlock() { return test::WithStart(test::BlockRoom(), {1, 1, 1}); }

cv::Mat Decode(const std::string& png) {
  const std::vector<uint8_t> bytes(png.begin(), png.end());
  return cv::imdecode(bytes, cv::IMREAD_COLOR);
}

int CountColour(const cv::Mat& img, int r, int g, int b) {
  int n = 0;
  for (int y = 0; y < img.rows; ++y) {
    for (int x = 0; x < img.cols; ++x) {
      const cv::Vec3b p = img.at<cv::Vec3b>(y, x);
      n += std::abs(p[2] - r) <= 2 && std::abs(p[1] - g) <= 2 && std::abs(p[0] - b) <= 2;
    }
  }
  return n;
}

TEST(RenderPng, SameSizeAsSvgAndDecodes) {
  const Scene s = RoomWithBlock();
  RenderLayers layers;
  const std::string svg = RenderSvg(s, layers);
  std::smatch m;
  ASSERT_TRUE(std::regex_search(svg, m, std::regex("width=\"(\\d+)\" height=\"(\\d+)\"")));
  const std::string png = RenderPng(s, layers);
  ASSERT_GT(png.size(), 8u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  const cv::Mat img = Decode(png);
  ASSERT_FALSE(img.empty());
  EXPECT_EQ(img.cols, std::stoi(m[1]));
  EXPECT_EQ(img.rows, std::stoi(m[2]));
  EXPECT_GT(CountColour(img, 0x55, 0x55, 0x55), 1000);   // the block and the legend swatch
  EXPECT_GT(CountColour(img, 0xf7, 0xf7, 0xf7), 10000);  // free space
  const cv::Mat big = Decode(RenderPng(s, layers, {}, 2.0));
  EXPECT_EQ(big.cols, 2 * img.cols);
}

TEST(RenderPng, PlanShowsSeenFacesAndPath) {
  const Scene s = RoomWithBlock();
  Plan plan;
  plan.viewpoints = {{0, -1, -1, {1.5, 2, 1}, 0.0, 0.0}};
  plan.path = {{1, 1, 1}, {1.5, 2, 1}};
  const PlanOrRun input = plan;
  const cv::Mat img = Decode(RenderFigurePng(s, &input, {}, "test"));
  ASSERT_FALSE(img.empty());
  EXPECT_GT(CountColour(img, 0x1a, 0x98, 0x50), 200);  // seen faces (and the legend)
  EXPECT_GT(CountColour(img, 0xd7, 0x30, 0x27), 200);  // unseen faces
  EXPECT_GT(CountColour(img, 0x2c, 0xa0, 0x2c), 20);   // the planned path
}

TEST(RenderPng, WriteFigureDispatchesOnTheExtension) {
  const test::TempDir dir("asip_render_png_test");
  const Scene s = RoomWithBlock();
  WriteFigure(dir.File("a.PNG"), s, nullptr, {}, "t");
  WriteFigure(dir.File("a.svg"), s, nullptr, {}, "t");
  EXPECT_EQ(ReadFileText(dir.File("a.PNG")).substr(1, 3), "PNG");
  EXPECT_EQ(ReadFileText(dir.File("a.svg")).rfind("<svg", 0), 0u);
  EXPECT_THROW(WriteFigure(dir.File("a.gif"), s, nullptr, {}, "t"), InputError);
  EXPECT_FALSE(fs::exists(dir.path() / "a.gif"));
}

}  // namespace
}  // namespace asip
