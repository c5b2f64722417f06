// Global planning benchmark (see bench_global.h).
#include "harness/bench_global.h"

#include <algorithm>
#include <cmath>
#include <limits>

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

namespace {

// The ratios of each row of `config` to the better (lower) baseline figure of that config.
void SetBaselineRatios(int config, std::vector<GlobalBenchRow>* rows) {
  const double inf = std::numeric_limits<double>::infinity();
  double ft = inf, dyaw = inf, len = inf;
  for (const GlobalBenchRow& r : *rows) {
    if (r.config != config || (r.method != "fc-style" && r.method != "hcpp-style")) continue;
    ft = std::min(ft, r.flight_time_s_mean);
    dyaw = std::min(dyaw, r.dyaw_rad_mean);
    len = std::min(len, r.length_m_mean);
  }
  auto ratio = [](double x, double base) {
    return std::isfinite(base) && base > 0 ? x / base : 0.0;
  };
  for (GlobalBenchRow& r : *rows) {
    if (r.config != config) continue;
    r.flight_time_ratio = ratio(r.flight_time_s_mean, ft);
    r.dyaw_ratio = ratio(r.dyaw_rad_mean, dyaw);
    r.length_ratio = ratio(r.length_m_mean, len);
  }
}

}  // namespace

GlobalBenchReport RunGlobalBench(const GlobalBenchOptions& o, const BenchProgress& progress) {
  const std::vector<std::string> methods = o.methods.empty() ? PlannerMethods() : o.methods;
  GlobalBenchReport report;
  const int total = static_cast<int>(o.configs.size() * methods.size()) * o.instances;
  EvalOptions eval;
  eval.camera = o.plan.common.camera;
  eval.cell_size_m = o.plan.common.cell_size_m;
  eval.uav = o.plan.common.uav;
  eval.gsd_max_mm = o.gsd_mm;
  int done = 0;
  for (int config : o.configs) {
    for (int i = 0; i < o.instances; ++i) {
      GeneratorOptions g;
      g.config = config;
      g.seed = o.seed + static_cast<uint64_t>(i);
      const Scene scene = GenerateScene(g);
      for (const std::string& method : methods) {
        const Plan plan = PlanScene(scene, method, o.plan);
        CoverageMap map;
        const PlanMetrics m = EvaluatePlan(scene, plan, eval, &map);
        const double area_at_gsd = m.gsd.coverage_at_limit * map.target_area_m2;
        GlobalBenchSample s{config,
                            g.seed,
                            method,
                            m.coverage_any_gsd,
                            m.length_m,
                            m.mean_abs_dyaw_rad,
                            plan.metrics.value("plan_time_s", 0.0),
                            m.n_viewpoints,
                            m.flight_time_s,
                            m.gsd.coverage_at_limit,
                            m.gsd.mean_incidence_deg,
                            m.gsd.median_mm,
                            area_at_gsd > 0 ? m.flight_time_s / area_at_gsd : 0.0,
                            m.gsd.histogram};
        if (plan.metrics.contains("sorties")) {
          s.sorties = plan.metrics["sorties"]["count"].get<int>();
          s.sorties_flight_time_s = plan.metrics["sorties"]["flight_time_s"].get<double>();
        }
        report.samples.push_back(s);
        if (progress) progress(++done, total, s);
      }
    }
    for (const std::string& method : methods) {
      std::vector<double> cov, len, dyaw, t, nv, ft, cg, inc, gm, spm;
      std::vector<GsdHistogram> hist;
      std::vector<double> sorties, sortie_ratio;
      for (const auto& s : report.samples) {
        if (s.config != config || s.method != method) continue;
        cov.push_back(s.coverage);
        len.push_back(s.length_m);
        dyaw.push_back(s.dyaw_rad);
        t.push_back(s.plan_time_s);
        nv.push_back(s.n_viewpoints);
        ft.push_back(s.flight_time_s);
        cg.push_back(s.coverage_at_gsd);
        inc.push_back(s.mean_incidence_deg);
        gm.push_back(s.gsd_median_mm);
        spm.push_back(s.s_per_m2_at_gsd);
        hist.push_back(s.gsd_histogram);
        sorties.push_back(s.sorties);
        sortie_ratio.push_back(s.flight_time_s > 0 ? s.sorties_flight_time_s / s.flight_time_s : 0);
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
      std::tie(r.flight_time_s_mean, r.flight_time_s_std) = MeanStd(ft);
      std::tie(r.coverage_at_gsd_mean, r.coverage_at_gsd_std) = MeanStd(cg);
      r.mean_incidence_deg_mean = MeanStd(inc).first;
      r.gsd_median_mm_mean = MeanStd(gm).first;
      r.s_per_m2_at_gsd_mean = MeanStd(spm).first;
      r.gsd_histogram = MeanGsdHistogram(hist);
      r.sorties_mean = MeanStd(sorties).first;
      r.sortie_ratio_mean = MeanStd(sortie_ratio).first;
      r.sortie_ratio_max =
          sortie_ratio.empty() ? 0.0 : *std::max_element(sortie_ratio.begin(), sortie_ratio.end());
      report.rows.push_back(r);
    }
    SetBaselineRatios(config, &report.rows);
  }
  return report;
}

}  // namespace asip
