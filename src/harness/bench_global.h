// The harness behind `asip bench global`: every planning method on the same generated scenes
// (configs x instances), scored by the independent evaluator, summarised like the paper's
// Table I (mean +- std of coverage, length, |dyaw|, and plan time per config and method).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "eval/view_quality.h"
#include "global/planner.h"

namespace asip {

struct GlobalBenchOptions {
  std::vector<int> configs = {1, 2, 3, 4, 5};  ///< scene configurations (SPEC section 5)
  int instances = 10;                          ///< scenes per configuration
  uint64_t seed = 1;                           ///< instance i of a config uses seed + i
  std::vector<std::string> methods;            ///< empty: every method of PlannerMethods()
  GlobalPlanOptions plan;                      ///< the same options for every method
  double gsd_mm = 6.0;  ///< GSD limit of the view-quality columns; 0: those count any GSD [mm/px]
};

/// One plan's figures.
struct GlobalBenchSample {
  int config = 0;
  uint64_t seed = 0;
  std::string method;
  double coverage = 0.0, length_m = 0.0, dyaw_rad = 0.0, plan_time_s = 0.0;
  int n_viewpoints = 0;
  double flight_time_s = 0.0;          ///< SPEC section 4, stop mode [s]
  double coverage_at_gsd = 0.0;        ///< coverage at GSD <= gsd_mm
  double mean_incidence_deg = 0.0;     ///< best views of the cells covered at that GSD [deg]
  double gsd_median_mm = 0.0;          ///< median best-view GSD of the seen cells [mm/px]
  double s_per_m2_at_gsd = 0.0;        ///< flight time per m^2 covered at that GSD [s/m^2]
  GsdHistogram gsd_histogram;          ///< best-view GSD of the target cells
  int sorties = 0;                     ///< with plan.common.sorties on: sorties of the split
  double sorties_flight_time_s = 0.0;  ///< their total flight time, returns included [s]
};

struct GlobalBenchRow {
  int config = 0;
  std::string method;
  int instances = 0;
  double coverage_mean = 0, coverage_std = 0, length_m_mean = 0, length_m_std = 0;
  double dyaw_rad_mean = 0, dyaw_rad_std = 0, plan_time_s_mean = 0, plan_time_s_max = 0;
  double viewpoints_mean = 0;
  double flight_time_s_mean = 0, flight_time_s_std = 0;
  double coverage_at_gsd_mean = 0, coverage_at_gsd_std = 0;
  double mean_incidence_deg_mean = 0, gsd_median_mm_mean = 0, s_per_m2_at_gsd_mean = 0;
  GsdHistogram gsd_histogram;  ///< MeanGsdHistogram of the samples'
  /// Ratios of the means to the better baseline's in the config (the lower of fc-style and
  /// hcpp-style for each figure); 0 when neither baseline was run.
  double flight_time_ratio = 0, dyaw_ratio = 0, length_ratio = 0;
  /// With sorties: mean count, and the mean and largest ratio of the sorties' total flight
  /// time to the single flight's (both the plan's estimate).
  double sorties_mean = 0, sortie_ratio_mean = 0, sortie_ratio_max = 0;
};

struct GlobalBenchReport {
  std::vector<GlobalBenchSample> samples;
  std::vector<GlobalBenchRow> rows;  ///< per config, then method in the order given
};

/// Called after each plan with (done, total, sample).
using BenchProgress = std::function<void(int, int, const GlobalBenchSample&)>;

GlobalBenchReport RunGlobalBench(const GlobalBenchOptions& options,
                                 const BenchProgress& progress = {});

/// Mean and (population) standard deviation.
std::pair<double, double> MeanStd(const std::vector<double>& v);

}  // namespace asip
