// The mission's progress hook: called with (0, n) before the first leg, then once per
// viewpoint reached or skipped, in order, over the viewpoints actually flown.
#include <gtest/gtest.h>

#include <utility>
#include <vector>

#include "sim/mission.h"
#include "testing/scenes.h"

namespace asip {
namespace {

TEST(MissionProgress, CountsEveryViewpointFlownInOrder) {
  const Scene s = test::WithStart(test::RectRoom(8, 4), Vec3(1.0, 2.0, 1.0));
  Plan plan;
  plan.method = "test";
  plan.path.push_back(s.start);
  for (int i = 0; i < 4; ++i) {
    Viewpoint v;
    v.id = i;
    v.p = Vec3(1.8 + 0.8 * i, 2.0, 1.0);
    plan.viewpoints.push_back(v);
    plan.path.push_back(v.p);
  }
  SimOptions o;
  o.limits.max_viewpoints = 3;  // only these count
  std::vector<std::pair<size_t, size_t>> calls;
  o.progress = [&calls](size_t done, size_t total) { calls.emplace_back(done, total); };
  const SimResult r = RunMission(s, plan, o);
  EXPECT_EQ(r.run.visits.size() + r.unreachable.size(), 3u);
  EXPECT_EQ(calls, (std::vector<std::pair<size_t, size_t>>{{0, 3}, {1, 3}, {2, 3}, {3, 3}}));
  // The hook is not part of the recorded settings.
  EXPECT_FALSE(r.run.settings["sim"].contains("progress"));
}

}  // namespace
}  // namespace asip
