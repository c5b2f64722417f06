// Bad scenes give one-line errors naming the file and the JSON path (SPEC section 3); good
// scenes round-trip through the writer.
#include "formats/scene_json.h"

#include <gtest/gtest.h>

#include "formats/json_util.h"
#include "testing/errors.h"
#include "testing/files.h"

namespace asip {
namespace {

const char* kGood = R"({
  "format": "asip-scene/1",
  "wall_height": 3.0,
  "boundary": [[0,0],[30,0],[30,20],[0,20]],
  "walls": [
    {"points": [[5,5],[12,5],[12,9]], "closed": false, "thickness": 0.2},
    {"points": [[20,10],[21,10],[21,11],[20,11]], "closed": true}
  ],
  "obstacles": [{"min": [8,2,0], "max": [9,3,1.5]}],
  "start": [1.0, 1.0, 1.0]
})";

std::string ErrorOf(const std::string& text) {
  return test::OneLineErrorText<InputError>([&] { SceneFromJsonText(text, "s.json"); });
}

// kGood with `from` replaced by `to` (which must occur exactly once).
std::string Edit(const std::string& from, const std::string& to) {
  std::string s = kGood;
  const size_t at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  EXPECT_EQ(s.find(from, at + 1), std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

TEST(SceneJson, GoodSceneLoads) {
  const Scene s = SceneFromJsonText(kGood, "s.json");
  EXPECT_EQ(s.walls.size(), 2u);
  EXPECT_TRUE(s.walls[1].closed);
  EXPECT_DOUBLE_EQ(s.walls[0].thickness, 0.2);
  EXPECT_EQ(s.obstacles.size(), 1u);
  EXPECT_TRUE(s.has_start);
}

TEST(SceneJson, RoundTripsThroughTheWriter) {
  const Scene s = SceneFromJsonText(kGood, "s.json");
  const std::string text = SceneToJsonText(s);
  const Scene t = SceneFromJsonText(text, "t.json");
  EXPECT_EQ(SceneToJsonText(t), text);
  EXPECT_EQ(t.walls[0].points[2], Vec2(12, 9));
  EXPECT_EQ(text.find("landing_points"), std::string::npos);  // written only when given
  const Scene l =
      SceneFromJsonText(Edit("\"start\": [1.0, 1.0, 1.0]",
                             "\"start\": [1.0, 1.0, 1.0], \"landing_points\": [[2, 2, 1]]"),
                        "l.json");
  ASSERT_EQ(l.landing_points.size(), 1u);
  EXPECT_EQ(l.landing_points[0], Vec3(2, 2, 1));
  EXPECT_EQ(SceneFromJsonText(SceneToJsonText(l), "m.json").landing_points, l.landing_points);
}

TEST(SceneJson, BadInputMessages) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"", "s.json: line 1, column 1: not valid JSON (file ends early)"},
      {"{\"format\": \"asip-scene/1\",",
       "s.json: line 1, column 27: not valid JSON (file ends early)"},
      {"hello", "s.json: line 1, column 1: not valid JSON"},
      {"[1, 2]", "s.json: (top level): expected an object, got an array"},
      {Edit("\"format\": \"asip-scene/1\",", ""), "s.json: format: missing required key"},
      {Edit("asip-scene/1", "asip-scene/9"),
       "s.json: format: unknown format 'asip-scene/9', expected 'asip-scene/1'"},
      {Edit("\"boundary\": [[0,0],[30,0],[30,20],[0,20]],", ""),
       "s.json: boundary: missing required key"},
      {Edit("\"wall_height\": 3.0", "\"wall_height\": \"3\""),
       "s.json: wall_height: expected a number, got a string"},
      {Edit("[[5,5],[12,5],[12,9]]", "[[5,5],[12,5e400],[12,9]]"),
       "s.json: walls[0].points[1]: not a finite number (5e400 overflows; line 6, column 27)"},
      {Edit("[[5,5],[12,5],[12,9]]", "[[5,5],[12,NaN],[12,9]]"),
       "s.json: walls[0].points[1]: not a finite number (NaN is not JSON; line 6, column 27)"},
      {Edit("[[5,5],[12,5],[12,9]]", "[[5,5],[12],[12,9]]"),
       "s.json: walls[0].points[1]: expected [x, y]"},
      {Edit("[[0,0],[30,0],[30,20],[0,20]]", "[[0,0],[30,0],[0,0]]"),
       "s.json: boundary: polygon has 2 distinct points, needs at least 3"},
      {Edit("[[0,0],[30,0],[30,20],[0,20]]", "[[0,0],[30,0],[60,0]]"),
       "s.json: boundary: self-intersecting: edge 0 crosses edge 2"},
      {Edit("[[0,0],[30,0],[30,20],[0,20]]", "[[0,0],[30,20],[30,0],[0,20]]"),
       "s.json: boundary: self-intersecting: edge 0 crosses edge 2"},
      {Edit("[[5,5],[12,5],[12,9]]", "[[5,5],[5,5]]"), "s.json: walls[0].points: zero-length wall"},
      {Edit("[[5,5],[12,5],[12,9]]", "[[5,5],[12,5],[42,9]]"),
       "s.json: walls[0].points[2]: outside the boundary"},
      {Edit("\"thickness\": 0.2", "\"thickness\": -0.1"),
       "s.json: walls[0].thickness: negative thickness -0.1"},
      {Edit("\"wall_height\": 3.0", "\"wall_height\": 0"),
       "s.json: wall_height: must be positive, got 0"},
      {Edit("\"closed\": true", "\"closed\": 1"),
       "s.json: walls[1].closed: expected true or false, got a number"},
      {Edit("{\"min\": [8,2,0], \"max\": [9,3,1.5]}", "{\"min\": [8,4,0], \"max\": [9,3,1.5]}"),
       "s.json: obstacles[0]: min exceeds max in y (4 > 3)"},
      {Edit("\"start\": [1.0, 1.0, 1.0]", "\"start\": [20.5, 10.5, 1.0]"),
       "s.json: start: not in free space (inside walls[1])"},
      {Edit("\"start\": [1.0, 1.0, 1.0]", "\"start\": [-1.0, 1.0, 1.0]"),
       "s.json: start: not in free space (outside the boundary)"},
      {Edit("[[20,10],[21,10],[21,11],[20,11]]", "[[20,10],[21,10],[21,10]]"),
       "s.json: walls[1].points: polygon has 2 distinct points, needs at least 3"},
      {Edit("\"walls\": [", "\"walls\": {\"a\": 1}, \"x\": ["),
       "s.json: walls: expected an array, got an object"},
      {Edit("\"start\": [1.0, 1.0, 1.0]", "\"start\": [1.0, 1.0, 1.0], \"landing_points\": {}"),
       "s.json: landing_points: expected an array, got an object"},
      {Edit("\"start\": [1.0, 1.0, 1.0]",
            "\"start\": [1.0, 1.0, 1.0], \"landing_points\": [[2, 2, 1], [20.5, 10.5, 1]]"),
       "s.json: landing_points[1]: not in free space (inside walls[1])"},
      {Edit("\"start\": [1.0, 1.0, 1.0]",
            "\"start\": [1.0, 1.0, 1.0], \"landing_points\": [[2, 2, 4]]"),
       "s.json: landing_points[0]: z = 4 is outside [0, wall_height = 3]"},
      {Edit("\"start\": [1.0, 1.0, 1.0]",
            "\"start\": [1.0, 1.0, 1.0], \"landing_points\": [[2, 2]]"),
       "s.json: landing_points[0]: expected [x, y, z]"},
  };
  for (const auto& [text, expected] : cases) EXPECT_EQ(ErrorOf(text), expected);
}

TEST(SceneJson, LimitsAreRefused) {
  const std::string huge =
      Edit("[[0,0],[30,0],[30,20],[0,20]]", "[[0,0],[3000,0],[3000,20],[0,20]]");
  EXPECT_EQ(ErrorOf(huge), "s.json: boundary: extent 3000.0 m exceeds the limit of 1000 m");
}

// What the file system refuses is a FileError; what the bytes hold is an InputError alone.
TEST(SceneJson, FileErrors) {
  EXPECT_EQ(test::ErrorText<FileError>([] { LoadScene("/nonexistent/scene.json"); }),
            "/nonexistent/scene.json: no such file");
  EXPECT_EQ(test::ErrorText<FileError>([] { LoadScene("/tmp"); }),
            "/tmp: is a directory, not a file");
  EXPECT_EQ(test::ErrorText<FileError>([] { SaveScene(Scene{}, "/nonexistent/s.json"); }),
            "/nonexistent/s.json: cannot write: folder /nonexistent does not exist");
  const test::TempDir dir("scene_json_file_errors");
  const std::string empty = dir.Write("empty.json", " \n");
  EXPECT_EQ(test::ErrorText<InputError>([&] { LoadScene(empty); }), empty + ": empty file");
  const auto unless_file_error = [&] {
    try {
      LoadScene(empty);
    } catch (const FileError&) {
      throw;
    } catch (const InputError&) {
    }
  };
  EXPECT_EQ(test::ErrorText<FileError>(unless_file_error), "(no error)");
}

}  // namespace
}  // namespace asip
