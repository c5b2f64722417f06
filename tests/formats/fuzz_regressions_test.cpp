// Inputs that libFuzzer found (tests/data/fuzz_regressions/<target>/) and the fuzzers' seed
// corpora (fuzz/corpus/<target>/), run through the same loaders as the fuzz targets: each must
// load or be refused with a one-line InputError naming the file; nothing else may escape.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <functional>

#include "formats/dxf_import.h"
#include "formats/json_util.h"
#include "formats/plan_json.h"
#include "formats/ros_map.h"
#include "formats/scene_json.h"
#include "testing/files.h"

namespace asip {
namespace {

namespace fs = std::filesystem;

using asip::test::Slurp;

// The files of a target in the regression folder and in the seed corpus.
std::vector<fs::path> InputsOf(const std::string& target) {
  std::vector<fs::path> files;
  const fs::path data(ASIP_TEST_DATA_DIR);
  for (const fs::path& dir :
       {data / "fuzz_regressions" / target, data / ".." / ".." / "fuzz" / "corpus" / target}) {
    if (!fs::is_directory(dir)) continue;
    for (const auto& e : fs::directory_iterator(dir)) {
      if (e.is_regular_file()) files.push_back(e.path());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

class FuzzInputs : public ::testing::TestWithParam<std::string> {
 protected:
  // Loads `file` with `load`, which reads the file written at `path`; an InputError must be
  // one line starting with one of `names`.
  void Expect(const fs::path& file, const std::function<void()>& load,
              const std::vector<std::string>& names) {
    SCOPED_TRACE(file.string());
    try {
      load();
    } catch (const InputError& e) {
      const std::string msg = e.what();
      EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
      bool named = false;
      for (const std::string& n : names) named = named || msg.rfind(n + ": ", 0) == 0;
      EXPECT_TRUE(named) << msg;
    } catch (const std::exception& e) {
      ADD_FAILURE() << "not an InputError: " << e.what();
    }
  }
  const test::TempDir dir_{"asip_fuzzreg_" + GetParam()};
};

TEST_P(FuzzInputs, LoadOrOneLineInputError) {
  const std::string target = GetParam();
  const std::vector<fs::path> files = InputsOf(target);
  ASSERT_FALSE(files.empty()) << "no inputs for " << target;
  for (const fs::path& f : files) {
    const std::string bytes = Slurp(f);
    if (target == "scene_json") {
      Expect(f, [&] { SceneFromJsonText(bytes, "fuzz.json"); }, {"fuzz.json"});
    } else if (target == "plan_json") {
      Expect(f, [&] { PlanOrRunFromJsonText(bytes, "fuzz.json"); }, {"fuzz.json"});
    } else if (target == "ros_map") {
      // As in fuzz/ros_map_fuzz.cpp: the YAML, a NUL byte, the image.
      const size_t nul = bytes.find('\0');
      dir_.Write("map.pgm", nul == std::string::npos ? "" : bytes.substr(nul + 1));
      const std::string yaml = dir_.Write("map.yaml", bytes.substr(0, nul));
      std::string image = yaml;
      try {
        image = Printable(ParseRosMapYaml(bytes.substr(0, nul), yaml).image, 4096);
      } catch (const InputError&) {
      }
      Expect(f, [&] { ImportRosMap(yaml); }, {yaml, image});
    } else {
      const std::string path = dir_.Write("plan.dxf", bytes);
      Expect(f, [&] { ImportDxf(path); }, {path});
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Targets, FuzzInputs,
                         ::testing::Values("scene_json", "plan_json", "ros_map", "dxf"));

}  // namespace
}  // namespace asip
