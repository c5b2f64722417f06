// Global planning benchmark (see bench_global.h).
#include "harness/bench_global.h"

#include <algorithm>
#include <cmath>

#include "eval/evaluate.h"
#include "world/generator.h"

namespace asip {

std::pair<double, double> MeanStd(const std::vector<double>& v) {
  if (v.empty()) return {0.0, 0.0};
  double m = 0.0;
  for (double x : v) m += x;
  m /= static_cast<double>(v.size());
  double s = 0.0;
  for (double x : v) s += (x - m) * (x - m);
  return {m, std::sqrt(s / static_cast<double>(v.size()))};
}

GlobalBenchReport RunGlobalBench(const GlobalBenchOptions& o, const BenchProgress& progress) {
  const std::vector<std::string> methods = o.methods.empty() ? PlannerMethods() : o.methods;
  GlobalBenchReport report;
  const int total = static_cast<int>(o.configs.size() * methods.size()) * o.instances;
  EvalOptions eval;
  eval.camera = o.plan.common.camera;
  eval.cell_size_m = o.plan.common.cell_size_m;
  int done = 0;
  for (int config : o.configs) {
    for (int i = 0; i < o.instances; ++i) {
      GeneratorOptions g;
      g.config = config;
      g.seed = o.seed + static_cast<uint64_t>(i);
      const Scene scene = GenerateScene(g);
      for (const std::string& method : methods) {
        const Plan plan = PlanScene(scene, method, o.plan);
        const PlanMetrics m = EvaluatePlan(scene, plan, eval);
        GlobalBenchSample s{config,
                            g.seed,
                            method,
                            m.coverage,
                            m.length_m,
                            m.mean_abs_dyaw_rad,
                            plan.metrics.value("plan_time_s", 0.0),
                            m.n_viewpoints};
        report.samples.push_back(s);
        if (progress) progress(++done, total, s);
      }
    }
    for (const std::string& method : methods) {
      std::vector<double> cov, len, dyaw, t, nv;
      for (const auto& s : report.samples) {
        if (s.config != config || s.method != method) continue;
        cov.push_back(s.coverage);
        len.push_back(s.length_m);
        dyaw.push_back(s.dyaw_rad);
        t.push_back(s.plan_time_s);
        nv.push_back(s.n_viewpoints);
      }
      GlobalBenchRow r;
      r.config = config;
      r.method = method;
      r.instances = static_cast<int>(cov.size());
      std::tie(r.coverage_mean, r.coverage_std) = MeanStd(cov);
      std::tie(r.length_m_mean, r.length_m_std) = MeanStd(len);
      std::tie(r.dyaw_rad_mean, r.dyaw_rad_std) = MeanStd(dyaw);
      r.plan_time_s_mean = MeanStd(t).first;
      r.plan_time_s_max = t.empty() ? 0.0 : *std::max_element(t.begin(), t.end());
      r.viewpoints_mean = MeanStd(nv).first;
      report.rows.push_back(r);
    }
  }
  return report;
}

}  // namespace asip
