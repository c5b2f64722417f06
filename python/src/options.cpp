// The option arguments of the module's functions (see options.h).
#include "options.h"

#include <fmt/format.h>

#include "config/plan_options_json.h"
#include "config/sim_options_json.h"
#include "eval/metrics_report.h"
#include "json_value.h"

namespace py = pybind11;

namespace asip::python {
namespace {

/// Calls from_path(path) for a path, from_json(json, name) for a dict, and returns
/// `defaults` for None; a TypeError for any other value.
template <typename T, typename FromPath, typename FromJson>
T Read(py::handle value, const std::string& name, T defaults, FromPath&& from_path,
       FromJson&& from_json) {
  if (value.is_none()) return defaults;
  if (const std::optional<std::string> path = PathOf(value)) return from_path(*path);
  if (!py::isinstance<py::dict>(value)) {
    throw py::type_error(
        fmt::format("{}: expected a dict of options or the path of a JSON file, got {}", name,
                    py::str(py::type::handle_of(value).attr("__qualname__")).cast<std::string>()));
  }
  return from_json(ToJson(value, name), name);
}

}  // namespace

std::optional<std::string> PathOf(py::handle value) {
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  const py::module_ os = py::module_::import("os");
  if (py::isinstance(value, os.attr("PathLike"))) {
    const py::object path = os.attr("fspath")(value);
    if (py::isinstance<py::str>(path)) return path.cast<std::string>();
  }
  return std::nullopt;
}

GlobalPlanOptions PlanOptionsArg(py::handle config, const std::string& name) {
  return Read<GlobalPlanOptions>(
      config, name, {}, [](const std::string& p) { return LoadPlanOptions(p); },
      [](const nlohmann::ordered_json& j, const std::string& n) {
        return PlanOptionsFromJson(j, n);
      });
}

SimOptions SimOptionsArg(py::handle sim_config, const std::string& name, const SimOptions& base) {
  return Read<SimOptions>(
      sim_config, name, base, [&base](const std::string& p) { return LoadSimOptions(p, base); },
      [&base](const nlohmann::ordered_json& j, const std::string& n) {
        return SimOptionsFromJson(j, n, base);
      });
}

EvalOptions EvalConfigArg(py::handle config, const std::string& name) {
  return Read<EvalOptions>(
      config, name, {}, [](const std::string& p) { return LoadEvalConfig(p); },
      [](const nlohmann::ordered_json& j, const std::string& n) {
        return EvalConfigFromJson(j, n);
      });
}

std::optional<CameraModel> CameraArg(py::handle camera, const std::string& name) {
  return Read<std::optional<CameraModel>>(
      camera, name, std::nullopt,
      [](const std::string& p) -> std::optional<CameraModel> { return LoadCameraFile(p); },
      [](const nlohmann::ordered_json& j, const std::string& n) -> std::optional<CameraModel> {
        return CameraFromConfig(j, n);
      });
}

}  // namespace asip::python
