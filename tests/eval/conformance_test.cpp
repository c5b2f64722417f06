// One conformance suite that every global planning method of PlannerMethods() runs: coverage,
// a collision-free path through the viewpoints in order, free viewpoints, and metrics that the
// independent evaluator recomputes the same.
#include <gtest/gtest.h>

#include <cctype>
#include <string>

#include "eval/evaluate.h"
#include "global/planner.h"
#include "testing/scenes.h"
#include "world/solids.h"

namespace asip {
namespace {

struct Case {
  int config;
  uint64_t seed;
};

class Conformance : public ::testing::TestWithParam<std::string> {};

TEST_P(Conformance, PlansAreCoveringCollisionFreeAndRecomputeTheSame) {
  const std::string method = GetParam();
  const GlobalPlanOptions options;
  const double radius = options.common.uav.radius_m;
  for (const Case c : {Case{1, 1}, Case{4, 1}, Case{5, 1}}) {
    const Scene scene = test::GeneratedScene(c.config, c.seed);
    const Plan plan = PlanScene(scene, method, options);
    const std::string where = method + " on config " + std::to_string(c.config);
    EXPECT_EQ(plan.method, method);
    EXPECT_TRUE(plan.settings.contains(method)) << where;
    // asip-paper places no gap viewpoints, so the cells its patterns miss stay unseen.
    const double floor = method == "asip-paper" ? 0.98 : 0.99;
    EXPECT_GE(plan.metrics["coverage"].get<double>(), floor) << where;
    ASSERT_FALSE(plan.viewpoints.empty()) << where;

    // Viewpoints in free space, below the wall top.
    const Solids solids(scene);
    for (const Viewpoint& v : plan.viewpoints) {
      EXPECT_FALSE(solids.InsideSolid(Xy(v.p))) << where;
      EXPECT_GE(solids.Clearance(Xy(v.p)), radius - 1e-6) << where << " at " << v.p.transpose();
      EXPECT_GE(v.p.z(), 0.0);
      EXPECT_LE(v.p.z(), scene.wall_height);
    }

    // The path leaves the start, passes every viewpoint in order and keeps the UAV radius
    // from every wall, sampled every 5 cm.
    ASSERT_FALSE(plan.path.empty());
    EXPECT_EQ(plan.path.front(), StartOf(scene)) << where;
    size_t next = 0;
    for (size_t i = 0; i < plan.path.size(); ++i) {
      if (next < plan.viewpoints.size() && (plan.path[i] - plan.viewpoints[next].p).norm() < 1e-9) {
        ++next;
      }
      if (i == 0) continue;
      const Vec3 &a = plan.path[i - 1], &b = plan.path[i];
      const int steps = static_cast<int>((b - a).norm() / 0.05) + 1;
      for (int k = 0; k <= steps; ++k) {
        const Vec2 p = Xy(a + (b - a) * (static_cast<double>(k) / steps));
        ASSERT_FALSE(solids.InsideSolid(p)) << where << " at " << p.transpose();
        ASSERT_GE(solids.Clearance(p), radius - 1e-6) << where << " at " << p.transpose();
      }
    }
    EXPECT_EQ(next, plan.viewpoints.size()) << where << ": the path misses viewpoints";

    // Clusters list every viewpoint once, in visiting order.
    size_t id = 0;
    for (const ClusterInfo& cl : plan.clusters) {
      for (int v : cl.viewpoints) EXPECT_EQ(v, static_cast<int>(id++)) << where;
    }
    EXPECT_EQ(id, plan.viewpoints.size()) << where;

    // The evaluator, reading only the scene and the plan, agrees with the plan's metrics.
    const EvalOptions eo = EvalOptionsFromSettings(plan.settings);
    const PlanMetrics m = EvaluatePlan(scene, plan, eo);
    EXPECT_NEAR(m.coverage, plan.metrics["coverage"].get<double>(), 1e-9) << where;
    EXPECT_NEAR(m.length_m, plan.metrics["length_m"].get<double>(), 1e-6) << where;
    EXPECT_NEAR(m.mean_abs_dyaw_rad, plan.metrics["mean_abs_dyaw_rad"].get<double>(), 1e-9)
        << where;
    EXPECT_EQ(m.n_viewpoints, plan.metrics["n_viewpoints"].get<int>()) << where;
    EXPECT_NEAR(m.flight_time_s, plan.metrics["flight_time_s"].get<double>(), 1e-9) << where;
    // The evaluator's own path checks (what --strict refuses) find nothing.
    for (const Violation& v : m.violations)
      ADD_FAILURE() << where << ": " << v.kind << ": " << v.detail;
  }
}

INSTANTIATE_TEST_SUITE_P(EveryMethod, Conformance, ::testing::ValuesIn(PlannerMethods()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           std::string name;
                           for (char ch : info.param)
                             name += std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
                           return name;
                         });

}  // namespace
}  // namespace asip
