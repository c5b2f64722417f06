// Determinism: the same inputs and seed give byte-identical plan and run files from the
// command line with --no-timing.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "testing/files.h"

namespace {

namespace fs = std::filesystem;

using asip::test::Slurp;

class Determinism : public ::testing::Test {
 protected:
  int Run(const std::string& args) {
    const std::string cmd = std::string(ASIP_BIN) + " " + args + " >" + P("out.txt") + " 2>&1";
    return std::system(cmd.c_str());
  }
  std::string P(const std::string& name) const { return dir_.File(name); }
  const asip::test::TempDir dir_{"asip_determinism"};
};

TEST_F(Determinism, PlanAndRunFilesAreByteIdentical) {
  ASSERT_EQ(Run("generate --config 3 --seed 4 --obstacles 3 --out " + P("s.json")), 0);
  for (const char* method : {"asip", "fc-style", "hcpp-style"}) {
    ASSERT_EQ(
        Run("plan " + P("s.json") + " --method " + method + " --no-timing --out " + P("a.json")),
        0);
    ASSERT_EQ(
        Run("plan " + P("s.json") + " --method " + method + " --no-timing --out " + P("b.json")),
        0);
    const std::string a = Slurp(P("a.json"));
    EXPECT_GT(a.size(), 1000u);
    EXPECT_EQ(a, Slurp(P("b.json"))) << method;
    EXPECT_NE(a.find("\"timing\": \"omitted\""), std::string::npos);
  }
  const std::string sim = "simulate " + P("s.json") + " --plan " + P("a.json") +
                          " --max-viewpoints 4 --lidar-noise-m 0.02 --seed 9 --no-timing --quiet";
  ASSERT_EQ(Run(sim + " --out " + P("r1.json")), 0);
  ASSERT_EQ(Run(sim + " --out " + P("r2.json")), 0);
  const std::string r1 = Slurp(P("r1.json"));
  EXPECT_GT(r1.size(), 1000u);
  EXPECT_EQ(r1, Slurp(P("r2.json")));
  // Another noise seed flies (slightly) differently: the seed is really used.
  ASSERT_EQ(Run("simulate " + P("s.json") + " --plan " + P("a.json") +
                " --max-viewpoints 4 --lidar-noise-m 0.02 --seed 10 --no-timing --quiet --out " +
                P("r3.json")),
            0);
  EXPECT_NE(r1, Slurp(P("r3.json")));
}

}  // namespace
