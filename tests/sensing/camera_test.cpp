// The camera's JSON: intrinsics (fx, fy, cx, cy) as an alternative to the fields of view, the
// fields of view they imply by hand, agreement with a given field of view within the
// tolerance, the exact one-line errors, and the round trip of the record.
#include "sensing/camera.h"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "testing/errors.h"

namespace asip {
namespace {

using nlohmann::json;

std::string ErrorOf(const json& j, const CameraModel& base = {}) {
  return test::OneLineErrorText<std::runtime_error>([&] { CameraFromJson(j, base); });
}

// fx = width / 2 and fy = height / 2 span 90 degrees each.
json Square() { return {{"fx", 640}, {"fy", 360}, {"cx", 640}, {"cy", 360}}; }

TEST(CameraJson, IntrinsicsSetTheFieldsOfView) {
  const CameraModel c = CameraFromJson({{"intrinsics", Square()}});
  EXPECT_NEAR(c.hfov_deg, 90.0, 1e-12);
  EXPECT_NEAR(c.vfov_deg, 90.0, 1e-12);
  EXPECT_TRUE(c.intrinsics.given());
  EXPECT_DOUBLE_EQ(c.intrinsics.cx, 640.0);
  // fy = 360 / tan(30 deg) over 720 px: 60 degrees; at 640 x 480 px, fx = 320 is 90 degrees.
  json k = Square();
  k["fy"] = 360.0 / std::tan(DegToRad(30.0));
  EXPECT_NEAR(CameraFromJson({{"intrinsics", k}}).vfov_deg, 60.0, 1e-9);
  const CameraModel vga =
      CameraFromJson({{"image_width_px", 640},
                      {"image_height_px", 480},
                      {"intrinsics", {{"fx", 320}, {"fy", 240}, {"cx", 320}, {"cy", 240}}}});
  EXPECT_NEAR(vga.hfov_deg, 90.0, 1e-12);
}

TEST(CameraJson, AFieldOfViewBesideTheIntrinsicsMustAgree) {
  // Within 0.1 degree: accepted, the intrinsics' value kept.
  const CameraModel c = CameraFromJson({{"hfov_deg", 90.05}, {"intrinsics", Square()}});
  EXPECT_NEAR(c.hfov_deg, 90.0, 1e-12);
  EXPECT_EQ(ErrorOf({{"hfov_deg", 87}, {"intrinsics", Square()}}),
            "hfov_deg: 87 disagrees with intrinsics.fx = 640 px, which gives 90.000 deg over "
            "image_width_px = 1280 px (tolerance 0.1 deg)");
  EXPECT_EQ(ErrorOf({{"vfov_deg", 58}, {"intrinsics", Square()}}),
            "vfov_deg: 58 disagrees with intrinsics.fy = 360 px, which gives 90.000 deg over "
            "image_height_px = 720 px (tolerance 0.1 deg)");
}

TEST(CameraJson, BadIntrinsicsAreRefusedInOneLine) {
  json k = Square();
  k.erase("cy");
  EXPECT_EQ(ErrorOf({{"intrinsics", k}}), "intrinsics.cy: missing (give fx, fy, cx, cy)");
  k = Square();
  k["cx"] = 1300;
  EXPECT_EQ(ErrorOf({{"intrinsics", k}}), "intrinsics.cx: 1300 is outside [0, 1280]");
  k = Square();
  k["fx"] = "640";
  EXPECT_EQ(ErrorOf({{"intrinsics", k}}), "intrinsics.fx: not a number");
  k = Square();
  k["skew"] = 0;
  EXPECT_EQ(ErrorOf({{"intrinsics", k}}), "intrinsics.skew: unknown key (expected fx, fy, cx, cy)");
  EXPECT_EQ(ErrorOf({{"intrinsics", 5}}), "intrinsics: not an object");
  k = Square();
  k["fx"] = 10;  // 2 atan(64) is 178.2 degrees
  EXPECT_EQ(ErrorOf({{"intrinsics", k}}), "intrinsics: hfov_deg = 178.210 is outside [0.001, 170]");
}

TEST(CameraJson, TheRecordRoundTripsAndAFieldOfViewAloneDropsTheCalibration) {
  const CameraModel c = CameraFromJson({{"intrinsics", Square()}});
  const json j = CameraToJson(c);
  ASSERT_TRUE(j.contains("intrinsics"));
  const CameraModel back = CameraFromJson(j);
  EXPECT_EQ(back.hfov_deg, c.hfov_deg);
  EXPECT_EQ(back.intrinsics.fy, 360.0);
  EXPECT_FALSE(CameraToJson(CameraModel{}).contains("intrinsics"));
  const CameraModel fov = CameraFromJson({{"hfov_deg", 70}}, c);
  EXPECT_FALSE(fov.intrinsics.given());
  EXPECT_DOUBLE_EQ(fov.hfov_deg, 70.0);
  // A new image size over a calibrated base: the fields of view follow its intrinsics.
  const CameraModel wide = CameraFromJson({{"image_width_px", 2560}}, c);
  EXPECT_NEAR(wide.hfov_deg, 2 * RadToDeg(std::atan(2.0)), 1e-9);
}

}  // namespace
}  // namespace asip
