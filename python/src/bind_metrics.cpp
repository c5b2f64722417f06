// The classes asip.PlanMetrics, asip.RunMetrics and asip.GsdSummary: what `asip evaluate`
// computes, as attributes, and as the dict its --json prints.
#include <pybind11/stl.h>

#include "bindings.h"
#include "eval/metrics_report.h"
#include "json_value.h"

namespace py = pybind11;

namespace asip::python {
namespace {

/// (kind, detail) pairs.
py::list Violations(const std::vector<Violation>& v) {
  py::list out;
  for (const Violation& x : v) out.append(py::make_tuple(x.kind, x.detail));
  return out;
}

/// The attributes both metrics classes have.
template <typename M>
void CommonFields(py::class_<M>& c) {
  c.def_readonly("coverage", &M::coverage,
                 "Fraction of the target area seen, in [0, 1] (at GSD <= the limit when set).")
      .def_readonly("coverage_any_gsd", &M::coverage_any_gsd, "The same at any GSD, in [0, 1].")
      .def_readonly("gsd", &M::gsd, "Best-view GSD and incidence of the covered cells.")
      .def_property_readonly(
          "camera", [](const M& m) { return FromJson(CameraToJson(m.camera)); },
          "The camera the coverage was computed with (dict of the camera keys).")
      .def_property_readonly(
          "violations", [](const M& m) { return Violations(m.violations); },
          "The checks that failed, as (kind, detail) tuples.")
      .def_readonly("length_m", &M::length_m, "Length of the path [m].")
      .def_readonly("mean_abs_dyaw_rad", &M::mean_abs_dyaw_rad,
                    "Mean |yaw change| between consecutive viewpoints or visits [rad].")
      .def(
          "to_dict", [](const M& m) { return FromJson(MetricsToJson(PlanOrRunMetrics(m))); },
          "The metrics as `asip evaluate --json` prints them.")
      .def("__str__", [](const M& m) { return FormatMetrics(PlanOrRunMetrics(m)); });
}

}  // namespace

void BindMetrics(py::module_& m) {
  py::class_<GsdSummary>(m, "GsdSummary", "Ground sampling distance of the covered cells.")
      .def_readonly("limit_mm", &GsdSummary::limit_mm,
                    "The limit counted against [mm/px]; 0: none.")
      .def_readonly("median_mm", &GsdSummary::median_mm, "Median best GSD of seen cells [mm/px].")
      .def_readonly("p95_mm", &GsdSummary::p95_mm, "Its 95th percentile [mm/px].")
      .def_readonly("mean_incidence_deg", &GsdSummary::mean_incidence_deg,
                    "Mean incidence of the best views of the covered cells [deg].");

  py::class_<PlanMetrics> plan(m, "PlanMetrics", "The metrics of a plan (SPEC section 4).");
  CommonFields(plan);
  plan.def_readonly("flight_time_s", &PlanMetrics::flight_time_s,
                    "Estimated flight time in stop mode [s].")
      .def_readonly("n_viewpoints", &PlanMetrics::n_viewpoints, "Number of viewpoints.");

  py::class_<RunMetrics> run(m, "RunMetrics", "The metrics of a run (SPEC section 4).");
  CommonFields(run);
  run.def_readonly("duration_s", &RunMetrics::duration_s, "Flight duration [s].")
      .def_readonly("n_visits", &RunMetrics::n_visits, "Viewpoints visited.")
      .def_readonly("min_clearance_m", &RunMetrics::min_clearance_m,
                    "Smallest clearance to true walls and obstacles [m].")
      .def_readonly("collisions", &RunMetrics::collisions,
                    "Entries into clearance below the UAV radius.")
      .def_readonly("occluded_region_coverage", &RunMetrics::occluded_region_coverage,
                    "Seen fraction of the occluded cells, -1 when there are none.")
      .def_readonly("unreachable_viewpoints", &RunMetrics::unreachable_viewpoints,
                    "Viewpoints the flight skipped (as the run reports).")
      .def_readonly("wall_time_s", &RunMetrics::wall_time_s,
                    "Computation time of the flight [s] (as the run reports).");
}

}  // namespace asip::python
