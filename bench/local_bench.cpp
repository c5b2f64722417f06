// Microbenchmarks of the local planner: one warm-started MPC step of a closed-loop flight along
// a cluster trajectory past obstacles, and one B-spline optimisation of a 10-viewpoint cluster.
#include <benchmark/benchmark.h>

#include <vector>

#include "local/bspline_optimizer.h"
#include "local/collision_field.h"
#include "local/mpc.h"

namespace asip {
namespace {

// Ten viewpoints zig-zagging 1.5 m from a wall, with an unmapped box between two of them.
std::vector<Vec3> ClusterViewpoints() {
  std::vector<Vec3> vps;
  for (int i = 0; i < 10; ++i) vps.push_back(Vec3(1.0 * i, 0.8 * (i % 2), 1.5));
  return vps;
}

const ShapeField& Obstacles() {
  static const ShapeField field({{Vec3(-1, 2.0, 0), Vec3(11, 2.2, 3)},        // the inspected wall
                                 {Vec3(4.3, -0.1, 0), Vec3(4.7, 0.3, 2.5)}},  // a pallet stack
                                {}, 0.1);
  return field;
}

void BM_BsplineCluster(benchmark::State& state) {
  const std::vector<Vec3> vps = ClusterViewpoints();
  StaticPlanResult r;
  for (auto _ : state) {
    r = PlanStaticTrajectory(vps, Obstacles());
    benchmark::DoNotOptimize(r);
  }
  state.counters["attempts"] = r.attempts;
  state.counters["lbfgs_iters"] = r.iterations;
  state.counters["ctrl_pts"] = r.trajectory ? r.trajectory->num_control_points() : 0;
  state.counters["optimized"] = r.status == StaticPlanStatus::kOptimized;
}
BENCHMARK(BM_BsplineCluster)->Unit(benchmark::kMillisecond);

void BM_MpcStep(benchmark::State& state) {
  const StaticPlanResult plan = PlanStaticTrajectory(ClusterViewpoints(), Obstacles());
  const UniformBSpline& traj = *plan.trajectory;
  MpcController mpc;
  const MpcOptions& o = mpc.options();
  const MpcState start{traj.Evaluate(0), Vec3::Zero()};
  MpcState x = start;
  double t = 0.0;
  int64_t iterations = 0, solves = 0, planes = 0;
  for (auto _ : state) {
    const MpcSolution s = mpc.Solve(x, SampleReference(traj, t, o.horizon, o.dt), Obstacles());
    benchmark::DoNotOptimize(s);
    iterations += s.qp_iterations;
    planes += s.num_planes;
    ++solves;
    x = {x.p + o.dt * x.v + 0.5 * o.dt * o.dt * s.a.front(), x.v + o.dt * s.a.front()};
    t += o.dt;
    if (t > traj.duration()) {  // fly the cluster again from a cold start
      state.PauseTiming();
      mpc.Reset();
      x = start;
      t = 0.0;
      state.ResumeTiming();
    }
  }
  state.counters["qp_iters"] = static_cast<double>(iterations) / std::max<int64_t>(1, solves);
  state.counters["planes"] = static_cast<double>(planes) / std::max<int64_t>(1, solves);
}
BENCHMARK(BM_MpcStep)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace asip

BENCHMARK_MAIN();
