// Hostile but valid worlds: a room with no door, a viewpoint inside a hidden box, a
// corridor blocked by a mapped block and by a hidden box, a single wall, 2,000 walls. The
// planner and the simulator must finish, list what they cannot reach with a reason, and never
// plan or fly through a wall (checked by segment intersection against every solid edge).
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <string>

#include "eval/evaluate.h"
#include "geometry/polygon.h"
#include "global/planner.h"
#include "sim/mission.h"
#include "testing/scenes.h"
#include "world/solids.h"

namespace asip {
namespace {

constexpr double kRadius = 0.3;  // UAV radius of the default options, m

using test::RectRoom;

// An open wall and a block, each labelled with its kind.
Wall Open(const Polyline2& pts) { return test::OpenWall(pts, "line"); }
Wall Block(const Vec2& lo, const Vec2& hi) { return test::BlockWall(lo, hi, "block"); }

// Every solid edge of the reference map: the boundary and each wall's outline.
std::vector<std::pair<Vec2, Vec2>> SolidEdges(const Solids& solids) {
  std::vector<std::pair<Vec2, Vec2>> e;
  auto add = [&](const Polyline2& poly) {
    for (size_t i = 0; i < poly.size(); ++i) e.emplace_back(poly[i], poly[(i + 1) % poly.size()]);
  };
  add(solids.boundary());
  for (const SolidOutline& o : solids.outlines()) add(o.polygon);
  return e;
}

// Number of polyline segments that touch or cross a solid edge (exact segment intersection)
// or pass within `clearance` of one (sampled every 5 cm); the first offence in *what.
int WallCrossings(const Scene& scene, const std::vector<Vec3>& path, double clearance,
                  std::string* what) {
  const Solids solids(scene);
  const auto edges = SolidEdges(solids);
  int bad = 0;
  for (size_t i = 1; i < path.size(); ++i) {
    const Vec2 a = Xy(path[i - 1]), b = Xy(path[i]);
    const Vec2 lo = a.cwiseMin(b), hi = a.cwiseMax(b);
    bool crossed = false;
    for (const auto& [c, d] : edges) {
      if (c.cwiseMin(d).x() > hi.x() || c.cwiseMin(d).y() > hi.y() || c.cwiseMax(d).x() < lo.x() ||
          c.cwiseMax(d).y() < lo.y()) {
        continue;
      }
      if (SegmentsIntersect(a, b, c, d)) {
        crossed = true;
        if (what->empty()) {
          *what = "segment " + std::to_string(i) + " crosses the edge at " + std::to_string(c.x()) +
                  "," + std::to_string(c.y());
        }
        break;
      }
    }
    const int steps = static_cast<int>((b - a).norm() / 0.05) + 1;
    for (int k = 0; k <= steps && !crossed && clearance > 0; ++k) {
      const Vec2 p = a + (b - a) * (static_cast<double>(k) / steps);
      if (solids.InsideSolid(p) || solids.Clearance(p) < clearance - 1e-6) {
        crossed = true;
        if (what->empty()) *what = "segment " + std::to_string(i) + " too close to a wall";
      }
    }
    bad += crossed ? 1 : 0;
  }
  return bad;
}

// The plan's own invariants: starts at the take-off, passes every viewpoint in order, every
// viewpoint clear of the walls, no wall crossed, metrics the evaluator recomputes.
void ExpectValidPlan(const Scene& scene, const Plan& plan) {
  ASSERT_FALSE(plan.path.empty());
  EXPECT_EQ(plan.path.front(), StartOf(scene));
  size_t next = 0;
  for (const Vec3& q : plan.path) {
    if (next < plan.viewpoints.size() && (q - plan.viewpoints[next].p).norm() < 1e-9) ++next;
  }
  EXPECT_EQ(next, plan.viewpoints.size()) << "the path misses viewpoints";
  const Solids solids(scene);
  for (const Viewpoint& v : plan.viewpoints) {
    EXPECT_FALSE(solids.InsideSolid(Xy(v.p)));
    EXPECT_GE(solids.Clearance(Xy(v.p)), kRadius - 1e-6) << v.p.transpose();
  }
  std::string what;
  EXPECT_EQ(WallCrossings(scene, plan.path, kRadius, &what), 0) << what;
  const PlanMetrics m = EvaluatePlan(scene, plan, EvalOptionsFromSettings(plan.settings));
  EXPECT_NEAR(m.coverage, plan.metrics["coverage"].get<double>(), 1e-9);
  EXPECT_EQ(plan.metrics["unreachable_viewpoints"].get<int>(),
            static_cast<int>(plan.metrics["unreachable"].size()));
  for (const auto& u : plan.metrics["unreachable"]) {
    EXPECT_FALSE(u["reason"].get<std::string>().empty());
  }
}

// Seen area of the cells satisfying `where` (by cell centre) from the poses, over their area.
double CoverageWhere(const Scene& scene, const std::vector<CameraPose>& poses, bool true_world,
                     const std::function<bool(const Vec3&)>& where) {
  const CoverageMap cm = ComputeCoverage(scene, poses, true_world, EvalOptions{});
  double seen = 0.0, total = 0.0;
  for (size_t c = 0; c < cm.surface.cell_count(); ++c) {
    if (!where(cm.surface.CellCentre(c))) continue;
    total += cm.surface.CellArea(c);
    seen += cm.seen[c] ? cm.surface.CellArea(c) : 0.0;
  }
  return total > 0 ? seen / total : 0.0;
}

std::vector<CameraPose> Poses(const std::vector<Viewpoint>& vps) {
  std::vector<CameraPose> out;
  for (const Viewpoint& v : vps) out.push_back({v.p, v.yaw, v.pitch});
  return out;
}

std::vector<CameraPose> UnreachablePoses(const Plan& plan) {
  std::vector<CameraPose> out;
  for (const auto& u : plan.metrics["unreachable"]) {
    out.push_back({Vec3(u["p"][0], u["p"][1], u["p"][2]), u["yaw"].get<double>(), 0.0});
  }
  return out;
}

// Trajectory segments that enter a hidden box: their heights overlap it and the horizontal
// segment has an end inside its footprint or crosses one of its sides.
int BoxEntries(const Scene& truth, const std::vector<Vec3>& traj) {
  int bad = 0;
  for (size_t i = 1; i < traj.size(); ++i) {
    const Vec3 &a = traj[i - 1], &b = traj[i];
    for (const Box& box : truth.obstacles) {
      if (std::max(a.z(), b.z()) < box.min.z() || std::min(a.z(), b.z()) > box.max.z()) continue;
      const Polyline2 r = {Xy(box.min), Vec2(box.max.x(), box.min.y()), Xy(box.max),
                           Vec2(box.min.x(), box.max.y())};
      bool hit = PointInPolygon(Xy(a), r) || PointInPolygon(Xy(b), r);
      for (size_t k = 0; k < 4 && !hit; ++k)
        hit = SegmentsIntersect(Xy(a), Xy(b), r[k], r[(k + 1) % 4]);
      bad += hit ? 1 : 0;
    }
  }
  return bad;
}

// Flies `n` viewpoints of the plan from `first` and checks the flight's invariants: no
// collision, no wall crossed, no hidden box entered, every flown viewpoint visited or skipped
// with a reason, the mission ends before its time limit.
SimResult FlyWindow(const Scene& truth, const Plan& plan, int first, int n) {
  SimOptions o;
  o.limits.first_viewpoint = first;
  o.limits.max_viewpoints = n;
  o.limits.max_duration_s = 600.0;
  const SimResult r = RunMission(truth, plan, o);
  EXPECT_EQ(r.collisions, 0);
  EXPECT_GE(r.min_clearance_m, kRadius);
  EXPECT_FALSE(r.timed_out);
  EXPECT_LT(r.sim_time_s, o.limits.max_duration_s);
  const int flown = std::min<int>(n, static_cast<int>(plan.viewpoints.size()) - first);
  EXPECT_EQ(static_cast<int>(r.run.visits.size() + r.unreachable.size()),
            flown + static_cast<int>(r.replacements.size()));
  for (const Unreachable& u : r.unreachable) EXPECT_FALSE(u.reason.empty()) << u.viewpoint;
  std::vector<Vec3> traj;
  for (const TrajectorySample& s : r.run.trajectory) traj.push_back(s.p);
  std::string what;
  EXPECT_EQ(WallCrossings(truth, traj, 0.0, &what), 0) << what;
  EXPECT_EQ(BoxEntries(truth, traj), 0);
  // The evaluator's trajectory checks (what --strict refuses) find nothing.
  for (const Violation& v : EvaluateRun(truth, r.run, EvalOptions{}).violations) {
    ADD_FAILURE() << v.kind << ": " << v.detail;
  }
  return r;
}

bool Listed(const SimResult& r, int id) {
  return std::any_of(r.unreachable.begin(), r.unreachable.end(),
                     [&](const Unreachable& u) { return u.viewpoint == id; });
}

// Whether viewpoint `id` is one that coverage repair inserted.
bool IsReplacement(const SimResult& r, int id) {
  return std::any_of(r.replacements.begin(), r.replacements.end(),
                     [&](const Replacement& x) { return x.viewpoint.id == id; });
}

// Skips and visits of the plan's viewpoints (replacements left out).
int PlanSkips(const SimResult& r) {
  return static_cast<int>(
      std::count_if(r.unreachable.begin(), r.unreachable.end(),
                    [&](const Unreachable& u) { return !IsReplacement(r, u.viewpoint); }));
}
int PlanVisits(const SimResult& r) {
  return static_cast<int>(
      std::count_if(r.run.visits.begin(), r.run.visits.end(),
                    [&](const Visit& v) { return !IsReplacement(r, v.viewpoint); }));
}

TEST(HostileWorlds, RoomWithoutADoorIsListedUnreachable) {
  // Two rooms split by a wall from boundary to boundary, the start in the left one; the right
  // room holds a column.
  Scene s = RectRoom(20, 10);
  s.walls = {Open({Vec2(10, 0), Vec2(10, 10)}), Block(Vec2(14, 4), Vec2(16, 6))};
  s.start = Vec3(2, 5, 1);
  s.has_start = true;
  ValidateScene(s);
  auto left = [](const Vec3& c) { return c.x() < 9.95; };
  auto right = [](const Vec3& c) { return c.x() > 10.05; };
  for (const std::string& method : PlannerMethods()) {
    SCOPED_TRACE(method);
    const Plan plan = PlanScene(s, method, GlobalPlanOptions{});
    ExpectValidPlan(s, plan);
    ASSERT_FALSE(plan.viewpoints.empty());
    for (const Viewpoint& v : plan.viewpoints) EXPECT_LT(v.p.x(), 9.9) << v.p.transpose();
    EXPECT_GE(CoverageWhere(s, Poses(plan.viewpoints), false, left), 0.99);
    // The closed room: entries inside it, each with its reason, which together would have
    // seen it (asip: 16 pattern viewpoints; the baselines: 31 greedy picks).
    const auto& unreachable = plan.metrics["unreachable"];
    ASSERT_GE(unreachable.size(), 8u);  // three boundary faces, the wall's, four column faces
    for (const auto& u : unreachable) {
      EXPECT_GT(u["p"][0].get<double>(), 10.1);
      EXPECT_NE(u["reason"].get<std::string>().find("no collision-free path from the start"),
                std::string::npos)
          << u["reason"];
    }
    EXPECT_GE(CoverageWhere(s, UnreachablePoses(plan), false, right), 0.95);
  }
}

TEST(HostileWorlds, ViewpointInsideAHiddenBoxIsSkippedAndTheMissionEnds) {
  Scene s = RectRoom(12, 8);
  s.walls = {Open({Vec2(6, 2.5), Vec2(6, 5.5)})};
  s.start = Vec3(1, 1, 1);
  s.has_start = true;
  const Plan plan = PlanScene(s, "asip", GlobalPlanOptions{});
  ExpectValidPlan(s, plan);
  // The first planned viewpoint with room for a 1.2 m box around it, away from the start; the
  // box, full height, is in the true world only.
  const Solids solids(s);
  int k = -1;
  for (size_t i = 1; i < plan.viewpoints.size() && k < 0; ++i) {
    const Vec3& p = plan.viewpoints[i].p;
    if (solids.Clearance(Xy(p)) > 1.2 && (Xy(p) - Xy(s.start)).norm() > 2.5) {
      k = static_cast<int>(i);
    }
  }
  ASSERT_GE(k, 0);
  const Vec3 c = plan.viewpoints[k].p;
  Scene truth = s;
  truth.obstacles.push_back({Vec3(c.x() - 0.6, c.y() - 0.6, 0), Vec3(c.x() + 0.6, c.y() + 0.6, 3)});
  ValidateScene(truth);
  const int first = std::max(0, k - 1), n = 4;
  const SimResult r = FlyWindow(truth, plan, first, n);
  EXPECT_TRUE(Listed(r, k)) << "viewpoint " << k << " inside the box was not reported";
  // Every flown viewpoint inside the box is listed; the mission goes on to the others.
  const int end = std::min(first + n, static_cast<int>(plan.viewpoints.size()));
  int inside = 0;
  for (int i = first; i < end; ++i) {
    const Vec3 d = (plan.viewpoints[i].p - c).cwiseAbs();
    if (d.x() < 0.6 && d.y() < 0.6) {
      ++inside;
      EXPECT_TRUE(Listed(r, i)) << i;
    }
  }
  EXPECT_EQ(PlanSkips(r), inside);
  EXPECT_EQ(PlanVisits(r), end - first - inside);
}

// Two 8 m x 8 m rooms joined by a 6 m x 2 m corridor (x 8..14, y 3..5).
Scene TwoRoomsAndACorridor() {
  Scene s;
  s.boundary = {Vec2(0, 0),  Vec2(8, 0),  Vec2(8, 3),  Vec2(14, 3), Vec2(14, 0), Vec2(22, 0),
                Vec2(22, 8), Vec2(14, 8), Vec2(14, 5), Vec2(8, 5),  Vec2(8, 8),  Vec2(0, 8)};
  return test::WithStart(s, Vec3(2, 4, 1));
}

TEST(HostileWorlds, MappedBlockFillingTheCorridorCutsOffTheFarRoom) {
  Scene s = TwoRoomsAndACorridor();
  s.walls = {Block(Vec2(10.5, 3), Vec2(11.5, 5))};  // touches both corridor walls
  ValidateScene(s);
  auto near = [](const Vec3& c) { return c.x() < 10.45; };
  auto far = [](const Vec3& c) { return c.x() > 11.55; };
  for (const std::string& method : PlannerMethods()) {
    SCOPED_TRACE(method);
    const Plan plan = PlanScene(s, method, GlobalPlanOptions{});
    ExpectValidPlan(s, plan);
    for (const Viewpoint& v : plan.viewpoints) EXPECT_LT(v.p.x(), 10.5) << v.p.transpose();
    EXPECT_GE(CoverageWhere(s, Poses(plan.viewpoints), false, near), 0.99);
    EXPECT_EQ(CoverageWhere(s, Poses(plan.viewpoints), false, far), 0.0);
    // The far room's six faces, the corridor's two far walls and the block's far face.
    const auto& unreachable = plan.metrics["unreachable"];
    ASSERT_GE(unreachable.size(), 7u);
    for (const auto& u : unreachable) EXPECT_GT(u["p"][0].get<double>(), 11.5);
    EXPECT_GE(CoverageWhere(s, UnreachablePoses(plan), false, far), 0.95);
  }
}

TEST(HostileWorlds, HiddenBoxFillingTheCorridorIsNotFlownThrough) {
  const Scene s = TwoRoomsAndACorridor();
  const Plan plan = PlanScene(s, "asip", GlobalPlanOptions{});  // planned through the corridor
  ExpectValidPlan(s, plan);
  EXPECT_EQ(plan.metrics["unreachable_viewpoints"].get<int>(), 0);
  EXPECT_GT(plan.metrics["coverage"].get<double>(), 0.99);
  Scene truth = s;
  const double x0 = 10.5, x1 = 11.5;  // the box, full height, across the corridor
  truth.obstacles.push_back({Vec3(x0, 2.8, 0.0), Vec3(x1, 5.2, 3.0)});
  ValidateScene(truth);
  // The window from the last viewpoint before the box to three beyond it.
  int f = -1;
  for (size_t i = 0; i < plan.viewpoints.size() && f < 0; ++i) {
    if (plan.viewpoints[i].p.x() > x1 + kRadius) f = static_cast<int>(i);
  }
  ASSERT_GT(f, 0);
  int g = f - 1;
  while (g > 0 && plan.viewpoints[g].p.x() > x0 - kRadius) --g;
  const int n = f + 3 - g;
  const SimResult r = FlyWindow(truth, plan, g, n);
  EXPECT_FALSE(Listed(r, g)) << "the viewpoint before the box";
  int cut_off = 0;
  for (int i = g; i < g + n && i < static_cast<int>(plan.viewpoints.size()); ++i) {
    if (plan.viewpoints[i].p.x() > x0 - kRadius) {
      ++cut_off;
      EXPECT_TRUE(Listed(r, i)) << "viewpoint " << i << " in or beyond the box";
    }
  }
  EXPECT_GE(cut_off, 3);
  EXPECT_EQ(PlanSkips(r), cut_off);
  for (const TrajectorySample& t : r.run.trajectory) EXPECT_LT(t.p.x(), x0) << t.t;
}

TEST(HostileWorlds, SingleWall) {
  // SPEC 3: a scene needs a closed boundary, so a lone wall segment is refused, naming it.
  Scene lone;
  lone.walls = {Open({Vec2(0, 0), Vec2(4, 0)})};
  try {
    ValidateScene(lone);
    FAIL() << "a scene without a boundary was accepted";
  } catch (const SceneError& e) {
    EXPECT_EQ(e.path(), "boundary");
    EXPECT_STREQ(e.what(), "polygon has 0 distinct points, needs at least 3");
  }
  // The smallest valid scenes with one inspectable wall: the boundary alone, one wall segment
  // inside it, and the same segment with no thickness (valid: only negative ones are refused).
  for (int variant = 0; variant < 3; ++variant) {
    SCOPED_TRACE(variant);
    Scene s = RectRoom(8, 6);
    if (variant > 0) s.walls = {Open({Vec2(2, 3), Vec2(6, 3)})};
    if (variant == 2) s.walls[0].thickness = 0.0;
    ValidateScene(s);
    const Plan plan = PlanScene(s, "asip", GlobalPlanOptions{});
    ExpectValidPlan(s, plan);
    EXPECT_GE(plan.metrics["coverage"].get<double>(), 0.99);
    EXPECT_EQ(plan.metrics["unreachable_viewpoints"].get<int>(), 0);
    auto on_wall = [](const Vec3& c) { return std::abs(c.y() - 3) < 0.15 && c.x() > 1.9; };
    if (variant > 0) {  // both faces of the wall
      EXPECT_GE(CoverageWhere(s, Poses(plan.viewpoints), false, on_wall), 0.99);
    }
  }
}

// A 45 x 45 lattice at 1.6 m of 0.6 m open walls (alternately along x and y) and 0.3 m
// pillars, 2,000 pieces in a 75 m x 75 m hall.
Scene TwoThousandWalls() {
  Scene s = RectRoom(75.4, 75.4);
  s.start = Vec3(0.8, 0.8, 1);
  s.has_start = true;
  for (int i = 0; i < 45 && s.walls.size() < 2000; ++i) {
    for (int j = 0; j < 45 && s.walls.size() < 2000; ++j) {
      const Vec2 c(2.5 + 1.6 * i, 2.5 + 1.6 * j);
      const int kind = (i + j) % 3;
      if (kind == 0) s.walls.push_back(Open({c - Vec2(0.3, 0), c + Vec2(0.3, 0)}));
      if (kind == 1) s.walls.push_back(Open({c - Vec2(0, 0.3), c + Vec2(0, 0.3)}));
      if (kind == 2) s.walls.push_back(Block(c - Vec2(0.15, 0.15), c + Vec2(0.15, 0.15)));
    }
  }
  return s;
}

TEST(HostileWorlds, TwoThousandWalls) {
  const Scene s = TwoThousandWalls();
  ASSERT_EQ(s.walls.size(), 2000u);
  ValidateScene(s);
  const Plan plan = PlanScene(s, "asip", GlobalPlanOptions{});
  ExpectValidPlan(s, plan);  // every path segment against every one of the 8,004 solid edges
  EXPECT_GE(plan.metrics["coverage"].get<double>(), 0.99);
  EXPECT_EQ(plan.metrics["unreachable_viewpoints"].get<int>(), 0);
  EXPECT_GT(plan.viewpoints.size(), 2000u);  // one face in view at a time among the pillars
  const SimResult r = FlyWindow(s, plan, 0, 3);
  EXPECT_EQ(r.run.visits.size(), 3u);
}

}  // namespace
}  // namespace asip
