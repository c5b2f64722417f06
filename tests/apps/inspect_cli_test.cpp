// `asip inspect` through the program on a 6 x 4 m room with one 2 mm crack on its wall y = 0:
// planned, flown and inspected without images, reconstruction or viewer, it writes the defect
// file, the index, the report and nothing else, finds the crack and scores it; a plan in place
// of the run is refused with its one-line error and no output folder.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "apps/asip_program.h"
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

TEST_F(InspectCli, APlanIsNotARun) {
  ASSERT_EQ(Run("plan " + P("s.json") + " --out " + P("p.json")).status, 0);
  const Result r = Run("inspect " + P("s.json") + " " + P("p.json") + " --out " + P("d"));
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "asip: " + P("p.json") + ": a plan, not a run (asip-run/1)\n");
  EXPECT_FALSE(fs::exists(P("d")));
}

}  // namespace
