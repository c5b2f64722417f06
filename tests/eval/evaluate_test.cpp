// The evaluator against an independent, brute-force implementation of SPEC section 4 on
// generated scenes, plus hand-computed plan and run metrics.
#include "eval/evaluate.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "geometry/polygon.h"
#include "testing/errors.h"
#include "testing/scenes.h"

namespace asip {
namespace {

// ---- An independent reading of SPEC section 4, written for clarity, not speed. ----------
struct RefCell {
  Vec3 c;
  Vec2 n;
  double area;
};

struct RefWorld {
  std::vector<std::pair<Vec2, Vec2>> edges;  // every solid edge, caps included
  std::vector<Polyline2> solids;             // wall outlines and footprints
  Polyline2 boundary;
  std::vector<Box> boxes;
};

RefWorld MakeWorld(const Scene& s, bool with_boxes) {
  RefWorld w;
  w.boundary = s.boundary;
  if (SignedArea(w.boundary) < 0) std::reverse(w.boundary.begin(), w.boundary.end());
  auto ring = [&](const Polyline2& p) {
    for (size_t i = 0; i < p.size(); ++i) w.edges.push_back({p[i], p[(i + 1) % p.size()]});
  };
  ring(w.boundary);
  for (const Wall& wall : s.walls) {
    Polyline2 poly =
        wall.closed ? wall.points : WidenPolyline(wall.points, wall.thickness / 2).polygon;
    ring(poly);
    w.solids.push_back(poly);
  }
  if (with_boxes) w.boxes = s.obstacles;
  return w;
}

bool InSolid(const RefWorld& w, const Vec2& p) {
  if (!PointInPolygon(p, w.boundary)) return true;
  for (const auto& poly : w.solids) {
    if (PointInPolygon(p, poly)) return true;
  }
  return false;
}

std::vector<RefCell> MakeCells(const Scene& s, const RefWorld& w, double cs) {
  std::vector<RefCell> cells;
  auto add_face = [&](const Vec2& a, const Vec2& b, const Vec2& n) {
    const double len = (b - a).norm();
    for (double s0 = 0; s0 < len - 1e-12; s0 += cs) {
      const double s1 = std::min(len, s0 + cs);
      const Vec2 xy = a + (b - a) * ((s0 + s1) / 2 / len);
      if (InSolid(w, xy + 1e-3 * n)) continue;
      for (double z0 = 0; z0 < s.wall_height - 1e-12; z0 += cs) {
        const double z1 = std::min(s.wall_height, z0 + cs);
        cells.push_back({Vec3(xy.x(), xy.y(), (z0 + z1) / 2), n, (s1 - s0) * (z1 - z0)});
      }
    }
  };
  const Polyline2& b = w.boundary;
  for (size_t i = 0; i < b.size(); ++i) {
    const Vec2 d = (b[(i + 1) % b.size()] - b[i]).normalized();
    add_face(b[i], b[(i + 1) % b.size()], Vec2(-d.y(), d.x()));  // interior on the left
  }
  for (const Wall& wall : s.walls) {
    Polyline2 poly = wall.closed ? wall.points : Polyline2{};
    std::vector<bool> cap;
    if (wall.closed) {
      if (SignedArea(poly) < 0) std::reverse(poly.begin(), poly.end());
      cap.assign(poly.size(), false);
    } else {
      const WidenedOutline o = WidenPolyline(wall.points, wall.thickness / 2);
      poly = o.polygon;
      cap = o.edge_is_cap;
    }
    for (size_t i = 0; i < poly.size(); ++i) {
      if (cap[i]) continue;
      const Vec2 d = (poly[(i + 1) % poly.size()] - poly[i]).normalized();
      add_face(poly[i], poly[(i + 1) % poly.size()], Vec2(d.y(), -d.x()));  // outside: right
    }
  }
  return cells;
}

bool RefBlocked(const RefWorld& w, const Vec3& p, const Vec3& q) {
  for (const auto& [a, b] : w.edges) {
    if (SegmentsIntersect(Xy(p), Xy(q), a, b)) return true;
  }
  for (const Box& bx : w.boxes) {  // 3D slab test
    double t0 = 0, t1 = 1;
    bool miss = false;
    for (int k = 0; k < 3 && !miss; ++k) {
      const double d = q[k] - p[k];
      if (std::abs(d) < 1e-15) {
        miss = p[k] < bx.min[k] || p[k] > bx.max[k];
      } else {
        double u0 = (bx.min[k] - p[k]) / d, u1 = (bx.max[k] - p[k]) / d;
        if (u0 > u1) std::swap(u0, u1);
        t0 = std::max(t0, u0);
        t1 = std::min(t1, u1);
        miss = t0 > t1;
      }
    }
    if (!miss) return true;
  }
  return false;
}

bool RefSeen(const CameraModel& cam, const CameraPose& pose, const RefCell& cell,
             const RefWorld& w) {
  const Vec3 d = cell.c - pose.p;
  const double dist = d.norm();
  if (dist < cam.range_min_m || dist > cam.range_max_m) return false;
  const double inc =
      std::acos(std::clamp(-(cell.n.x() * d.x() + cell.n.y() * d.y()) / dist, -1.0, 1.0));
  if (RadToDeg(inc) > cam.max_incidence_deg) return false;
  // Level camera: horizontal angle from the optical axis, and the pinhole's vertical angle.
  const double along = std::cos(pose.yaw) * d.x() + std::sin(pose.yaw) * d.y();
  const double side = -std::sin(pose.yaw) * d.x() + std::cos(pose.yaw) * d.y();
  if (along <= 0) return false;
  if (RadToDeg(std::atan2(std::abs(side), along)) > cam.hfov_deg / 2) return false;
  if (RadToDeg(std::atan2(std::abs(d.z()), along)) > cam.vfov_deg / 2) return false;
  const Vec3 end = cell.c + 1e-4 * Vec3(cell.n.x(), cell.n.y(), 0);
  return !RefBlocked(w, pose.p, end);
}

double RefCoverage(const Scene& s, const std::vector<CameraPose>& poses, bool with_boxes) {
  const RefWorld w = MakeWorld(s, with_boxes);
  const std::vector<RefCell> cells = MakeCells(s, w, 0.1);
  double seen = 0, total = 0;
  for (const RefCell& c : cells) {
    total += c.area;
    for (const CameraPose& p : poses) {
      if (RefSeen(CameraModel{}, p, c, w)) {
        seen += c.area;
        break;
      }
    }
  }
  return seen / total;
}

// A hand-made plan: poses 1.2 m in front of random points of random walls, facing them,
// jittered in yaw, and kept out of solids.
std::vector<CameraPose> HandMadePoses(const Scene& s, int n, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const RefWorld w = MakeWorld(s, false);
  std::vector<CameraPose> poses;
  while (static_cast<int>(poses.size()) < n) {
    const auto& [a, b] = w.edges[static_cast<size_t>(u(rng) * w.edges.size())];
    if ((b - a).norm() < 0.5) continue;
    const Vec2 d = (b - a).normalized();
    for (double side : {1.0, -1.0}) {
      const Vec2 nrm = side * Vec2(-d.y(), d.x());
      const Vec2 p = a + u(rng) * (b - a) + 1.2 * nrm;
      if (InSolid(w, p)) continue;
      const double yaw = std::atan2(-nrm.y(), -nrm.x()) + (u(rng) - 0.5) * 0.6;
      poses.push_back({Vec3(p.x(), p.y(), 0.5 + 2.0 * u(rng)), yaw});
      break;
    }
  }
  return poses;
}

// Poses that look at walls through the scene's obstacles: 3.5 m from a wall cell, on the line
// through an obstacle's centre 0.5-2 m in front of it.
std::vector<CameraPose> PosesThroughObstacles(const Scene& s) {
  const RefWorld w = MakeWorld(s, false);
  const std::vector<RefCell> cells = MakeCells(s, w, 0.1);
  std::vector<CameraPose> poses;
  for (const Box& b : s.obstacles) {
    const Vec3 c(0.5 * (b.min.x() + b.max.x()), 0.5 * (b.min.y() + b.max.y()), 0.3);
    int added = 0;
    for (size_t i = 0; i < cells.size() && added < 6; i += 97) {
      const Vec3 q(cells[i].c.x(), cells[i].c.y(), 0.3);
      const double d = (q - c).norm();
      if (d < 0.5 || d > 2.0) continue;
      const Vec3 dir = (c - q).normalized();
      const Vec3 p = q + 3.5 * dir;
      if (InSolid(w, Xy(p))) continue;
      poses.push_back({p, std::atan2(-dir.y(), -dir.x())});
      ++added;
    }
  }
  return poses;
}

TEST(Evaluate, AgreesWithIndependentImplementationOnGeneratedScenes) {
  double occluded_total = 0.0;  // coverage the obstacles take away, summed over configs
  for (int config = 1; config <= 5; ++config) {
    const Scene s = test::GeneratedScene(config, 100 + config, 4);
    std::vector<CameraPose> poses = HandMadePoses(s, 100, config);
    for (const CameraPose& p : PosesThroughObstacles(s)) poses.push_back(p);
    double by_world[2] = {0, 0};
    for (bool truth : {false, true}) {
      const double ours = ComputeCoverage(s, poses, truth, EvalOptions{}).coverage();
      const double ref = RefCoverage(s, poses, truth);
      EXPECT_NEAR(ours, ref, 0.001)
          << "config " << config << (truth ? " true world" : " reference");
      std::printf("config %d %-10s ours %.5f reference %.5f difference %+.5f\n", config,
                  truth ? "true world" : "reference", ours, ref, ours - ref);
      EXPECT_GT(ours, 0.05);
      by_world[truth] = ours;
    }
    EXPECT_LE(by_world[1], by_world[0] + 1e-12);  // obstacles never add coverage
    occluded_total += by_world[0] - by_world[1];
  }
  EXPECT_GT(occluded_total, 1e-3);  // and the sample does meet some of them
}

TEST(Evaluate, PlanMetricsHandComputed) {
  const Scene room = test::RectRoom(4, 4, 2.0);
  Plan plan;
  plan.viewpoints = {{0, -1, -1, Vec3(2, 2, 1), 0.0, 0.0},
                     {1, -1, -1, Vec3(2, 3, 1), kPi / 2, 0.0},
                     {2, -1, -1, Vec3(2, 3, 1), -kPi + 0.1, 0.0}};
  const PlanMetrics m = EvaluatePlan(room, plan, EvalOptions{});
  EXPECT_DOUBLE_EQ(m.length_m, 1.0);  // no path given: the viewpoints in order
  // |pi/2 - 0| and |wrap(-pi + 0.1 - pi/2)| = |pi/2 + 0.1|: mean (pi + 0.1) / 2.
  EXPECT_NEAR(m.mean_abs_dyaw_rad, (kPi + 0.1) / 2, 1e-12);
  EXPECT_EQ(m.n_viewpoints, 3);
  EXPECT_GT(m.coverage, 0.2375);
  EXPECT_LE(m.coverage, 1.0);
  plan.path = {Vec3(1, 1, 1), Vec3(2, 2, 1), Vec3(2, 3, 1)};
  EXPECT_NEAR(EvaluatePlan(room, plan, EvalOptions{}).length_m, std::sqrt(2.0) + 1.0, 1e-12);
}

TEST(Evaluate, RunSamplesTheCameraAndMeasuresClearance) {
  Scene room = test::RectRoom(4, 4, 2.0);
  room.obstacles.push_back({Vec3(3.0, 3.0, 0.0), Vec3(3.5, 3.5, 2.0)});
  asip::Run run;
  // Hover at (2, 2, 1) facing +x for 1 s, then fly to (2.8, 2.8, 1) facing +x.
  run.trajectory = {{0.0, Vec3(2, 2, 1), Vec3::Zero(), 0.0},
                    {1.0, Vec3(2, 2, 1), Vec3::Zero(), 0.0},
                    {2.0, Vec3(2.8, 2.8, 1), Vec3::Zero(), 0.0}};
  run.visits = {{0, 0.5, 0.0}, {1, 2.0, 0.5}};
  const RunMetrics m = EvaluateRun(room, run, EvalOptions{});
  EXPECT_NEAR(m.length_m, 0.8 * std::sqrt(2.0), 1e-12);
  EXPECT_DOUBLE_EQ(m.duration_s, 2.0);
  EXPECT_DOUBLE_EQ(m.mean_abs_dyaw_rad, 0.5);
  // Nearest obstacle corner (3, 3) from (2.8, 2.8): 0.2828 m < 0.3 m: one collision.
  EXPECT_NEAR(m.min_clearance_m, 0.2 * std::sqrt(2.0), 1e-9);
  EXPECT_EQ(m.collisions, 1);
  // From (2, 2) the box hides the x = 4 wall above y = 2 + 2 * 1 / 1.5 = 3.333: 32 of the 38
  // columns stay visible, 6.4 m^2 of 32; the later poses see nothing new.
  EXPECT_NEAR(m.coverage, 0.2, 1e-9);
  EXPECT_EQ(SampleTrajectory(run.trajectory, 10.0).size(), 21u);
}

TEST(Evaluate, SettingsErrorsNameTheField) {
  nlohmann::ordered_json s = {{"camera", {{"hfov_deg", "wide"}}}};
  EXPECT_EQ(test::ErrorText<std::runtime_error>([&] { EvalOptionsFromSettings(s); }),
            "settings.camera.hfov_deg: not a number");
  s = {{"cell_size_m", -1}};
  EXPECT_THROW(EvalOptionsFromSettings(s), std::runtime_error);
  s = {{"camera", {{"hfov_deg", 60.0}}}, {"cell_size_m", 0.05}};
  const EvalOptions o = EvalOptionsFromSettings(s);
  EXPECT_DOUBLE_EQ(o.camera.hfov_deg, 60.0);
  EXPECT_DOUBLE_EQ(o.camera.vfov_deg, 58.0);
  EXPECT_DOUBLE_EQ(o.cell_size_m, 0.05);
}

}  // namespace
}  // namespace asip
