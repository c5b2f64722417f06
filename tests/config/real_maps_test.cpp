// The nav2 maps of the shared data imported and planned with a plan config: every imported
// map plans to at least 99 % coverage of its targets (skipped when the shared data is absent).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "config/plan_options_json.h"
#include "formats/ros_map.h"
#include "global/planner.h"

namespace asip {
namespace {

namespace fs = std::filesystem;

// The three real maps: import, plan, coverage of the imported targets.
struct RealMap {
  const char* name;
  double uav_radius_m;  // tb3_sandbox is a TurtleBot arena: 0.65 m between its pillars
  double margin_m;
};

class RealMaps : public ::testing::TestWithParam<RealMap> {};

TEST_P(RealMaps, ImportAndPlanToNinetyNinePercent) {
  const std::string path = std::string(ASIP_SHARED_DATA_DIR) + "/maps/" + GetParam().name + ".yaml";
  if (!fs::exists(path)) GTEST_SKIP() << "no shared data at " << path;
  RosMapImportReport r;
  const Scene s = ImportRosMap(path, {}, &r);
  EXPECT_NO_THROW(ValidateScene(s));
  EXPECT_GE(s.walls.size(), 9u);
  EXPECT_EQ(r.dropped_holes, 0);
  const nlohmann::ordered_json config = {
      {"uav", {{"radius_m", GetParam().uav_radius_m}, {"margin_m", GetParam().margin_m}}}};
  const GlobalPlanOptions o = PlanOptionsFromJson(config, "config");
  const Plan plan = PlanScene(s, "asip", o);
  EXPECT_GE(plan.metrics["coverage"].get<double>(), 0.99) << GetParam().name;
}

INSTANTIATE_TEST_SUITE_P(Nav2, RealMaps,
                         ::testing::Values(RealMap{"depot", 0.3, 0.1},
                                           RealMap{"warehouse", 0.3, 0.1},
                                           RealMap{"tb3_sandbox", 0.1, 0.05}),
                         [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace asip
