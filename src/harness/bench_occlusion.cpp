// Occlusion benchmark (see bench_occlusion.h).
#include "harness/bench_occlusion.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <map>
#include <mutex>
#include <optional>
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

SimOptions OcclusionSimOptions(const SimOptions& sim, ViewAdaptation mode) {
  SimOptions so = sim;
  so.view.adaptation = mode;
  // The bench measures the view angle: coverage repair would replace the blocked views in
  // every mode alike.
  so.repair.enabled = false;
  return so;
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

// The fraction of what the window was meant to see (its nominal poses in the reference map)
// that the flight saw.
double WindowCoverage(const WindowViews& views, const CoverageMap& run_map) {
  const CoverageMap& ref = views.ref;
  double want = 0.0, got = 0.0;
  for (size_t i = 0; i < ref.seen.size(); ++i) {
    if (!ref.seen[i]) continue;
    want += ref.surface.CellArea(i);
    if (run_map.seen[i]) got += ref.surface.CellArea(i);
  }
  return want > 0 ? got / want : 0.0;
}

// The fraction of the occluded region that some yaw could have seen from the positions flown:
// each camera sample turned to 8 yaws 45 deg apart.
double AnyYawBound(const Scene& truth, const Run& run, const WindowViews& views,
                   const EvalOptions& eo) {
  std::vector<CameraPose> turned;
  for (const CameraPose& c : SampleTrajectory(run.trajectory, eo.camera_rate_hz)) {
    for (int k = 0; k < 8; ++k) turned.push_back({c.p, c.yaw + k * kPi / 4, c.pitch});
  }
  const CoverageMap any = ComputeCoverage(truth, turned, true, eo);
  const CoverageMap& ref = views.ref;
  double occluded = 0.0, reachable = 0.0;
  for (size_t i = 0; i < ref.seen.size(); ++i) {
    if (!views.Occluded(i)) continue;
    occluded += ref.surface.CellArea(i);
    if (any.seen[i]) reachable += ref.surface.CellArea(i);
  }
  return occluded > 0 ? reachable / occluded : 0.0;
}

OcclusionFlight FlyOne(const OcclusionBenchOptions& o, const OcclusionSetup& setup,
                       const WindowViews& views, ViewAdaptation mode, const EvalOptions& eo) {
  SimResult r = RunMission(setup.truth, setup.window, OcclusionSimOptions(o.sim, mode));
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
  CoverageMap run_map;
  EvaluateRun(setup.truth, r.run, eo, &run_map);
  f.window_coverage = WindowCoverage(views, run_map);
  f.any_yaw_bound = AnyYawBound(setup.truth, r.run, views, eo);
  return f;
}

void CheckOptions(const OcclusionBenchOptions& o) {
  if (o.scenarios < 1 || o.window < 0 || o.threads < 1 || o.configs.empty() ||
      !(o.box_side_min_m > 0 && o.box_side_min_m <= o.box_side_max_m) ||
      !(o.box_height_min_m > 0 && o.box_height_min_m <= o.box_height_max_m) ||
      !(o.wall_gap_min_m >= 0 && o.wall_gap_min_m <= o.wall_gap_max_m)) {
    throw std::invalid_argument(
        "bench occlusion: scenarios >= 1, window >= 0, threads >= 1, configs non-empty and "
        "ordered positive size ranges are required");
  }
}

// The scene a few candidates in a row are drawn in, with its plan and the queries on it.
struct CandidateScene {
  int config = 0;
  uint64_t seed = 0;
  Scene scene;
  Plan plan;
  std::unique_ptr<Solids> solids;
  std::unique_ptr<RayCaster> caster;
};

void DrawScene(const OcclusionBenchOptions& o, std::mt19937_64& rng, CandidateScene* c) {
  c->config = o.configs[static_cast<size_t>(Index(rng, static_cast<int>(o.configs.size())))];
  c->seed = rng() % 1000000 + 1;
  c->scene = MakeScene(c->config, c->seed);
  c->plan = PlanScene(c->scene, "asip", o.plan);
  c->solids = std::make_unique<Solids>(c->scene);
  c->caster = std::make_unique<RayCaster>(BuildOcclusion(c->scene, WorldKind::kReference));
}

// A candidate box: its footprint sides as drawn, and the box rounded to whole mm.
struct DrawnBox {
  Box box;
  double side_x_m = 0.0, side_y_m = 0.0;
};

// A box of drawn size between viewpoint `vp` and the wall it looks at, a drawn gap before the
// wall and a drawn offset to the side; none when the viewpoint looks at no wall within 20 m.
// The sizes are drawn either way, so that the draws that follow do not depend on it.
std::optional<DrawnBox> DrawBox(const OcclusionBenchOptions& o, const RayCaster& caster,
                                const Viewpoint& vp, std::mt19937_64& rng) {
  const Vec3 fwd(std::cos(vp.yaw), std::sin(vp.yaw), 0.0);
  const Vec3 side(-fwd.y(), fwd.x(), 0.0);
  const RayHit hit = caster.Cast(vp.p, fwd, 20.0);
  const double sx = Uniform(rng, o.box_side_min_m, o.box_side_max_m);
  const double sy = Uniform(rng, o.box_side_min_m, o.box_side_max_m);
  const double h = Uniform(rng, o.box_height_min_m, o.box_height_max_m);
  const double gap = Uniform(rng, o.wall_gap_min_m, o.wall_gap_max_m);
  const double lateral = Uniform(rng, -o.lateral_max_m, o.lateral_max_m);
  if (!hit.hit()) return std::nullopt;
  // Half extent of the box along the viewing direction.
  const double half_along = 0.5 * (std::abs(fwd.x()) * sx + std::abs(fwd.y()) * sy);
  const Vec3 c = vp.p + fwd * (hit.range - gap - half_along) + side * lateral;
  DrawnBox d{
      {Vec3(c.x() - sx / 2, c.y() - sy / 2, 0.0), Vec3(c.x() + sx / 2, c.y() + sy / 2, h)}, sx, sy};
  for (Vec3* v : {&d.box.min, &d.box.max}) {  // whole mm, like the generator's files
    *v = (*v * 1000.0).array().round() / 1000.0;
  }
  return d;
}

// A corner, an edge's midpoint or the centre of the footprint inside a solid, or closer than
// 5 cm to one (the points are the drawn sides away from the rounded min corner).
bool OverlapsSolids(const DrawnBox& d, const Solids& solids) {
  bool overlap = false;
  for (double fx : {0.0, 0.5, 1.0}) {
    for (double fy : {0.0, 0.5, 1.0}) {
      const Vec2 q(d.box.min.x() + fx * d.side_x_m, d.box.min.y() + fy * d.side_y_m);
      overlap = overlap || solids.InsideSolid(q) || solids.Clearance(q) < 0.05;
    }
  }
  return overlap;
}

// Why a candidate is left out (kNone: it is a valid scenario).
enum class Exclusion { kNone, kOverlap, kViewpoint, kNothing };

// Judges the candidate box `d` in front of viewpoint k of the scene's plan; `area` gets the
// occluded area of a candidate that gets as far as computing it [m^2].
Exclusion Judge(const OcclusionBenchOptions& o, const EvalOptions& eo, const CandidateScene& c,
                int k, const DrawnBox& d, double* area) {
  if (OverlapsSolids(d, *c.solids)) return Exclusion::kOverlap;
  const Plan window = WindowPlan(c.plan, k, o.window);
  for (const Viewpoint& w : window.viewpoints) {
    if (DistanceToBox(w.p, d.box) < o.viewpoint_clearance_m) return Exclusion::kViewpoint;
  }
  Scene truth = c.scene;
  truth.obstacles = {d.box};
  *area = OccludedArea(ViewsOf(truth, window, eo));
  return *area < o.min_occluded_area_m2 ? Exclusion::kNothing : Exclusion::kNone;
}

void CountExclusion(Exclusion why, OcclusionBenchReport* report) {
  ++report->excluded;
  if (why == Exclusion::kOverlap) ++report->excluded_overlap;
  if (why == Exclusion::kViewpoint) ++report->excluded_viewpoint;
  if (why == Exclusion::kNothing) ++report->excluded_nothing;
}

// Draws candidates (a scene serves four before the next is drawn) until o.scenarios are valid,
// counting the attempts and exclusions in `report`.
void DrawScenarios(const OcclusionBenchOptions& o, const EvalOptions& eo,
                   OcclusionBenchReport* report) {
  std::mt19937_64 rng(o.seed);
  CandidateScene c;
  while (static_cast<int>(report->scenarios.size()) < o.scenarios) {
    if (report->attempts >= o.max_attempts) {
      throw std::runtime_error("bench occlusion: only " + std::to_string(report->scenarios.size()) +
                               " valid scenarios in " + std::to_string(o.max_attempts) + " draws");
    }
    if (report->attempts % 4 == 0) DrawScene(o, rng, &c);
    ++report->attempts;
    if (c.plan.viewpoints.empty()) continue;
    const int k = Index(rng, static_cast<int>(c.plan.viewpoints.size()));
    const Viewpoint& vp = c.plan.viewpoints[static_cast<size_t>(k)];
    const std::optional<DrawnBox> d = DrawBox(o, *c.caster, vp, rng);
    if (!d) continue;
    double area = 0.0;
    const Exclusion why = Judge(o, eo, c, k, *d, &area);
    if (why != Exclusion::kNone) {
      CountExclusion(why, report);
      continue;
    }
    OcclusionScenario s;
    s.index = static_cast<int>(report->scenarios.size());
    s.config = c.config;
    s.scene_seed = c.seed;
    s.viewpoint = vp.id;
    s.box = d->box;
    s.occluded_area_m2 = area;
    report->scenarios.push_back(s);
  }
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

namespace {

// Flies every scenario in every mode on o.threads threads; a scenario whose flights throw is
// marked crashed with the error.
void FlyScenarios(const OcclusionBenchOptions& o, const EvalOptions& eo,
                  const OcclusionProgress& progress, OcclusionBenchReport* report) {
  const int total = static_cast<int>(report->scenarios.size());
  std::atomic<int> next{0};
  std::mutex done_mutex;
  int done = 0;
  auto worker = [&] {
    for (int i = next++; i < total; i = next++) {
      OcclusionScenario& s = report->scenarios[static_cast<size_t>(i)];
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
}

}  // namespace

OcclusionBenchReport RunOcclusionBench(const OcclusionBenchOptions& o,
                                       const OcclusionProgress& progress) {
  CheckOptions(o);
  const auto start = std::chrono::steady_clock::now();
  OcclusionBenchReport report;
  EvalOptions eo;
  eo.camera = o.plan.common.camera;
  eo.cell_size_m = o.plan.common.cell_size_m;
  DrawScenarios(o, eo, &report);
  FlyScenarios(o, eo, progress, &report);
  report.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return report;
}

}  // namespace asip
