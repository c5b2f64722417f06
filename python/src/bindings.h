// The parts of the module asip, each adding its classes or functions.
#pragma once

#include <pybind11/pybind11.h>

namespace asip::python {

/// asip.Scene, asip.Plan, asip.Run.
void BindWorld(pybind11::module_& m);
/// asip.PlanMetrics, asip.RunMetrics, asip.GsdSummary.
void BindMetrics(pybind11::module_& m);
/// The functions: load_scene, generate, plan, evaluate, simulate, load, save, ...
void BindFunctions(pybind11::module_& m);

}  // namespace asip::python
