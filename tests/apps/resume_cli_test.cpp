// Aborted and resumed missions through the program: `asip simulate --abort-at-s` stops the
// flight with its reason on one line for every viewpoint left, `asip simulate --resume RUN`
// flies what is left and writes the whole mission (every viewpoint visited once, one clock, the
// resumption recorded), and the one-line refusals leave no output behind.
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

// A 10 x 4 m corridor, 2 m high, taking off at one end.
const char* kCorridor = R"({"format": "asip-scene/1", "wall_height": 2.0,
  "boundary": [[0,0],[10,0],[10,4],[0,4]], "start": [1,2,1]})";

class ResumeCli : public ::testing::Test {
 protected:
  void SetUp() override { dir_.Write("c.json", kCorridor); }
  Result Run(const std::string& args) { return asip::test::RunAsip(args, dir_); }
  std::string P(const std::string& name) const { return dir_.File(name); }
  const asip::test::TempDir dir_{"asip_resume_" + asip::test::TestName()};
};

TEST_F(ResumeCli, AbortThenResume) {
  ASSERT_EQ(Run("plan " + P("c.json") + " --out " + P("p.json")).status, 0);
  const Result cut = Run("simulate " + P("c.json") + " --plan " + P("p.json") +
                         " --abort-at-s 10 --quiet --out " + P("cut.json"));
  ASSERT_EQ(cut.status, 0) << cut.err;
  EXPECT_NE(cut.out.find("  stopped: mission aborted by the operator at 10.0 s at ("),
            std::string::npos)
      << cut.out;
  EXPECT_NE(cut.out.find(" viewpoints not flown: the mission stopped\n"), std::string::npos)
      << cut.out;
  const Json c = Json::parse(Slurp(P("cut.json")));
  EXPECT_EQ(c["settings"]["sim"]["abort_at_s"], 10.0);
  const size_t total = c["plan"]["viewpoints"].size();
  ASSERT_LT(c["visits"].size(), total);

  const Result res = Run("simulate " + P("c.json") + " --resume " + P("cut.json") +
                         " --quiet --out " + P("r.json"));
  ASSERT_EQ(res.status, 0) << res.err;
  EXPECT_NE(res.out.find("  resumed at "), std::string::npos) << res.out;
  EXPECT_EQ(res.out.find("stopped"), std::string::npos) << res.out;
  const Json r = Json::parse(Slurp(P("r.json")));
  EXPECT_EQ(r["visits"].size(), total);
  EXPECT_EQ(r["plan"], c["plan"]);
  EXPECT_FALSE(r["settings"]["sim"].contains("abort_at_s"));
  ASSERT_EQ(r["metrics"]["resumes"].size(), 1u);
  EXPECT_EQ(r["metrics"]["resumes"][0]["viewpoints_left"], total - c["visits"].size());
  EXPECT_EQ(r["metrics"]["resumes"][0]["t"], c["trajectory"].back()["t"]);
  EXPECT_FALSE(r["metrics"].contains("stop_reason"));
  EXPECT_GE(r["metrics"]["coverage"].get<double>(), c["metrics"]["coverage"].get<double>());

  // Nothing is left of the whole mission; a plan and a run to resume exclude each other.
  const Result again =
      Run("simulate " + P("c.json") + " --resume " + P("r.json") + " --out " + P("x.json"));
  EXPECT_EQ(again.status, 2);  // bad input
  EXPECT_EQ(again.err, "asip: " + P("r.json") +
                           ": every viewpoint of its plan was visited or skipped: nothing to "
                           "resume\n");
  const Result both = Run("simulate " + P("c.json") + " --plan " + P("p.json") + " --resume " +
                          P("cut.json") + " --out " + P("x.json"));
  EXPECT_NE(both.status, 0);
  EXPECT_NE(both.err.find("--plan excludes --resume"), std::string::npos) << both.err;
  const Result plan_as_run =
      Run("simulate " + P("c.json") + " --resume " + P("p.json") + " --out " + P("x.json"));
  EXPECT_EQ(plan_as_run.status, 2);
  EXPECT_EQ(plan_as_run.err,
            "asip: " + P("p.json") + ": format: a plan file, expected a run (asip-run/1)\n");
  EXPECT_FALSE(fs::exists(P("x.json")));
}

}  // namespace
