// The bad-input catalogue: every kind of broken scene, plan, run, ROS map, DXF file
// and command line, run through the built program. Each case must give exactly one line on
// stderr, naming the file (or flag) and the place, the exact text below, exit status 2, and
// leave nothing in the output folder: no output file, no temporary file.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "testing/files.h"

namespace {

namespace fs = std::filesystem;

using asip::test::Slurp;

void Write(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

// Replaces every {in} and {out} by the case's input and output folders.
std::string Expand(std::string s, const fs::path& in, const fs::path& out) {
  for (const auto& [key, value] : {std::pair{std::string("{in}"), in.string()},
                                   std::pair{std::string("{out}"), out.string()}}) {
    for (size_t at = s.find(key); at != std::string::npos; at = s.find(key, at + value.size())) {
      s.replace(at, key.size(), value);
    }
  }
  return s;
}

struct BadInput {
  using Files = std::vector<std::pair<std::string, std::string>>;
  BadInput(std::string name_, std::string args_, std::string expected_, Files files_ = {},
           std::function<void(const fs::path&)> setup_ = {}, double max_seconds_ = 60)
      : name(std::move(name_)),
        args(std::move(args_)),
        expected(std::move(expected_)),
        files(std::move(files_)),
        setup(std::move(setup_)),
        max_seconds(max_seconds_) {}
  std::string name;      ///< gtest name
  std::string args;      ///< asip arguments, with {in} and {out}
  std::string expected;  ///< the whole stderr line after "asip: ", with {in} and {out}
  /// Input files written to {in} (name, content); content "<dir>" makes a folder.
  std::vector<std::pair<std::string, std::string>> files;
  std::function<void(const fs::path& in)> setup;  ///< extra set-up (large files)
  double max_seconds = 60;                        ///< the refusal must come this quickly
};

void PrintTo(const BadInput& c, std::ostream* os) { *os << c.name; }

const char* kRoom = R"({"format": "asip-scene/1", "wall_height": 2.0,
  "boundary": [[0,0],[4,0],[4,4],[0,4]]})";
const char* kPlan = R"({"format": "asip-plan/1", "viewpoints": [{"p": [2, 2, 1], "yaw": 0.0}]})";
const std::string kScene = R"({"format": "asip-scene/1", )";
const std::string kVp = R"({"format": "asip-plan/1", "viewpoints": )";
const std::string kYaml = "image: map.pgm\nresolution: 0.1\norigin: [0, 0, 0]\n";
// A 20 x 16 px room: a free 18 x 14 px interior inside a one-pixel occupied ring.
const std::string kPgm = [] {
  std::string px(20 * 16, '\xfe');  // free
  for (int i = 0; i < 20; ++i) px[i] = px[15 * 20 + i] = '\0';
  for (int r = 0; r < 16; ++r) px[r * 20] = px[r * 20 + 19] = '\0';
  return "P5\n20 16\n255\n" + px;
}();

// PNG signature and the start of the IHDR chunk (length 13, "IHDR").
const std::string kPngHead = std::string("\x89PNG\r\n\x1a\n\0\0\0\x0dIHDR", 16);

std::string Dxf(const std::string& entities, const std::string& header = "") {
  std::string s;
  if (!header.empty()) s += "  0\nSECTION\n  2\nHEADER\n" + header + "  0\nENDSEC\n";
  return s + "  0\nSECTION\n  2\nENTITIES\n" + entities + "  0\nENDSEC\n  0\nEOF\n";
}
std::string DxfLine(const std::string& x1, const std::string& y1, const std::string& x2,
                    const std::string& y2) {
  return "  0\nLINE\n  8\n0\n 10\n" + x1 + "\n 20\n" + y1 + "\n 11\n" + x2 + "\n 21\n" + y2 + "\n";
}

std::vector<BadInput> Catalogue() {
  std::vector<BadInput> c;
  const std::string plan_room = "plan {in}/s.json --out {out}/plan.json";
  const auto scene = [&](std::string name, std::string json, std::string expected) {
    c.push_back({std::move(name),
                 plan_room,
                 "{in}/s.json: " + std::move(expected),
                 {{"s.json", std::move(json)}}});
  };
  // ---- scene JSON (asip plan SCENE --out FILE)
  scene("SceneTruncated", kScene + R"("boundary": [[0,0],[4,0],[4,)",
        "line 1, column 56: not valid JSON (file ends early)");
  scene("SceneBoundaryWrongType", kScene + R"("boundary": "square"})",
        "boundary: expected an array, got a string");
  scene("SceneWallHeightWrongType",
        kScene + R"("wall_height": [3], "boundary": [[0,0],[4,0],[4,4]]})",
        "wall_height: expected a number, got an array");
  scene("ScenePointNaN", kScene + R"("boundary": [[0,0],[4,0],[NaN,4]]})",
        "boundary[2]: not a finite number (NaN is not JSON; line 1, column 54)");
  scene("SceneHeightInfinity", kScene + "\"wall_height\": -Infinity,\n\"boundary\": []}",
        "wall_height: not a finite number (-Infinity is not JSON; line 1, column 43)");
  scene("SceneNumberOverflows", kScene + R"("boundary": [[0,0],[4,0],[4,1e999]]})",
        "boundary[2]: not a finite number (1e999 overflows; line 1, column 56)");
  scene("SceneHugeCoordinates", kScene + R"("boundary": [[0,0],[1e300,0],[1e300,1e300]]})",
        "boundary[1]: coordinate 1e+300 m is beyond the limit of 1e+06 m from the origin");
  scene("SceneWallHeightHuge",
        kScene + R"("wall_height": 1e9, "boundary": [[0,0],[4,0],[4,4],[0,4]]})",
        "wall_height: 1e+09 m exceeds the limit of 100 m");
  scene("SceneEmptyBoundary", kScene + R"("boundary": []})",
        "boundary: polygon has 0 distinct points, needs at least 3");
  scene("SceneEmptyWallPoints",
        kScene + R"("boundary": [[0,0],[4,0],[4,4],[0,4]], "walls": [{"points": []}]})",
        "walls[0].points: an open wall needs at least 2 points, got 0");
  scene("SceneBoundaryZeroAreaSpike",
        kScene + R"("boundary": [[0,0],[4,0],[4,2],[6,2],[4,2],[4,4],[0,4]]})",
        "boundary: self-intersecting: edge 1 crosses edge 3");
  scene("SceneStartNotAPoint",
        kScene + R"("boundary": [[0,0],[4,0],[4,4],[0,4]], "start": [1, 1]})",
        "start: expected [x, y, z]");
  scene("SceneUnknownVersion", R"({"format": "asip-scene/2", "boundary": []})",
        "format: unknown format 'asip-scene/2', expected 'asip-scene/1'");
  scene("SceneFormatWithALineBreak", R"({"format": "asip-scene/1\nx", "boundary": []})",
        "format: unknown format 'asip-scene/1\\nx', expected 'asip-scene/1'");
  scene("SceneNegativeHeight",
        kScene + R"("wall_height": -3, "boundary": [[0,0],[4,0],[4,4],[0,4]]})",
        "wall_height: must be positive, got -3");
  scene("SceneBinaryGarbage",
        std::string("\x7f"
                    "ELF\x02\x01\x01\0\0\0",
                    10),
        "line 1, column 1: not valid JSON");
  {
    // 25 km of walls zigzagging inside a 100 m room: over the 20,000 m limit.
    std::string walls = "[";
    for (int i = 0; i < 260; ++i) {
      walls += std::string(i ? "," : "") + "{\"points\": [[" + std::to_string(1 + (i % 98)) +
               ",1],[" + std::to_string(1 + (i % 98)) + ",99]]}";
    }
    scene("SceneTooMuchWall",
          kScene + R"("boundary": [[0,0],[100,0],[100,100],[0,100]], "walls": )" + walls + "]}",
          "walls: 25880 m of walls exceeds the limit of 20000 m");
  }
  c.push_back({"Scene100MB",
               plan_room,
               "{in}/s.json: file is 105 MB, larger than the 64 MB limit",
               {},
               [](const fs::path& in) {
                 // A real 100 MiB scene: a valid head and a long array of walls.
                 std::ofstream out(in / "s.json", std::ios::binary);
                 out << kScene << R"("boundary": [[0,0],[4,0],[4,4],[0,4]], "walls": [)";
                 const std::string wall = R"({"points": [[1,1],[2,2]]},)"
                                          "\n";
                 const std::string block = [&] {
                   std::string b;
                   while (b.size() < (1u << 20)) b += wall;
                   return b;
                 }();
                 for (int i = 0; i < 100; ++i) out << block;
                 out << R"({"points": [[1,1],[2,2]]}]})";
               },
               5.0});
  c.push_back({"SceneIsADirectory",
               plan_room,
               "{in}/s.json: is a directory, not a file",
               {{"s.json", "<dir>"}}});
  c.push_back({"SceneMissing",
               "evaluate {in}/none.json {in}/p.json",
               "{in}/none.json: no such file",
               {{"p.json", kPlan}}});

  // ---- plan and run JSON (asip export PLAN_OR_RUN --format csv --out FILE)
  const auto plan = [&](std::string name, std::string json, std::string expected) {
    c.push_back({std::move(name),
                 "export {in}/p.json --format csv --out {out}/p.csv",
                 "{in}/p.json: " + std::move(expected),
                 {{"p.json", std::move(json)}}});
  };
  plan("PlanTruncated", kVp + R"([{"p": [2, 2, 1], "yaw")",
       "line 1, column 64: not valid JSON (file ends early)");
  plan("PlanViewpointsWrongType", kVp + R"({"p": [2, 2, 1]}})",
       "viewpoints: expected an array, got an object");
  plan("PlanYawNaN", kVp + R"([{"p": [2, 2, 1], "yaw": NaN}]})",
       "viewpoints[0].yaw: not a finite number (NaN is not JSON; line 1, column 66)");
  plan("PlanPositionOverflows", kVp + R"([{"p": [2, 1e400, 1], "yaw": 0}]})",
       "viewpoints[0].p: not a finite number (1e400 overflows; line 1, column 52)");
  plan("PlanKeyWithALineBreak", kVp + "[{\"p\": [2, 2, 1], \"yaw\": 0}], \"seg\\nments\": [{]}",
       "line 1, column 87: not valid JSON in seg\\nments[0]");
  plan("PlanIdNotAnInteger", kVp + R"([{"id": 1.5, "p": [2, 2, 1], "yaw": 0}]})",
       "viewpoints[0].id: expected an integer");
  plan("PlanIdHuge", kVp + R"([{"id": 1e12, "p": [2, 2, 1], "yaw": 0}]})",
       "viewpoints[0].id: expected an integer");
  plan("RunSampleWithoutTime",
       R"({"format": "asip-run/1", "trajectory": [{"p": [2, 2, 1], "yaw": 0}]})",
       "trajectory[0].t: missing required key");
  plan("RunUnknownVersion", R"({"format": "asip-run/7", "trajectory": []})",
       "format: unknown format 'asip-run/7', expected 'asip-plan/1' or 'asip-run/1'");
  plan("RunEmbeddedPlanBad", R"({"format": "asip-run/1", "plan": {"format": "asip-plan/1",
       "viewpoints": [{"p": [1, 2], "yaw": 0}]}, "trajectory": []})",
       "plan.viewpoints[0].p: expected [x, y, z]");
  c.push_back({"PlanCellSizeOutOfRange",
               "evaluate {in}/room.json {in}/p.json",
               "{in}/p.json: settings.cell_size_m: below 0.01 m",
               {{"room.json", kRoom},
                {"p.json", R"({"format": "asip-plan/1", "settings": {"cell_size_m": 0.001},
                   "viewpoints": []})"}}});
  c.push_back({"PlanIsADirectory",
               "export {in}/p.json --format csv --out {out}/p.csv",
               "{in}/p.json: is a directory, not a file",
               {{"p.json", "<dir>"}}});
  c.push_back(
      {"SimulateARunAsPlan",
       "simulate {in}/room.json --plan {in}/r.json --out {out}/run.json",
       "{in}/r.json: format: a run file, expected a plan (asip-plan/1)",
       {{"room.json", kRoom}, {"r.json", R"({"format": "asip-run/1", "trajectory": []})"}}});

  // ---- ROS map_server YAML and image (asip import map.yaml --out FILE)
  const std::string import_map = "import {in}/map.yaml --out {out}/scene.json";
  const auto ros = [&](std::string name, std::string yaml, std::string expected,
                       std::string image = kPgm) {
    c.push_back({std::move(name),
                 import_map,
                 std::move(expected),
                 {{"map.yaml", std::move(yaml)}, {"map.pgm", std::move(image)}}});
  };
  ros("RosImageMissing", "image: none.pgm\nresolution: 0.1\norigin: [0, 0, 0]\n",
      "{in}/map.yaml: image: no such file {in}/none.pgm");
  c.push_back({"RosImageIsADirectory",
               import_map,
               "{in}/map.yaml: image: {in}/map.pgm is a directory, not a file",
               {{"map.yaml", kYaml}, {"map.pgm", "<dir>"}}});
  ros("RosImageTruncated", kYaml,
      "{in}/map.pgm: not an image OpenCV can read: Unexpected end of input stream",
      kPgm.substr(0, 20));
  ros("RosImageNotAnImage", kYaml, "{in}/map.pgm: not a PGM, PNG or BMP image",
      "hello, I am text\n");
  ros("RosImageOtherFormat", kYaml, "{in}/map.pgm: not a PGM, PNG or BMP image",
      "GIF89a\x14\0\x10\0");
  // A PNG whose header promises 100,000 x 100,000 pixels: refused before decoding.
  ros("RosImageHugeHeader", kYaml,
      "{in}/map.pgm: 100000 x 100000 pixels exceeds the limit of 1e+08 pixels and 400 MB decoded",
      kPngHead + std::string("\0\x01\x86\xa0\0\x01\x86\xa0\x08\0\0\0\0", 13));
  // A PNG cut inside its header chunk: libpng's complaint does not reach stderr.
  ros("RosImagePngCutShort", kYaml, "{in}/map.pgm: not an image OpenCV can read",
      kPngHead + std::string("\0\0\0\x14\0\0\0\x10\x08\0\0\0\0\x12\x34", 15));
  ros("RosYamlTruncated", "image: map.pgm\nresolution: 0.1\norigin: [0, 0",
      "{in}/map.yaml: line 3, column 1: not valid YAML (end of sequence flow not found)");
  ros("RosYamlNotAMapping", "- image\n- map.pgm\n",
      "{in}/map.yaml: line 1: expected a map_server mapping (image, resolution, origin, ...)");
  ros("RosResolutionWrongType", "image: map.pgm\nresolution: [0.1]\norigin: [0, 0, 0]\n",
      "{in}/map.yaml: line 2: resolution: expected a number");
  ros("RosResolutionNaN", "image: map.pgm\nresolution: .nan\norigin: [0, 0, 0]\n",
      "{in}/map.yaml: line 2: resolution: not a finite number: .nan");
  ros("RosOriginHuge", "image: map.pgm\nresolution: 0.1\norigin: [1e300, 0, 0]\n",
      "{in}/map.yaml: line 3: origin: 1e+300 m is beyond the limit of 1e+06 m from the origin");
  ros("RosResolutionHuge", "image: map.pgm\nresolution: 1e9\norigin: [0, 0, 0]\n",
      "{in}/map.yaml: imported scene: boundary[0]: coordinate 1.5e+09 m is beyond the limit of "
      "1e+06 m from the origin");
  ros("RosThresholdOutOfRange", kYaml + "occupied_thresh: 7\n",
      "{in}/map.yaml: line 4: occupied_thresh: 7 is outside [0, 1]");
  c.push_back({"RosYamlEmpty", import_map, "{in}/map.yaml: empty file", {{"map.yaml", "\n"}}});

  // ---- DXF (asip import plan.dxf --out FILE)
  const std::string import_dxf = "import {in}/plan.dxf --out {out}/scene.json";
  const auto dxf = [&](std::string name, std::string text, std::string expected) {
    c.push_back({std::move(name),
                 import_dxf,
                 "{in}/plan.dxf: " + std::move(expected),
                 {{"plan.dxf", std::move(text)}}});
  };
  const std::string room = DxfLine("0", "0", "5", "0") + DxfLine("5", "0", "5", "4") +
                           DxfLine("5", "4", "0", "4") + DxfLine("0", "4", "0", "0");
  const std::string room_dxf = Dxf(room);
  dxf("DxfTruncatedInAPair", room_dxf.substr(0, room_dxf.find(" 20\n") + 4),
      "line 11: group code 20 has no value line");
  dxf("DxfTruncatedAfterAnEntity", room_dxf.substr(0, room_dxf.find("  0\nLINE", 40)),
      "line 16: the file ends without 0 / EOF (truncated?)");
  dxf("DxfBinary", std::string("AutoCAD Binary DXF\r\n\x1a\0", 22) + "\x01\x02",
      "binary DXF is not supported (save it as ASCII DXF)");
  dxf("DxfNaNCoordinate", Dxf(DxfLine("0", "0", "nan", "0")),
      "line 14: group code 11 value 'nan' is not a finite number");
  dxf("DxfHugeCoordinate", Dxf(DxfLine("0", "0", "1e300", "0")),
      "line 5: LINE has a coordinate that is not finite or beyond 1e+06 m (nothing else drawable)");
  dxf("DxfHugeRadius", Dxf("  0\nCIRCLE\n  8\n0\n 10\n0\n 20\n0\n 40\n1e9\n"),
      "line 5: CIRCLE radius 1e+09 m exceeds 1000 m (nothing else drawable)");
  dxf("DxfHugeBulgeArc",
      Dxf("  0\nLWPOLYLINE\n  8\n0\n 90\n2\n 70\n0\n 10\n0\n 20\n0\n 42\n0.4\n 10\n900000\n "
          "20\n0\n"),
      "line 5: POLYLINE has a vertex beyond 1e+06 m or an arc longer than 20000 m (nothing else "
      "drawable)");
  {
    // 45 circles of 1,000 m radius: 1.1 million points in 0.25 m chords, beyond the 10^6 a
    // scene may hold; refused while drawing, before any geometry.
    std::string circles;
    for (int i = 0; i < 45; ++i) {
      circles += "  0\nCIRCLE\n  8\n0\n 10\n" + std::to_string(i) + "\n 20\n0\n 40\n1000\n";
    }
    dxf("DxfTooManyPoints", Dxf(circles),
        "the drawing has more than the 1000000 points a scene may hold");
  }
  dxf("DxfNoEntities", Dxf(""),
      "no drawable entities (LINE, LWPOLYLINE, POLYLINE, ARC, CIRCLE) in model space");
  dxf("DxfUnsupportedUnits", Dxf(room, "  9\n$INSUNITS\n 70\n3\n"),
      "$INSUNITS 3 is not supported; give the units (m, mm, cm, in or ft)");
  dxf("DxfNotDxf", "just some text\n",
      "line 1: group code 'just some text' is not an integer (not an ASCII DXF file?)");
  c.push_back({"DxfIsADirectory",
               import_dxf,
               "{in}/plan.dxf: is a directory, not a file",
               {{"plan.dxf", "<dir>"}}});

  // ---- command-line flags
  const auto flag = [&](std::string name, std::string args, std::string expected,
                        std::vector<std::pair<std::string, std::string>> files = {}) {
    c.push_back({std::move(name), std::move(args), std::move(expected), std::move(files)});
  };
  flag("FlagUnknown", plan_room + " --frobnicate",
       "The following argument was not expected: --frobnicate (see asip --help)",
       {{"s.json", kRoom}});
  flag("FlagUnknownMethod", plan_room + " --method rrt",
       "--method: unknown method 'rrt' (one of: asip, asip-paper, flat, fc-style, hcpp-style)",
       {{"s.json", kRoom}});
  flag("FlagMissingOut", "plan {in}/s.json", "--out is required (see asip --help)",
       {{"s.json", kRoom}});
  flag("FlagConfigOutOfRange", "generate --config 0 --out {out}/g.json",
       "--config: 0 is not one of 1..5");
  flag("FlagScaleOutOfRange", "generate --config 1 --scale 0 --out {out}/g.json",
       "--scale: 0 is not in (0, 64]");
  flag("FlagObstaclesOutOfRange", "generate --config 1 --obstacles 5000 --out {out}/g.json",
       "--obstacles: 5000 is not in 0..1000");
  flag("FlagOutIsADirectory", "generate --config 1 --out {out}",
       "{out}: is a directory, cannot write a file there");
  flag("FlagInstancesOutOfRange", "bench global --instances 0",
       "--instances: Value 0 not in range 1 to 1000 (see asip --help)");
  flag("FlagExecutionUnknown", "bench missions --execution stop,fly",
       "--execution: 'stop,fly' is not a list of distinct modes stop, clusters (e.g. "
       "stop,clusters)");
  flag("FlagExecutionRepeated", "bench missions --execution clusters,clusters",
       "--execution: 'clusters,clusters' is not a list of distinct modes stop, clusters (e.g. "
       "stop,clusters)");
  flag("FlagWallHeightNegative", "import {in}/map.yaml --wall-height -1 --out {out}/scene.json",
       "--wall-height: -1 must be positive", {{"map.yaml", kYaml}, {"map.pgm", kPgm}});
  flag("FlagMinPassageNegative", "import {in}/map.yaml --min-passage -0.5 --out {out}/scene.json",
       "--min-passage: -0.5 must not be negative", {{"map.yaml", kYaml}, {"map.pgm", kPgm}});
  flag("FlagJoinNegative", "import {in}/plan.dxf --join -1 --out {out}/scene.json",
       "--join: -1 must not be negative", {{"plan.dxf", Dxf(room)}});
  flag("FlagStartTooManyNumbers", "import {in}/plan.dxf --start 1,2,3,4 --out {out}/scene.json",
       "--start: expected X,Y or X,Y,Z in metres, got '1,2,3,4'", {{"plan.dxf", Dxf(room)}});
  flag("FlagOriginLatitudeOutOfRange",
       "export {in}/p.json --format qgc --origin 95,8,400 --out {out}/m.plan",
       "--origin: latitude 95 is outside [-90, 90]", {{"p.json", kPlan}});
  flag("FlagAcceptanceRadiusZero",
       "export {in}/p.json --format qgc --origin 47,8,400 --acceptance-radius 0 --out {out}/m.plan",
       "--acceptance-radius: 0 must be positive", {{"p.json", kPlan}});
  flag("FlagHoldNegative",
       "export {in}/p.json --format qgc --origin 47,8,400 --hold -2 --out {out}/m.plan",
       "--hold: -2 must not be negative", {{"p.json", kPlan}});
  flag("FlagPlanConfigOutOfRange", plan_room + " --config {in}/cfg.json",
       "{in}/cfg.json: uav.radius_m: -1 is outside [0.01, 5]",
       {{"s.json", kRoom}, {"cfg.json", R"({"uav": {"radius_m": -1}})"}});
  flag("FlagPlanConfigUnknownKey", plan_room + " --config {in}/cfg.json",
       "{in}/cfg.json: uav.radius: unknown key (did you mean 'radius_m'?)",
       {{"s.json", kRoom}, {"cfg.json", R"({"uav": {"radius": 0.4}})"}});
  const std::string simulate_room = "simulate {in}/s.json --out {out}/run.json --sim-config ";
  flag("FlagSimConfigMissing", simulate_room + "{in}/none.json", "{in}/none.json: no such file",
       {{"s.json", kRoom}});
  flag("FlagSimConfigWrongType", simulate_room + "{in}/sim.json",
       "{in}/sim.json: v_max: expected a number, got a string",
       {{"s.json", kRoom}, {"sim.json", R"({"v_max": "fast"})"}});
  flag("FlagSimConfigUnknownKey",
       "bench soak --missions 1 --json {out}/soak.json --sim-config {in}/sim.json",
       "{in}/sim.json: view.planner.min_scor: unknown key (did you mean 'min_score'?)",
       {{"sim.json", R"({"view": {"planner": {"min_scor": 5}}})"}});
  return c;
}

class BadInputCase : public ::testing::TestWithParam<BadInput> {
 protected:
  void SetUp() override {
    fs::create_directories(in_);
    fs::create_directories(out_);
  }
  const asip::test::TempDir root_{"asip_bad_" + GetParam().name};
  const fs::path in_ = root_.path() / "in", out_ = root_.path() / "out";
};

TEST_P(BadInputCase, OneLineStatusTwoNoOutput) {
  const BadInput& c = GetParam();
  for (const auto& [name, content] : c.files) {
    if (content == "<dir>") {
      fs::create_directories(in_ / name);
    } else {
      Write(in_ / name, content);
    }
  }
  if (c.setup) c.setup(in_);
  const fs::path out_txt = root_.File("stdout.txt"), err_txt = root_.File("stderr.txt");
  const std::string cmd = std::string(ASIP_BIN) + " " + Expand(c.args, in_, out_) + " >" +
                          out_txt.string() + " 2>" + err_txt.string() + " </dev/null";
  const auto t0 = std::chrono::steady_clock::now();
  const int raw = std::system(cmd.c_str());
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const std::string err = Slurp(err_txt);
  EXPECT_TRUE(WIFEXITED(raw) && WEXITSTATUS(raw) == 2) << "status " << raw << ": " << err;
  EXPECT_EQ(err, "asip: " + Expand(c.expected, in_, out_) + "\n");
  EXPECT_LT(secs, c.max_seconds);
  std::vector<std::string> left;
  for (const auto& e : fs::directory_iterator(out_)) left.push_back(e.path().filename().string());
  EXPECT_TRUE(left.empty()) << "left in the output folder: " << left.front();
}

INSTANTIATE_TEST_SUITE_P(Catalogue, BadInputCase, ::testing::ValuesIn(Catalogue()),
                         [](const auto& info) { return info.param.name; });

TEST(BadInputCatalogue, HasAtLeastThirtyCasesOverEveryKindOfInput) {
  const std::vector<BadInput> c = Catalogue();
  EXPECT_GE(c.size(), 30u);
  for (const char* kind : {"Scene", "Plan", "Run", "Ros", "Dxf", "Flag"}) {
    EXPECT_TRUE(std::any_of(c.begin(), c.end(), [&](const BadInput& b) {
      return b.name.rfind(kind, 0) == 0;
    })) << kind;
  }
}

}  // namespace
