// Sorties through the program: `asip plan --max-flight-s` on a corridor with a landing point at
// its far end (every sortie within the budget, every viewpoint flown once, take-off where the
// last one landed), one QGroundControl mission per sortie with its file names, the coloured
// sorties in the figure, a plan without sorties unchanged, and the one-line errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "apps/asip_program.h"
#include "testing/files.h"

namespace {

namespace fs = std::filesystem;
using asip::test::Slurp;
using Json = nlohmann::json;

using Result = asip::test::ProgramResult;

// A 12 x 4 m corridor, take-off at one end, a landing point at the other.
const char* kCorridor = R"({"format": "asip-scene/1", "wall_height": 2.0,
  "boundary": [[0,0],[12,0],[12,4],[0,4]], "start": [1,2,1], "landing_points": [[11,2,1]]})";

class SortiesCli : public ::testing::Test {
 protected:
  void SetUp() override { dir_.Write("c.json", kCorridor); }
  Result Run(const std::string& args) { return asip::test::RunAsip(args, dir_); }
  std::string P(const std::string& name) const { return dir_.File(name); }
  const asip::test::TempDir dir_{"asip_sorties_" + asip::test::TestName()};
};

TEST_F(SortiesCli, PlanExportRender) {
  // 25 s less the 20 % reserve: 20 s a sortie; the one flight takes about 30 s.
  const Result plan = Run("plan " + P("c.json") + " --max-flight-s 25 --out " + P("p.json"));
  ASSERT_EQ(plan.status, 0) << plan.err;
  EXPECT_NE(plan.out.find("sorties of at most 20.0 s"), std::string::npos) << plan.out;
  const Json p = Json::parse(Slurp(P("p.json")));
  EXPECT_EQ(p["settings"]["sorties"]["max_flight_s"], 25.0);
  EXPECT_EQ(p["settings"]["sorties"]["reserve"], 0.2);
  const Json& sorties = p["sorties"];
  ASSERT_GE(sorties.size(), 2u);
  EXPECT_EQ(p["metrics"]["sorties"]["count"], sorties.size());
  const Json start = Json::array({1.0, 2.0, 1.0}), far_end = Json::array({11.0, 2.0, 1.0});
  std::vector<int> flown;
  double total = 0.0;
  for (size_t k = 0; k < sorties.size(); ++k) {
    const Json& s = sorties[k];
    EXPECT_LE(s["flight_time_s"].get<double>(), 20.0 + 1e-9);
    total += s["flight_time_s"].get<double>();
    EXPECT_EQ(s["home"], k == 0 ? start : sorties[k - 1]["land"]);
    EXPECT_TRUE(s["land"] == start || s["land"] == far_end) << s["land"];
    EXPECT_EQ(s["path"].front(), s["home"]);
    EXPECT_EQ(s["path"].back(), s["land"]);
    for (const auto& id : s["viewpoints"]) flown.push_back(id.get<int>());
  }
  EXPECT_NEAR(p["metrics"]["sorties"]["flight_time_s"].get<double>(), total, 1e-9);
  std::sort(flown.begin(), flown.end());
  ASSERT_EQ(flown.size(), p["viewpoints"].size());
  for (size_t i = 0; i < flown.size(); ++i) EXPECT_EQ(flown[i], p["viewpoints"][i]["id"]);

  // One mission per sortie: take-off first, a landing last at the sortie's landing point.
  const Result qgc =
      Run("export " + P("p.json") + " --format qgc --origin 47,8,400 --out " + P("m.plan"));
  ASSERT_EQ(qgc.status, 0) << qgc.err;
  EXPECT_FALSE(fs::exists(P("m.plan")));
  for (size_t k = 0; k < sorties.size(); ++k) {
    const std::string file = P("m-sortie-" + std::to_string(k + 1) + ".plan");
    ASSERT_TRUE(fs::exists(file)) << file;
    const Json items = Json::parse(Slurp(file))["mission"]["items"];
    EXPECT_EQ(items.front()["command"], 22);
    EXPECT_EQ(items.back()["command"], 21);
    EXPECT_EQ(items.size(), sorties[k]["path"].size());  // the take-off, the path, the landing
  }
  EXPECT_FALSE(fs::exists(P("m-sortie-" + std::to_string(sorties.size() + 1) + ".plan")));

  const Result svg = Run("render " + P("c.json") + " " + P("p.json") + " --out " + P("f.svg"));
  ASSERT_EQ(svg.status, 0) << svg.err;
  const std::string figure = Slurp(P("f.svg"));
  EXPECT_NE(figure.find("sortie 1: "), std::string::npos);
  EXPECT_NE(figure.find("sortie 2: "), std::string::npos);
  EXPECT_NE(figure.find("landing point"), std::string::npos);
  EXPECT_EQ(figure.find("planned path"), std::string::npos);
}

TEST_F(SortiesCli, WithoutAFlightTimeThePlanHasNoSorties) {
  ASSERT_EQ(Run("plan " + P("c.json") + " --out " + P("p.json")).status, 0);
  const Json p = Json::parse(Slurp(P("p.json")));
  EXPECT_FALSE(p.contains("sorties"));
  EXPECT_FALSE(p["settings"].contains("sorties"));
  EXPECT_FALSE(p["metrics"].contains("sorties"));
}

TEST_F(SortiesCli, ErrorsAreOneLineAndWriteNothing) {
  const Result reserve = Run("plan " + P("c.json") + " --reserve 0.3 --out " + P("p.json"));
  EXPECT_EQ(reserve.status, 2);
  EXPECT_EQ(reserve.err,
            "asip: --reserve: needs a flight time (--max-flight-s or sorties.max_flight_s in "
            "--config)\n");
  const Result tiny = Run("plan " + P("c.json") + " --max-flight-s 1 --out " + P("p.json"));
  EXPECT_EQ(tiny.status, 2);
  EXPECT_EQ(tiny.err.rfind("asip: --max-flight-s: viewpoint ", 0), 0u) << tiny.err;
  EXPECT_NE(tiny.err.find(": its round trip from the nearest landing point takes "),
            std::string::npos)
      << tiny.err;
  EXPECT_NE(tiny.err.find(" s, more than the 0.8 s a sortie may fly (1 s less the 20 % "
                          "reserve)\n"),
            std::string::npos)
      << tiny.err;
  EXPECT_EQ(std::count(tiny.err.begin(), tiny.err.end(), '\n'), 1);
  dir_.Write("cfg.json", R"({"sorties": {"max_flight_s": 1}})");
  const Result cfg =
      Run("plan " + P("c.json") + " --config " + P("cfg.json") + " --out " + P("p.json"));
  EXPECT_EQ(cfg.status, 2);
  EXPECT_EQ(cfg.err.rfind("asip: " + P("cfg.json") + ": sorties.max_flight_s: viewpoint ", 0), 0u)
      << cfg.err;
  dir_.Write("bad.json", R"({"sorties": {"reserve": 0.95}})");
  const Result bad =
      Run("plan " + P("c.json") + " --config " + P("bad.json") + " --out " + P("p.json"));
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find(P("bad.json") + ": sorties.reserve: "), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(P("p.json")));
}

}  // namespace
