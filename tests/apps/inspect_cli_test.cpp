// `asip inspect` through the program on a 6 x 4 m room with one 2 mm crack on its wall y = 0:
// planned, flown and inspected without images, reconstruction or viewer, it writes the defect
// file, the index, the report and nothing else, finds the crack and scores it; a plan in place
// of the run is refused with its one-line error and no output folder. With --truth-masks and
// the learned detector it writes each frame's truth mask, which shows the crack. `asip detect`
// runs a given ONNX model, and a wrong one is refused in one line before anything is written.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "apps/asip_program.h"
#include "common/files.h"
#include "imaging/frame_io.h"
#include "testing/files.h"

namespace {

namespace fs = std::filesystem;
using asip::test::Slurp;
using Json = nlohmann::json;

using Result = asip::test::ProgramResult;

const char* kRoom = R"({"format": "asip-scene/1", "wall_height": 2.5,
  "boundary": [[0,0],[6,0],[6,4],[0,4]], "start": [1,2,1],
  "defects": [{"points": [[3,0,1.0],[3.3,0,1.2]], "width_mm": 2.0}]})";

class InspectCli : public ::testing::Test {
 protected:
  void SetUp() override { dir_.Write("s.json", kRoom); }
  Result Run(const std::string& args) { return asip::test::RunAsip(args, dir_); }
  std::string P(const std::string& name) const { return dir_.File(name); }
  const asip::test::TempDir dir_{"asip_inspect_" + asip::test::TestName()};
};

TEST_F(InspectCli, WritesTheDefectsAndTheReportOnly) {
  ASSERT_EQ(Run("plan " + P("s.json") + " --out " + P("p.json")).status, 0);
  const Result sim =
      Run("simulate " + P("s.json") + " --plan " + P("p.json") + " --quiet --out " + P("r.json"));
  ASSERT_EQ(sim.status, 0) << sim.err;
  const Result r = Run("inspect " + P("s.json") + " " + P("r.json") + " --out " + P("d") +
                       " --no-images --no-reconstruction --no-viewer --quiet");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("wrote " + P("d") + ": "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("true cracks 1"), std::string::npos) << r.out;
  for (const char* f : {"defects.json", "frames.json", "inspection.json", "report.html"}) {
    EXPECT_TRUE(fs::exists(P("d/") + f)) << f;
  }
  for (const char* f : {"cloud.ply", "mesh.ply", "viewer.html", "frame_0000.png"}) {
    EXPECT_FALSE(fs::exists(P("d/") + f)) << f;
  }
  const Json insp = Json::parse(Slurp(P("d/inspection.json")));
  EXPECT_TRUE(insp["reconstruction"].is_null());
  EXPECT_EQ(insp["score"]["true_cracks"], 1);
  const Json defects = Json::parse(Slurp(P("d/defects.json")));
  ASSERT_GE(defects["defects"].size(), 1u);
  for (const Json& p : defects["defects"][0]["points"]) {
    EXPECT_NEAR(p[1].get<double>(), 0.0, 1e-6);  // on the wall y = 0
  }
}

TEST_F(InspectCli, TruthMasksAndTheLearnedDetector) {
  ASSERT_EQ(Run("plan " + P("s.json") + " --out " + P("p.json")).status, 0);
  ASSERT_EQ(
      Run("simulate " + P("s.json") + " --plan " + P("p.json") + " --quiet --out " + P("r.json"))
          .status,
      0);
  const Result r = Run("inspect " + P("s.json") + " " + P("r.json") + " --out " + P("d") +
                       " --no-images --no-reconstruction --no-viewer --quiet --truth-masks "
                       "--detector learned");
  ASSERT_EQ(r.status, 0) << r.err;
  const Json frames = Json::parse(Slurp(P("d/frames.json")));
  EXPECT_EQ(frames["settings"]["detector"]["detector"], "learned");
  ASSERT_GE(frames["frames"].size(), 1u);
  int crack_pixels = 0;
  for (const Json& f : frames["frames"]) {
    ASSERT_EQ(f["truth"], fmt::format("frame_{:04d}_truth.png", f["index"].get<int>()));
    const cv::Mat t = cv::imread(P("d/") + f["truth"].get<std::string>(), cv::IMREAD_UNCHANGED);
    ASSERT_EQ(t.type(), CV_8U);
    crack_pixels += cv::countNonZero(t);
  }
  EXPECT_GT(crack_pixels, 0);  // the 2 mm crack, 0.36 m long, is in view
  EXPECT_FALSE(fs::exists(P("d/frame_0000.png")));
}

TEST_F(InspectCli, DetectRunsAGivenModelAndRefusesAWrongOne) {
  // 128 x 96 grey 200 with a dark (40) band 6 px wide: the dark-pixels model (p = sigmoid(30 -
  // 100 x)) marks the band.
  std::vector<uint8_t> img(128 * 96, 200);
  for (int y = 45; y < 51; ++y) {
    for (int x = 10; x < 118; ++x) img[y * 128 + x] = 40;
  }
  asip::WriteFileAtomic(P("band.png"), asip::EncodePng(img.data(), 128, 96, 1, 8));
  const std::string models = std::string(ASIP_TEST_DATA_DIR) + "/models/";
  const Result r = Run("detect " + P("band.png") + " --out " + P("d") +
                       " --detector learned --model " + models + "dark-pixels.onnx");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, P("band.png") + ": 1 cracks -> " + P("d") + "/band_mask.png\n");
  const Json j = Json::parse(Slurp(P("d/band_cracks.json")));
  EXPECT_EQ(j["detector"]["detector"], "learned");
  const Result bad = Run("detect " + P("band.png") + " --out " + P("e") +
                         " --detector both --model " + models + "three-channels.onnx");
  EXPECT_EQ(bad.status, 2);
  EXPECT_EQ(bad.err, "asip: " + models +
                         "three-channels.onnx: input has 3 channels, the detector "
                         "feeds 1\n");
  EXPECT_FALSE(fs::exists(P("e")));
}

TEST_F(InspectCli, APlanIsNotARun) {
  ASSERT_EQ(Run("plan " + P("s.json") + " --out " + P("p.json")).status, 0);
  const Result r = Run("inspect " + P("s.json") + " " + P("p.json") + " --out " + P("d"));
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "asip: " + P("p.json") + ": a plan, not a run (asip-run/1)\n");
  EXPECT_FALSE(fs::exists(P("d")));
}

}  // namespace
