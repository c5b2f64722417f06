// Google Benchmark of the TSP solver: random 1000-node Euclidean instances solved with a fixed
// budget of perturbation rounds (no time limit), reporting the tour length as a counter.
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "global/tsp.h"

namespace {

asip::TspInstance RandomEuclidean(int n, uint32_t seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(0.0, 10000.0);
  std::vector<Eigen::Vector2d> pts(n);
  for (auto& p : pts) p = {u(gen), u(gen)};
  return asip::TspInstance::FromPoints(std::move(pts), /*round_to_int=*/true);
}

void BM_SolveRandomEuclidean(benchmark::State& state) {
  const asip::TspInstance inst = RandomEuclidean(static_cast<int>(state.range(0)), 42);
  asip::TspOptions opts;
  opts.time_limit_s = 0.0;
  opts.max_iterations = state.range(1);
  double length = 0.0;
  for (auto _ : state) {
    const asip::TspResult r = asip::SolveTsp(inst, opts);
    benchmark::DoNotOptimize(r.tour.data());
    length = r.length;
  }
  state.counters["length"] = benchmark::Counter(length);
  state.counters["n"] = benchmark::Counter(static_cast<double>(state.range(0)));
}
BENCHMARK(BM_SolveRandomEuclidean)
    ->Args({1000, 0})
    ->Args({1000, 10000})
    ->Args({1000, 100000})
    ->Unit(benchmark::kMillisecond);

void BM_SolveRandomAsymmetric(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  std::mt19937 gen(7);
  std::uniform_int_distribution<int> u(1, 1000);
  std::vector<double> m(static_cast<size_t>(n) * n);
  for (auto& c : m) c = u(gen);
  const asip::TspInstance inst = asip::TspInstance::FromMatrix(n, std::move(m));
  asip::TspOptions opts;
  opts.time_limit_s = 0.0;
  opts.max_iterations = state.range(1);
  for (auto _ : state) {
    const asip::TspResult r = asip::SolveTsp(inst, opts);
    benchmark::DoNotOptimize(r.tour.data());
  }
}
BENCHMARK(BM_SolveRandomAsymmetric)->Args({300, 10000})->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
