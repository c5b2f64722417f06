// The module's functions: each makes the library calls of the matching `asip` subcommand
// (apps/asip/cmd_*.cpp), with the GIL released while planning, flying and evaluating.
#include <fmt/format.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "bindings.h"
#include "config/plan_options_json.h"
#include "config/sim_options_json.h"
#include "eval/metrics_report.h"
#include "eval/run_metrics.h"
#include "formats/plan_json.h"
#include "formats/scene_json.h"
#include "global/planner.h"
#include "options.h"
#include "sim/mission.h"
#include "sim/resume.h"
#include "world/generator.h"

namespace py = pybind11;

namespace asip::python {
namespace {

Scene Generate(int config, uint64_t seed, int obstacles, int defects, double scale) {
  GeneratorOptions o;
  o.config = config;
  o.seed = seed;
  o.obstacles = obstacles;
  o.defects = defects;
  o.scale = scale;
  return GenerateScene(o);
}

Plan PlanOf(const Scene& scene, const std::string& method, py::handle config) {
  const GlobalPlanOptions options = PlanOptionsArg(config, "config");
  py::gil_scoped_release release;
  return PlanScene(scene, method, options);
}

/// A plan or run given as an object or as the path of its file, and the name its errors use.
std::pair<PlanOrRun, std::string> PlanOrRunArg(py::handle value) {
  if (const std::optional<std::string> path = PathOf(value)) return {LoadPlanOrRun(*path), *path};
  if (py::isinstance<Plan>(value)) return {value.cast<Plan>(), "plan"};
  if (py::isinstance<Run>(value)) return {value.cast<Run>(), "run"};
  throw py::type_error(fmt::format(
      "plan_or_run: expected an asip.Plan, an asip.Run or the path of their file, got {}",
      py::str(py::type::handle_of(value).attr("__qualname__")).cast<std::string>()));
}

py::object Evaluate(const Scene& scene, py::handle plan_or_run, py::handle camera,
                    py::handle config, double gsd_mm) {
  if (!(gsd_mm >= 0.0 && gsd_mm <= 1000.0)) {
    throw py::value_error(fmt::format("gsd_mm: {} is not in [0, 1000]", gsd_mm));
  }
  const auto [input, file] = PlanOrRunArg(plan_or_run);
  const EvalOptions base = EvalConfigArg(config, "config");
  EvalOverrides overrides;
  overrides.gsd_max_mm = gsd_mm;
  overrides.camera = CameraArg(camera, "camera");
  PlanOrRunMetrics m;
  {
    py::gil_scoped_release release;
    m = EvaluatePlanOrRun(scene, input, base, file, overrides);
  }
  return std::visit([](auto& x) { return py::cast(std::move(x)); }, m);
}

Run Simulate(const Scene& scene, const Plan* plan, py::handle sim_config, const Run* resume) {
  if (resume) {  // as `asip simulate --resume`: the run's plan and options, then sim_config's
    if (plan) throw py::value_error("plan and resume: a resumed run flies the plan inside it");
    const SimOptions options =
        SimOptionsArg(sim_config, "sim_config", ResumeOptionsOf(*resume, "resume"));
    py::gil_scoped_release release;
    SimResult r = ResumeMission(scene, *resume, "resume", options);
    FillRunMetrics(scene, &r);
    return std::move(r.run);
  }
  const SimOptions options = SimOptionsArg(sim_config, "sim_config");
  py::gil_scoped_release release;
  // As `asip simulate` without --plan: the scene planned with asip's defaults.
  const Plan planned = plan ? Plan{} : PlanScene(scene, "asip", GlobalPlanOptions{});
  SimResult r = RunMission(scene, plan ? *plan : planned, options);
  FillRunMetrics(scene, &r);
  return std::move(r.run);
}

}  // namespace

void BindFunctions(py::module_& m) {
  m.def(
      "load_scene", [](const std::filesystem::path& p) { return LoadScene(p.string()); },
      py::arg("path"), "Reads a scene file (asip-scene/1).");
  m.def("generate", &Generate, py::arg("config"), py::arg("seed") = 1, py::arg("obstacles") = 0,
        py::kw_only(), py::arg("defects") = 0, py::arg("scale") = 1.0,
        "A benchmark scene (as `asip generate`): configuration 1-5, seed, hidden obstacle "
        "boxes, cracks, area scale.");
  m.def("plan", &PlanOf, py::arg("scene"), py::arg("method") = "asip",
        py::arg("config") = py::none(),
        "Plans the scene (as `asip plan`). method: asip, asip-paper, flat, fc-style, "
        "hcpp-style. config: None, a dict with the keys of a --config file, or its path.");
  m.def("evaluate", &Evaluate, py::arg("scene"), py::arg("plan_or_run"),
        py::arg("camera") = py::none(), py::kw_only(), py::arg("config") = py::none(),
        py::arg("gsd_mm") = 0.0,
        "The metrics of a plan or run (as `asip evaluate`): a PlanMetrics or RunMetrics. "
        "camera: None, a dict of camera keys or the path of such a file; config: the "
        "settings used where the file records none; gsd_mm: the GSD limit [mm/px], 0 off.");
  m.def("simulate", &Simulate, py::arg("scene"), py::arg("plan") = py::none(),
        py::arg("sim_config") = py::none(), py::kw_only(), py::arg("resume") = py::none(),
        "Flies the plan in the scene's true world (as `asip simulate`); a Run with every "
        "metric of asip-run/1. plan None: the scene planned with asip's defaults. "
        "sim_config: None, a dict with the keys of a --sim-config file, or its path. "
        "resume: an interrupted Run to continue (as --resume; then no plan): its plan's "
        "viewpoints left, from where it stopped, with its options under sim_config's; the "
        "whole mission is returned."),
      m.def(
          "load",
          [](const std::filesystem::path& p) -> py::object {
            PlanOrRun pr = LoadPlanOrRun(p.string());
            return std::visit([](auto& x) { return py::cast(std::move(x)); }, pr);
          },
          py::arg("path"), "Reads a plan (asip-plan/1) or run (asip-run/1) file.");
  m.def(
      "load_plan", [](const std::filesystem::path& p) { return LoadPlan(p.string()); },
      py::arg("path"), "Reads a plan file (asip-plan/1).");
  m.def(
      "load_run", [](const std::filesystem::path& p) { return LoadRun(p.string()); },
      py::arg("path"), "Reads a run file (asip-run/1).");
  m.def(
      "save", [](const Plan& x, const std::filesystem::path& p) { SavePlan(x, p.string()); },
      py::arg("plan"), py::arg("path"), "Writes a plan file, atomically.");
  m.def(
      "save", [](const Run& x, const std::filesystem::path& p) { SaveRun(x, p.string()); },
      py::arg("run"), py::arg("path"), "Writes a run file, atomically.");
  m.def(
      "save", [](const Scene& x, const std::filesystem::path& p) { SaveScene(x, p.string()); },
      py::arg("scene"), py::arg("path"), "Writes a scene file, atomically.");
  m.def("planner_methods", &PlannerMethods, "The method names plan() takes.");
}

}  // namespace asip::python
