// Frame files: the base64 of embedded images against RFC 4648's test vectors (and bytes above
// 0x7f), and a PNG that decodes back to its pixels.
#include "imaging/frame_io.h"

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

namespace asip {
namespace {

TEST(FrameIo, Base64OfTheRfcVectors) {
  EXPECT_EQ(EncodeBase64(""), "");
  EXPECT_EQ(EncodeBase64("f"), "Zg==");
  EXPECT_EQ(EncodeBase64("fo"), "Zm8=");
  EXPECT_EQ(EncodeBase64("foo"), "Zm9v");
  EXPECT_EQ(EncodeBase64("foob"), "Zm9vYg==");
  EXPECT_EQ(EncodeBase64("fooba"), "Zm9vYmE=");
  EXPECT_EQ(EncodeBase64("foobar"), "Zm9vYmFy");
  EXPECT_EQ(EncodeBase64(std::string("\xff\xfe\x00", 3)), "//4A");
}

TEST(FrameIo, APngDecodesToItsPixels) {
  const uint8_t rgb[2 * 1 * 3] = {255, 0, 0, 0, 0, 255};  // red, blue
  const std::string png = EncodePng(rgb, 2, 1, 3, 8);
  const std::vector<uchar> buf(png.begin(), png.end());
  const cv::Mat m = cv::imdecode(buf, cv::IMREAD_COLOR);  // BGR
  ASSERT_EQ(m.cols, 2);
  ASSERT_EQ(m.rows, 1);
  EXPECT_EQ(m.at<cv::Vec3b>(0, 0), cv::Vec3b(0, 0, 255));
  EXPECT_EQ(m.at<cv::Vec3b>(0, 1), cv::Vec3b(255, 0, 0));
}

}  // namespace
}  // namespace asip
