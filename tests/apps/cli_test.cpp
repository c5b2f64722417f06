// The asip program as a user meets it: exit statuses, one-line errors, no half-written
// outputs, byte-identical generation, and evaluate / render / demo on small hand-made files.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "apps/asip_program.h"
#include "render/viewer_assets.h"
#include "testing/files.h"

namespace {

namespace fs = std::filesystem;

using Result = asip::test::ProgramResult;

using asip::test::Slurp;

class Cli : public ::testing::Test {
 protected:
  Result Run(const std::string& args) { return asip::test::RunAsip(args, dir_); }
  std::string P(const std::string& name) const { return dir_.File(name); }
  void Write(const std::string& name, const std::string& text) const { dir_.Write(name, text); }
  // Checks the SPEC's error behaviour: status 2, exactly one line on stderr, with `text`.
  void ExpectError(const Result& r, const std::string& text) const {
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find(text), std::string::npos) << r.err;
  }
  const asip::test::TempDir dir_{"asip_cli_" + asip::test::TestName()};
};

const char* kRoom = R"({"format": "asip-scene/1", "wall_height": 2.0,
  "boundary": [[0,0],[4,0],[4,4],[0,4]]})";
const char* kPlan = R"({"format": "asip-plan/1",
  "viewpoints": [{"p": [2, 2, 1], "yaw": 0.0}]})";

TEST_F(Cli, GenerateIsByteIdenticalAndHasFifteenComponents) {
  ASSERT_EQ(Run("generate --config 5 --seed 3 --out " + P("a.json")).status, 0);
  ASSERT_EQ(Run("generate --config 5 --seed 3 --out " + P("b.json")).status, 0);
  EXPECT_EQ(Slurp(P("a.json")), Slurp(P("b.json")));
  const auto j = nlohmann::json::parse(Slurp(P("a.json")));
  EXPECT_EQ(j["format"], "asip-scene/1");
  EXPECT_EQ(j["walls"].size(), 15u);
  ASSERT_EQ(Run("generate --config 5 --seed 4 --out " + P("c.json")).status, 0);
  EXPECT_NE(Slurp(P("a.json")), Slurp(P("c.json")));
}

TEST_F(Cli, EvaluateAHandMadePlan) {
  Write("room.json", kRoom);
  Write("plan.json", kPlan);
  const Result r = Run("evaluate " + P("room.json") + " " + P("plan.json") + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["coverage"].get<double>(), 0.2375, 1e-9);
  EXPECT_DOUBLE_EQ(j["length_m"].get<double>(), 0.0);
  const Result text = Run("evaluate " + P("room.json") + " " + P("plan.json"));
  EXPECT_NE(text.out.find("coverage            23.75 %"), std::string::npos) << text.out;
}

TEST_F(Cli, EvaluateHonoursTheConfigCamera) {
  Write("room.json", kRoom);
  Write("plan.json", kPlan);
  // A 45-degree camera sees 2 * 2 tan(22.5 deg) = 1.657 m: 16 columns of 0.1 m, 3.2 of 32 m^2.
  Write("cam.json", R"({"camera": {"hfov_deg": 45.0}})");
  const Result r = Run("evaluate " + P("room.json") + " " + P("plan.json") + " --json --config " +
                       P("cam.json"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NEAR(nlohmann::json::parse(r.out)["coverage"].get<double>(), 16 * 0.2 / 32, 1e-9);
}

TEST_F(Cli, BadScenesGiveOneLineAndStatusTwo) {
  Write("plan.json", kPlan);
  Write("empty.json", "");
  ExpectError(Run("evaluate " + P("empty.json") + " " + P("plan.json")), "empty.json: empty file");
  Write("bad.json", R"({"format": "asip-scene/1", "boundary": [[0,0],[4,0],[4,4],[0,4]],
    "walls": [{"points": [[1,1],[2,1]], "thickness": -1}]})");
  ExpectError(Run("evaluate " + P("bad.json") + " " + P("plan.json")),
              "bad.json: walls[0].thickness: negative thickness -1");
  ExpectError(Run("render " + P("bad.json") + " --out " + P("x.svg")), "negative thickness");
  EXPECT_FALSE(fs::exists(P("x.svg")));
  ExpectError(Run("evaluate " + P("missing.json") + " " + P("plan.json")),
              "missing.json: no such file");
  ExpectError(Run("evaluate " + dir_.path().string() + " " + P("plan.json")), "is a directory");
}

TEST_F(Cli, EveryKindOfBadSceneFailsCleanlyInEveryCommand) {
  const std::string head = R"({"format": "asip-scene/1", )";
  const std::vector<std::pair<std::string, std::string>> scenes = {
      {R"({"format": "asip-scene/1"})", "boundary: missing required key"},
      {head + R"("wall_height": "high", "boundary": [[0,0],[4,0],[4,4]]})",
       "wall_height: expected a number, got a string"},
      {head + R"("boundary": [[0,0],[4,0],[4,NaN]]})", "boundary[2]: not a finite number"},
      {head + R"("boundary": [[0,0],[4,0]]})", "boundary: polygon has 2 distinct points"},
      {head + R"("boundary": [[0,0],[4,0],[4,4],[0,4]], "walls": [{"points": [[1,1],[1,1]]}]})",
       "walls[0].points: zero-length wall"},
      {head + R"("boundary": [[0,0],[4,4],[4,0],[0,4]]})", "boundary: self-intersecting"},
      {head + R"("boundary": [[0,0],[4,0],[4,4],[0,4]], "walls": [{"points": [[1,1],[9,1]]}]})",
       "walls[0].points[1]: outside the boundary"},
      {head + R"("boundary": [[0,0],[4,0],[4,4],[0,4]],
         "walls": [{"points": [[1,1],[2,1]], "thickness": -0.2}]})",
       "walls[0].thickness: negative thickness"},
      {"", "empty file"},
      {"not json at all", "line 1, column 1: not valid JSON"},
  };
  Write("plan.json", kPlan);
  for (size_t i = 0; i < scenes.size(); ++i) {
    const std::string name = "bad" + std::to_string(i) + ".json";
    Write(name, scenes[i].first);
    ExpectError(Run("evaluate " + P(name) + " " + P("plan.json")), name + ": " + scenes[i].second);
    ExpectError(Run("render " + P(name) + " --out " + P("out.svg")), scenes[i].second);
    ExpectError(Run("plan " + P(name) + " --out " + P("out.json")), scenes[i].second);
    EXPECT_FALSE(fs::exists(P("out.svg")));
    EXPECT_FALSE(fs::exists(P("out.json")));
  }
  // Nothing but the inputs was left in the folder (no temporary files either).
  for (const auto& e : fs::directory_iterator(dir_.path())) {
    const std::string f = e.path().filename().string();
    EXPECT_TRUE(f.rfind("bad", 0) == 0 || f == "plan.json" || f.rfind("std", 0) == 0) << f;
  }
}

TEST_F(Cli, BadPlansGiveOneLineAndStatusTwo) {
  Write("room.json", kRoom);
  Write("p1.json", R"({"format": "asip-plan/1", "viewpoints": [{"p": [2, 2], "yaw": 0}]})");
  ExpectError(Run("evaluate " + P("room.json") + " " + P("p1.json")),
              "p1.json: viewpoints[0].p: expected [x, y, z]");
  Write("p2.json", R"({"format": "asip-plan/1", "viewpoints": [{"p": [2, 2, 1]}]})");
  ExpectError(Run("evaluate " + P("room.json") + " " + P("p2.json")),
              "p2.json: viewpoints[0].yaw: missing required key");
  Write("r1.json", R"({"format": "asip-run/1", "trajectory": [{"t": 1, "p": [2,2,1], "yaw": 0},
    {"t": 0.5, "p": [2,2,1], "yaw": 0}]})");
  ExpectError(Run("evaluate " + P("room.json") + " " + P("r1.json")),
              "r1.json: trajectory[1].t: time goes backwards");
  Write("p3.json", R"({"format": "asip-plan/1", "settings": {"camera": {"hfov_deg": 500}},
    "viewpoints": []})");
  ExpectError(Run("evaluate " + P("room.json") + " " + P("p3.json")),
              "p3.json: settings.camera.hfov_deg: 500 is outside [0.001, 170]");
}

TEST_F(Cli, EvaluateStrictRefusesAFakedPathAndTheCameraIsTheUsersChoice) {
  Write("room.json", kRoom);
  // A one-point path that never reaches the second viewpoint: listed, and --strict exits 1.
  Write("fake.json", R"({"format": "asip-plan/1", "path": [[2, 2, 1]],
    "viewpoints": [{"p": [2, 2, 1], "yaw": 0.0}, {"p": [3, 3, 1], "yaw": 0.0}]})");
  Result r = Run("evaluate " + P("room.json") + " " + P("fake.json"));
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("viewpoint_not_passed: viewpoints[1] (id 1)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("camera              HFOV 87 x VFOV 58 deg"), std::string::npos) << r.out;
  r = Run("evaluate " + P("room.json") + " " + P("fake.json") + " --strict");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("fake.json: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(" (--strict)"), std::string::npos) << r.err;
  // Physically meaningless cameras are refused, from a --camera file as from settings.
  const std::pair<const char*, const char*> bad[] = {
      {R"({"hfov_deg": 179})", "hfov_deg: 179 is outside [0.001, 170]"},
      {R"({"range_max_m": 10000})", "range_max_m: 10000 is outside [0.001, 50]"},
      {R"({"max_incidence_deg": 90})",
       "max_incidence_deg: 90 is not below 90 (a ray along the face sees nothing)"},
      {R"({"range_min_m": -1})", "range_min_m: -1 is outside [0, 50]"},
  };
  Write("plan.json", kPlan);
  for (const auto& [text, error] : bad) {
    Write("cam.json", text);
    ExpectError(
        Run("evaluate " + P("room.json") + " " + P("plan.json") + " --camera " + P("cam.json")),
        "cam.json: " + std::string(error));
  }
  // A camera of the user's choosing replaces the recorded one: a narrower one sees less.
  r = Run("evaluate " + P("room.json") + " " + P("plan.json") + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const double wide = nlohmann::json::parse(r.out)["coverage"].get<double>();
  Write("cam.json", R"({"hfov_deg": 30})");
  r = Run("evaluate " + P("room.json") + " " + P("plan.json") + " --json --camera " +
          P("cam.json"));
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["camera"]["hfov_deg"], 30.0);
  EXPECT_LT(j["coverage"].get<double>(), wide);
  // kPlan has no path and its one viewpoint is not the room's start.
  EXPECT_EQ(j["violations"]["count"], 1);
  EXPECT_EQ(j["violations"]["by_kind"]["path_start"], 1);
}

TEST_F(Cli, BadFlagsGiveOneLineAndStatusTwo) {
  ExpectError(Run("generate --config 7 --seed 1 --out " + P("g.json")),
              "--config: 7 is not one of 1..5");
  EXPECT_FALSE(fs::exists(P("g.json")));
  ExpectError(Run("generate --config 5 --bogus --out " + P("g.json")), "--bogus");
  ExpectError(Run("generate --config five --out " + P("g.json")), "five");
  ExpectError(Run("generate --config 1 --out " + P("no/such/dir/g.json")), "does not exist");
  ExpectError(Run("frobnicate"),
              "unknown subcommand 'frobnicate' (one of: generate, plan, evaluate, simulate, "
              "inspect, detect, render, import, import-bag, export, bench, demo)");
  ExpectError(Run(""), "subcommand is required");
  Write("room.json", kRoom);
  ExpectError(Run("render " + P("room.json") + " --out " + P("x.pdf")),
              "unsupported figure format '.pdf'");
  EXPECT_FALSE(fs::exists(P("x.pdf")));
}

TEST_F(Cli, HelpExitsZero) {
  const Result r = Run("--help");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("generate"), std::string::npos);
  EXPECT_EQ(Run("evaluate --help").status, 0);
}

TEST_F(Cli, RenderDrawsAPlanWithLegendAndScale) {
  Write("room.json", kRoom);
  Write("plan.json", kPlan);
  const Result r = Run("render " + P("room.json") + " " + P("plan.json") + " --out " + P("f.svg"));
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string svg = Slurp(P("f.svg"));
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  for (const char* s : {"target face, seen", "target face, unseen", "viewpoint and yaw", "x [m]",
                        "y [m]", "coverage 23.75 %", " m</text>", "</svg>"}) {
    EXPECT_NE(svg.find(s), std::string::npos) << s;
  }
}

TEST_F(Cli, ImportRosMapAndDxfThenExport) {
  const std::string data = ASIP_TEST_DATA_DIR;
  Result r = Run("import " + data + "/ros_room.yaml --min-passage 0.3 --out " + P("room.json"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("2 footprints"), std::string::npos) << r.out;
  EXPECT_EQ(nlohmann::json::parse(Slurp(P("room.json")))["format"], "asip-scene/1");
  r = Run("import " + data + "/room_r12.dxf --wall-height 2.5 --out " + P("r12.json"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(Slurp(P("r12.json")))["wall_height"], 2.5);
  Write("plan.json", kPlan);
  r = Run("export " + P("plan.json") + " --format qgc --origin 47.4,8.5,400 --out " + P("m.plan"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(Slurp(P("m.plan")))["fileType"], "Plan");
  ASSERT_EQ(Run("export " + P("plan.json") + " --format csv --out " + P("v.csv")).status, 0);
  EXPECT_EQ(Slurp(P("v.csv")), "id,x,y,z,yaw\n0,2.000,2.000,1.000,0.000000\n");
  ASSERT_EQ(Run("export " + P("plan.json") + " --format ply --scene " + P("r12.json") + " --out " +
                P("c.ply"))
                .status,
            0);
  EXPECT_EQ(Slurp(P("c.ply")).rfind("ply\nformat ascii 1.0\n", 0), 0u);
  ASSERT_EQ(Run("render " + P("r12.json") + " " + P("plan.json") + " --out " + P("f.png")).status,
            0);
  EXPECT_EQ(Slurp(P("f.png")).substr(1, 3), "PNG");
}

TEST_F(Cli, ImportAndExportErrorsGiveOneLineAndNoFile) {
  Write("bad.yaml", "image: x.pgm\nresolution: -2\norigin: [0, 0, 0]\n");
  ExpectError(Run("import " + P("bad.yaml") + " --out " + P("s.json")),
              "bad.yaml: line 2: resolution: must be positive, got -2");
  Write("notes.txt", "hello");
  ExpectError(Run("import " + P("notes.txt") + " --out " + P("s.json")),
              "notes.txt: unknown input type '.txt'");
  Write("open.dxf",
        "  0\nSECTION\n  2\nENTITIES\n  0\nLINE\n  8\n0\n 10\n0\n 20\n0\n 11\n5\n"
        " 21\n0\n  0\nENDSEC\n  0\nEOF\n");
  ExpectError(Run("import " + P("open.dxf") + " --out " + P("s.json")),
              "open.dxf: no closed outline to use as the boundary (1 open chains)");
  ExpectError(Run("import " + P("open.dxf") + " --units parsec --out " + P("s.json")),
              "--units: 'parsec' is not one of m, mm, cm, in, ft");
  ExpectError(Run("import " + std::string(ASIP_TEST_DATA_DIR) + "/room_r12.dxf --start 1,x " +
                  "--out " + P("s.json")),
              "--start: 'x' is not a number");
  EXPECT_FALSE(fs::exists(P("s.json")));
  Write("plan.json", kPlan);
  ExpectError(Run("export " + P("plan.json") + " --format qgc --out " + P("m.plan")),
              "--origin: required for --format qgc");
  ExpectError(Run("export " + P("plan.json") + " --format qgc --origin 47,8 --out " + P("m.plan")),
              "--origin: expected LAT,LON,ALT");
  ExpectError(Run("export " + P("plan.json") + " --format ply --out " + P("m.ply")),
              "--scene: required for --format ply");
  ExpectError(Run("export " + P("plan.json") + " --format kml --out " + P("m.kml")), "kml");
  EXPECT_FALSE(fs::exists(P("m.plan")));
  EXPECT_FALSE(fs::exists(P("m.ply")));
}

TEST_F(Cli, DemoWritesItsFiles) {
  const Result r = Run("demo --out " + P("demo"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("asip demo"), std::string::npos);
  EXPECT_TRUE(fs::exists(P("demo/scene.json")));
  EXPECT_TRUE(fs::exists(P("demo/scene.svg")));
  EXPECT_TRUE(fs::exists(P("demo/plan.json")));
  EXPECT_TRUE(fs::exists(P("demo/plan.svg")));
  EXPECT_TRUE(fs::exists(P("demo/run.json")));
  EXPECT_TRUE(fs::exists(P("demo/run.svg")));
  EXPECT_EQ(fs::exists(P("demo/view.html")), asip::viewer_assets::Embedded());
  for (const char* f :
       {"defects.json", "inspection.json", "report.html", "cloud.ply", "mesh.ply"}) {
    EXPECT_TRUE(fs::exists(P("demo/inspection/") + f)) << f;
  }
  EXPECT_FALSE(fs::exists(P("demo/inspection/frame_0000.png")));  // no frame images
  EXPECT_EQ(fs::exists(P("demo/inspection/viewer.html")), asip::viewer_assets::Embedded());
  EXPECT_NE(r.out.find("against the scene's 10 cracks"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(" 0 collisions"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("coverage       "), std::string::npos);
}

}  // namespace
