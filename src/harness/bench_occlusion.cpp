// Occlusion benchmark (see bench_occlusion.h).
#include "harness/bench_occlusion.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <map>
#include <mutex>
#include <random>
#include <stdexcept>
#include <thread>

#include "eval/run_metrics.h"
#include "sensing/lidar.h"
#include "world/generator.h"
#include "world/solids.h"

namespace asip {

std::vector<ViewAdaptation> OcclusionModes() {
  return {ViewAdaptation::kNominal, ViewAdaptation::kYaw, ViewAdaptation::kYawAndPosition};
}

namespace {

// Uniform draws from one 64-bit value each (the same on every standard library).
double Uniform(std::mt19937_64& rng, double lo, double hi) {
  return lo + (hi - lo) * (static_cast<double>(rng() >> 11) * 0x1.0p-53);
}
int Index(std::mt19937_64& rng, int n) {
  return static_cast<int>(rng() % static_cast<uint64_t>(n));
}

Scene MakeScene(int config, uint64_t seed) {
  GeneratorOptions g;
  g.config = config;
  g.seed = seed;
  return GenerateScene(g);
}

// Indices of the window's viewpoints in the plan.
std::pair<int, int> WindowRange(const Plan& plan, int k, int w) {
  const int n = static_cast<int>(plan.viewpoints.size());
  return {std::max(0, k - w), std::min(n - 1, k + w)};
}

Plan WindowPlan(const Plan& plan, int k, int w) {
  Plan out;
  out.method = plan.method;
  out.settings = plan.settings;
  const auto [lo, hi] = WindowRange(plan, k, w);
  for (int i = lo; i <= hi; ++i) out.viewpoints.push_back(plan.viewpoints[static_cast<size_t>(i)]);
  return out;  // no path: legs are searched on the live map
}

double DistanceToBox(const Vec3& p, const Box& b) {
  const Vec3 d = (b.min - p).cwiseMax(p - b.max).cwiseMax(0.0);
  return d.norm();
}

// What the window's nominal poses see in the reference map and in the true world (with the box);
// the occluded region is the cells seen in the first and not in the second.
struct WindowViews {
  CoverageMap ref, tru;
  bool Occluded(size_t cell) const { return ref.seen[cell] && !tru.seen[cell]; }
};

WindowViews ViewsOf(const Scene& truth, const Plan& window, const EvalOptions& eo) {
  const std::vector<CameraPose> poses = PlanPoses(window);
  return {ComputeCoverage(truth, poses, false, eo), ComputeCoverage(truth, poses, true, eo)};
}

double OccludedArea(const WindowViews& v) {
  double area = 0.0;
  for (size_t i = 0; i < v.ref.seen.size(); ++i) {
    if (v.Occluded(i)) area += v.ref.surface.CellArea(i);
  }
  return area;
}

OcclusionFlight FlyOne(const OcclusionBenchOptions& o, const OcclusionSetup& setup,
                       const WindowViews& views, ViewAdaptation mode, const EvalOptions& eo) {
  SimOptions so = o.sim;
  so.view.adaptation = mode;
  SimResult r = RunMission(setup.truth, setup.window, so);
  const RunMetrics m = FillRunMetrics(setup.truth, &r);
  OcclusionFlight f;
  f.occluded_region_coverage = std::max(0.0, m.occluded_region_coverage);
  f.coverage = m.coverage;
  f.length_m = m.length_m;
  f.duration_s = m.duration_s;
  f.min_clearance_m = m.min_clearance_m;
  f.collisions = m.collisions;
  f.unreachable = static_cast<int>(r.unreachable.size());
  f.position_shifts = r.position_shifts;
  f.mean_decision_ms = r.view_decisions > 0 ? 1e3 * r.view_decision_time_s / r.view_decisions : 0;
  // Coverage of what the window was meant to see.
  CoverageMap run_map;
  EvaluateRun(setup.truth, r.run, eo, &run_map);
  const CoverageMap& ref = views.ref;
  double want = 0.0, got = 0.0;
  for (size_t i = 0; i < ref.seen.size(); ++i) {
    if (!ref.seen[i]) continue;
    want += ref.surface.CellArea(i);
    if (run_map.seen[i]) got += ref.surface.CellArea(i);
  }
  f.window_coverage = want > 0 ? got / want : 0.0;
  // What any yaw could have seen of the occluded region from the positions flown.
  std::vector<CameraPose> turned;
  for (const CameraPose& c : SampleTrajectory(r.run.trajectory, eo.camera_rate_hz)) {
    for (int k = 0; k < 8; ++k) turned.push_back({c.p, c.yaw + k * kPi / 4, c.pitch});
  }
  const CoverageMap any = ComputeCoverage(setup.truth, turned, true, eo);
  double occluded = 0.0, reachable = 0.0;
  for (size_t i = 0; i < ref.seen.size(); ++i) {
    if (!views.Occluded(i)) continue;
    occluded += ref.surface.CellArea(i);
    if (any.seen[i]) reachable += ref.surface.CellArea(i);
  }
  f.any_yaw_bound = occluded > 0 ? reachable / occluded : 0.0;
  return f;
}

}  // namespace

OcclusionSetup BuildOcclusionSetup(const OcclusionBenchOptions& o, const OcclusionScenario& s) {
  OcclusionSetup setup;
  setup.truth = MakeScene(s.config, s.scene_seed);
  const Plan plan = PlanScene(setup.truth, "asip", o.plan);
  int k = -1;
  for (size_t i = 0; i < plan.viewpoints.size(); ++i) {
    if (plan.viewpoints[i].id == s.viewpoint) k = static_cast<int>(i);
  }
  if (k < 0)
    throw std::runtime_error("occlusion bench: the scenario's viewpoint is not in the plan");
  setup.window = WindowPlan(plan, k, o.window);
  setup.truth.obstacles = {s.box};
  setup.truth.start = setup.window.viewpoints.front().p;
  return setup;
}

OcclusionBenchReport RunOcclusionBench(const OcclusionBenchOptions& o,
                                       const OcclusionProgress& progress) {
  if (o.scenarios < 1 || o.window < 0 || o.threads < 1 || o.configs.empty() ||
      !(o.box_side_min_m > 0 && o.box_side_min_m <= o.box_side_max_m) ||
      !(o.box_height_min_m > 0 && o.box_height_min_m <= o.box_height_max_m) ||
      !(o.wall_gap_min_m >= 0 && o.wall_gap_min_m <= o.wall_gap_max_m)) {
    throw std::invalid_argument(
        "bench occlusion: scenarios >= 1, window >= 0, threads >= 1, configs non-empty and "
        "ordered positive size ranges are required");
  }
  const auto start = std::chrono::steady_clock::now();
  OcclusionBenchReport report;
  EvalOptions eo;
  eo.camera = o.plan.common.camera;
  eo.cell_size_m = o.plan.common.cell_size_m;
  std::mt19937_64 rng(o.seed);
  // A scene serves a few candidates before the next is drawn.
  int config = 0;
  uint64_t scene_seed = 0;
  Scene scene;
  Plan plan;
  std::unique_ptr<Solids> solids;
  std::unique_ptr<RayCaster> caster;
  while (static_cast<int>(report.scenarios.size()) < o.scenarios) {
    if (report.attempts >= o.max_attempts) {
      throw std::runtime_error("bench occlusion: only " + std::to_string(report.scenarios.size()) +
                               " valid scenarios in " + std::to_string(o.max_attempts) + " draws");
    }
    if (report.attempts % 4 == 0) {
      config = o.configs[static_cast<size_t>(Index(rng, static_cast<int>(o.configs.size())))];
      scene_seed = rng() % 1000000 + 1;
      scene = MakeScene(config, scene_seed);
      plan = PlanScene(scene, "asip", o.plan);
      solids = std::make_unique<Solids>(scene);
      caster = std::make_unique<RayCaster>(BuildOcclusion(scene, WorldKind::kReference));
    }
    ++report.attempts;
    if (plan.viewpoints.empty()) continue;
    const int k = Index(rng, static_cast<int>(plan.viewpoints.size()));
    const Viewpoint& vp = plan.viewpoints[static_cast<size_t>(k)];
    const Vec3 fwd(std::cos(vp.yaw), std::sin(vp.yaw), 0.0);
    const Vec3 side(-fwd.y(), fwd.x(), 0.0);
    const RayHit hit = caster->Cast(vp.p, fwd, 20.0);
    const double sx = Uniform(rng, o.box_side_min_m, o.box_side_max_m);
    const double sy = Uniform(rng, o.box_side_min_m, o.box_side_max_m);
    const double h = Uniform(rng, o.box_height_min_m, o.box_height_max_m);
    const double gap = Uniform(rng, o.wall_gap_min_m, o.wall_gap_max_m);
    const double lateral = Uniform(rng, -o.lateral_max_m, o.lateral_max_m);
    if (!hit.hit()) continue;
    // Half extent of the box along the viewing direction.
    const double half_along = 0.5 * (std::abs(fwd.x()) * sx + std::abs(fwd.y()) * sy);
    const Vec3 c = vp.p + fwd * (hit.range - gap - half_along) + side * lateral;
    Box box{Vec3(c.x() - sx / 2, c.y() - sy / 2, 0.0), Vec3(c.x() + sx / 2, c.y() + sy / 2, h)};
    for (Vec3* v : {&box.min, &box.max}) {  // whole mm, like the generator's files
      *v = (*v * 1000.0).array().round() / 1000.0;
    }
    // Overlap: a corner or the centre inside a solid, or closer than 5 cm to one.
    bool overlap = false;
    for (double fx : {0.0, 0.5, 1.0}) {
      for (double fy : {0.0, 0.5, 1.0}) {
        const Vec2 q(box.min.x() + fx * sx, box.min.y() + fy * sy);
        overlap = overlap || solids->InsideSolid(q) || solids->Clearance(q) < 0.05;
      }
    }
    if (overlap) {
      ++report.excluded;
      ++report.excluded_overlap;
      continue;
    }
    const Plan window = WindowPlan(plan, k, o.window);
    bool on_viewpoint = false;
    for (const Viewpoint& w : window.viewpoints) {
      on_viewpoint = on_viewpoint || DistanceToBox(w.p, box) < o.viewpoint_clearance_m;
    }
    if (on_viewpoint) {
      ++report.excluded;
      ++report.excluded_viewpoint;
      continue;
    }
    Scene truth = scene;
    truth.obstacles = {box};
    const double area = OccludedArea(ViewsOf(truth, window, eo));
    if (area < o.min_occluded_area_m2) {
      ++report.excluded;
      ++report.excluded_nothing;
      continue;
    }
    OcclusionScenario s;
    s.index = static_cast<int>(report.scenarios.size());
    s.config = config;
    s.scene_seed = scene_seed;
    s.viewpoint = vp.id;
    s.box = box;
    s.occluded_area_m2 = area;
    report.scenarios.push_back(s);
  }

  const int total = static_cast<int>(report.scenarios.size());
  std::atomic<int> next{0};
  std::mutex done_mutex;
  int done = 0;
  auto worker = [&] {
    for (int i = next++; i < total; i = next++) {
      OcclusionScenario& s = report.scenarios[static_cast<size_t>(i)];
      try {
        const OcclusionSetup setup = BuildOcclusionSetup(o, s);
        const WindowViews views = ViewsOf(setup.truth, setup.window, eo);
        for (ViewAdaptation mode : OcclusionModes())
          s.flights.push_back(FlyOne(o, setup, views, mode, eo));
      } catch (const std::exception& e) {
        s.crashed = true;
        s.error = e.what();
      }
      std::lock_guard<std::mutex> lock(done_mutex);
      ++done;
      if (progress) progress(done, total, s);
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < std::min(o.threads, total); ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  report.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return report;
}

}  // namespace asip
