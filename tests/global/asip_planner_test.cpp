// The ASIP method end to end on generated scenes: coverage, collision-free paths, clearance
// of viewpoints, clusters that are runs of one segment, and determinism.
#include <gtest/gtest.h>

#include "global/planner.h"
#include "testing/errors.h"
#include "testing/scenes.h"

namespace asip {
namespace {

Plan PlanConfig(int config, uint64_t seed, const std::string& method = "asip") {
  return PlanScene(test::GeneratedScene(config, seed), method, GlobalPlanOptions{});
}

TEST(AsipPlanner, CoversAndStaysClearOnGeneratedScenes) {
  for (int config : {1, 4, 5}) {
    const Scene scene = test::GeneratedScene(config, 11);
    const Plan plan = PlanScene(scene, "asip", GlobalPlanOptions{});
    EXPECT_GE(plan.metrics["coverage"].get<double>(), 0.997) << "config " << config;
    EXPECT_EQ(plan.metrics["unreachable_viewpoints"].get<int>(), 0);
    const Solids solids(scene);
    for (const Viewpoint& v : plan.viewpoints) {
      EXPECT_GE(solids.Clearance(Xy(v.p)), 0.4 - 1e-9);
      EXPECT_GE(v.p.z(), 0.5 - 1e-9);
      EXPECT_LE(v.p.z(), scene.wall_height - 0.5 + 1e-9);
    }
    // The path starts at the take-off, passes every viewpoint and keeps the UAV radius.
    ASSERT_FALSE(plan.path.empty());
    EXPECT_EQ(plan.path.front(), StartOf(scene));
    for (size_t i = 1; i < plan.path.size(); ++i) {
      const Vec3 &a = plan.path[i - 1], &b = plan.path[i];
      const int steps = static_cast<int>((b - a).norm() / 0.05) + 1;
      for (int k = 0; k <= steps; ++k) {
        const Vec2 p = Xy(a + (b - a) * (double(k) / steps));
        ASSERT_GE(solids.Clearance(p), 0.3 - 1e-6)
            << "config " << config << " at " << p.transpose();
      }
    }
    // Clusters are runs of one segment covering every viewpoint in order.
    size_t next = 0;
    for (const ClusterInfo& c : plan.clusters) {
      for (int id : c.viewpoints) {
        ASSERT_EQ(id, static_cast<int>(next++));
        EXPECT_EQ(plan.viewpoints[id].segment, c.segment);
      }
    }
    EXPECT_EQ(next, plan.viewpoints.size());
  }
}

TEST(AsipPlanner, IsDeterministic) {
  Plan a = PlanConfig(3, 5), b = PlanConfig(3, 5);
  ASSERT_EQ(a.viewpoints.size(), b.viewpoints.size());
  for (size_t i = 0; i < a.viewpoints.size(); ++i) {
    EXPECT_EQ(a.viewpoints[i].p, b.viewpoints[i].p);
    EXPECT_EQ(a.viewpoints[i].yaw, b.viewpoints[i].yaw);
  }
  EXPECT_EQ(a.metrics["length_m"], b.metrics["length_m"]);
}

TEST(AsipPlanner, ClusteringLowersYawChangeAgainstFlat) {
  const Plan asip = PlanConfig(5, 2, "asip"), flat = PlanConfig(5, 2, "flat");
  EXPECT_EQ(asip.viewpoints.size(), flat.viewpoints.size());  // same viewpoints
  EXPECT_LT(asip.metrics["mean_abs_dyaw_rad"].get<double>(),
            flat.metrics["mean_abs_dyaw_rad"].get<double>());
  EXPECT_LT(asip.clusters.size(), flat.clusters.size());
}

TEST(AsipPlanner, UnknownMethodIsRefused) {
  const std::string magic =
      test::ErrorText<std::invalid_argument>([] { PlanConfig(1, 1, "magic"); });
  EXPECT_EQ(magic.rfind("unknown method 'magic' (one of: asip", 0), 0u);
}

}  // namespace
}  // namespace asip
