// The report page of a hand-made inspection: one crack on the wall y = 0 of a 10 x 8 room, one
// frame facing it 1.5 m away, one defect on it. The page names its sources, lists the defect
// with its true crack, embeds one thumbnail (a PNG of the expected size with the defect drawn
// in red) and the scores, and holds no script.
#include "inspect/report_html.h"

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include "inspect/defect_fusion.h"
#include "testing/scenes.h"

namespace asip {
namespace {

std::string DecodeBase64(const std::string& s) {
  const std::string abc = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  uint32_t v = 0;
  int bits = 0;
  for (char c : s) {
    const size_t i = abc.find(c);
    if (i == std::string::npos) break;  // '=' padding
    v = (v << 6) | static_cast<uint32_t>(i);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out += static_cast<char>((v >> bits) & 0xFF);
    }
  }
  return out;
}

size_t Count(const std::string& h, const std::string& what) {
  size_t n = 0;
  for (size_t at = h.find(what); at != std::string::npos; at = h.find(what, at + 1)) ++n;
  return n;
}

TEST(Report, OneDefectWithItsThumbnailAndScore) {
  Scene scene = test::RectRoom(10, 8);
  scene.defects = {{{Vec3(4.8, 0, 1.4), Vec3(5.2, 0, 1.6)}, 2.0}};
  const RenderWorld world(scene);
  CameraModel cam;
  cam.image_width_px = 320;
  cam.image_height_px = 180;
  const Intrinsics k = IntrinsicsOf(cam);
  InspectionResult r;
  Capture c;
  c.pose.p = Vec3(5, 1.5, 1.5);
  c.pose.yaw = -kPi / 2;
  r.captures = {c};
  Defect d;
  d.face = 0;
  d.points = scene.defects[0].points;
  d.length_m = PolylineLength3(d.points);
  d.width_mm = 1.9;
  d.frames = {0};
  d.confidence = 0.9;
  r.defects = {d};
  r.score = ScoreDefects(scene.defects, std::vector<CrackSighting>(1), r.defects, ScoreOptions{});
  const std::string h =
      InspectionReportHtml(scene, world, k, r, InspectOptions{}, {"room.json", "run.json"});

  EXPECT_NE(h.find("<h1>Inspection report</h1>"), std::string::npos);
  EXPECT_NE(h.find("Scene <code>room.json</code>, run <code>run.json</code>: 1 frames, 1 defects"),
            std::string::npos);
  EXPECT_NE(h.find("<td>5.00, 0.00, 1.50</td><td>0.447</td><td>1.90</td><td>0.90</td><td>0</td>"
                   "<td>0</td>"),
            std::string::npos);  // centre, length, width, confidence, frames, true crack 0
  EXPECT_NE(h.find("precision 1.000"), std::string::npos);
  EXPECT_EQ(Count(h, "<polyline"), 1u);
  EXPECT_EQ(Count(h, "<script"), 0u);
  ASSERT_EQ(Count(h, "data:image/png;base64,"), 1u);

  // The thumbnail: a 160 x 160 crop (the smallest) scaled to 240 px, the defect in red.
  const size_t at = h.find("data:image/png;base64,") + 22;
  const std::string png = DecodeBase64(h.substr(at, h.find('"', at) - at));
  const cv::Mat img = cv::imdecode(std::vector<uchar>(png.begin(), png.end()), cv::IMREAD_COLOR);
  ASSERT_EQ(img.cols, 240);
  ASSERT_EQ(img.rows, 240);
  int red = 0;
  for (int y = 0; y < img.rows; ++y) {
    for (int x = 0; x < img.cols; ++x) {
      const cv::Vec3b p = img.at<cv::Vec3b>(y, x);  // BGR
      red += p[2] > 150 && p[1] < 100 && p[0] < 100;
    }
  }
  EXPECT_GT(red, 40);  // the drawn line spans about 80 px of the thumbnail
}

}  // namespace
}  // namespace asip
