// The occlusion benchmark: drawn scenarios are valid (the box clear of every solid and of the
// window's viewpoints, a non-trivial occluded region), reproducible, and flown in every mode;
// its figures fly the benchmark's nominal and adaptive flights again.
#include "harness/bench_occlusion.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "harness/occlusion_figures.h"
#include "testing/files.h"
#include "world/solids.h"

namespace asip {
namespace {

TEST(OcclusionBench, ScenariosAreValidAndFlownInEveryMode) {
  OcclusionBenchOptions o;
  o.scenarios = 2;
  o.window = 1;
  o.seed = 3;
  o.configs = {1};
  const OcclusionBenchReport r = RunOcclusionBench(o);
  ASSERT_EQ(r.scenarios.size(), 2u);
  EXPECT_EQ(r.attempts, 2 + r.excluded);
  EXPECT_EQ(r.excluded, r.excluded_overlap + r.excluded_nothing + r.excluded_viewpoint);
  for (const OcclusionScenario& s : r.scenarios) {
    EXPECT_FALSE(s.crashed) << s.error;
    EXPECT_EQ(s.config, 1);
    EXPECT_GE(s.occluded_area_m2, o.min_occluded_area_m2);
    const OcclusionSetup setup = BuildOcclusionSetup(o, s);
    ASSERT_EQ(setup.truth.obstacles.size(), 1u);
    EXPECT_LE(setup.window.viewpoints.size(), 3u);
    const Solids solids(setup.truth);
    const Box& b = s.box;
    for (const Vec2& q : {Vec2(b.min.x(), b.min.y()), Vec2(b.max.x(), b.max.y()),
                          Vec2(b.min.x(), b.max.y()), Vec2(b.max.x(), b.min.y())}) {
      EXPECT_FALSE(solids.InsideSolid(q));
    }
    ASSERT_EQ(s.flights.size(), OcclusionModes().size());
    for (const OcclusionFlight& f : s.flights) {
      EXPECT_EQ(f.collisions, 0);
      EXPECT_GE(f.occluded_region_coverage, 0.0);
      EXPECT_LE(f.occluded_region_coverage, 1.0);
      EXPECT_GT(f.window_coverage, 0.0);
    }
  }
  // The same seed draws the same scenarios.
  o.scenarios = 1;
  const OcclusionBenchReport again = RunOcclusionBench(o);
  EXPECT_EQ(again.scenarios[0].scene_seed, r.scenarios[0].scene_seed);
  EXPECT_EQ(again.scenarios[0].viewpoint, r.scenarios[0].viewpoint);
  EXPECT_EQ(again.scenarios[0].box.min, r.scenarios[0].box.min);
  EXPECT_DOUBLE_EQ(again.scenarios[0].flights[1].occluded_region_coverage,
                   r.scenarios[0].flights[1].occluded_region_coverage);
}

TEST(OcclusionBench, RejectsBadOptions) {
  OcclusionBenchOptions o;
  o.scenarios = 0;
  EXPECT_THROW(RunOcclusionBench(o), std::invalid_argument);
  o = {};
  o.box_side_min_m = 3.0;  // above the max
  EXPECT_THROW(RunOcclusionBench(o), std::invalid_argument);
}

TEST(OcclusionBench, FiguresShowTheNominalAndAdaptiveFlights) {
  OcclusionBenchOptions o;
  o.scenarios = 1;
  o.window = 1;
  o.seed = 3;
  o.configs = {1};
  const OcclusionBenchReport r = RunOcclusionBench(o);
  ASSERT_EQ(r.scenarios.size(), 1u);
  const OcclusionScenario& s = r.scenarios[0];
  ASSERT_FALSE(s.crashed) << s.error;
  const test::TempDir dir("asip_occlusion_figures");
  const std::string out = dir.File("figures");  // made by the call
  const std::vector<std::string> written = WriteOcclusionFigures(o, s, out);
  EXPECT_EQ(written, (std::vector<std::string>{
                         out + "/occlusion_nominal.svg", out + "/occlusion_nominal.png",
                         out + "/occlusion_adaptive.svg", out + "/occlusion_adaptive.png"}));
  // The same flights as the benchmark's nominal (mode 0) and adaptive yaw (mode 1) ones.
  for (size_t mode : {0u, 1u}) {
    const std::string name = mode == 0 ? "nominal" : "adaptive";
    const std::string svg = test::Slurp(out + "/occlusion_" + name + ".svg");
    EXPECT_NE(
        svg.find(fmt::format("occlusion scenario 0: {} view angle, occluded region {:.0f} % seen",
                             name, 100 * s.flights[mode].occluded_region_coverage)),
        std::string::npos)
        << name;
    EXPECT_EQ(test::Slurp(out + "/occlusion_" + name + ".png").substr(0, 4), "\x89PNG") << name;
  }
}

}  // namespace
}  // namespace asip
