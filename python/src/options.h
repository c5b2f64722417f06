// The option arguments of the module's functions: None (the defaults), a dict with the keys
// of the JSON config file, or the path of such a file. A dict goes through the file's own
// reader with the argument's name in place of the file name, so its defaults and errors are
// the file's: {"cell_size_m": -1} fails as "config: cell_size_m: ..." where the file
// cfg.json fails as "cfg.json: cell_size_m: ...".
#pragma once

#include <pybind11/pybind11.h>

#include <optional>
#include <string>

#include "eval/evaluate.h"
#include "global/planner.h"
#include "sim/sim_options.h"

namespace asip::python {

/// The path a str or os.PathLike names; nullopt for any other value.
std::optional<std::string> PathOf(pybind11::handle value);

/// `asip plan --config`: PlanOptionsFromJson / LoadPlanOptions.
GlobalPlanOptions PlanOptionsArg(pybind11::handle config, const std::string& name);
/// `asip simulate --sim-config`: SimOptionsFromJson / LoadSimOptions over `base`.
SimOptions SimOptionsArg(pybind11::handle sim_config, const std::string& name,
                         const SimOptions& base = {});
/// `asip evaluate --config`: EvalConfigFromJson / LoadEvalConfig.
EvalOptions EvalConfigArg(pybind11::handle config, const std::string& name);
/// `asip evaluate --camera`: CameraFromConfig / LoadCameraFile; nullopt for None.
std::optional<CameraModel> CameraArg(pybind11::handle camera, const std::string& name);

}  // namespace asip::python
