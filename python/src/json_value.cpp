// Python values to and from JSON (see json_value.h).
#include "json_value.h"

#include <fmt/format.h>

namespace py = pybind11;

namespace asip::python {
namespace {

std::string TypeName(py::handle value) {
  return py::str(py::type::handle_of(value).attr("__qualname__")).cast<std::string>();
}

[[noreturn]] void NotJson(py::handle value, const std::string& where, const std::string& path) {
  throw py::type_error(fmt::format("{}: {}{}{} is not a JSON value", where, path,
                                   path.empty() ? "" : ": ", TypeName(value)));
}

nlohmann::ordered_json Integer(py::handle value, const std::string& where,
                               const std::string& path) {
  // An int beyond 64 bits has no JSON number of nlohmann's; its text would lose digits.
  int overflow = 0;
  const long long v = PyLong_AsLongLongAndOverflow(value.ptr(), &overflow);
  if (overflow == 0) return v;
  if (overflow > 0) {
    const unsigned long long u = PyLong_AsUnsignedLongLong(value.ptr());
    if (!PyErr_Occurred()) return u;
    PyErr_Clear();
  }
  throw py::value_error(fmt::format("{}: {}{}{} does not fit in 64 bits", where, path,
                                    path.empty() ? "" : ": ", py::str(value).cast<std::string>()));
}

nlohmann::ordered_json Convert(py::handle value, const std::string& where,
                               const std::string& path) {
  if (value.is_none()) return nullptr;
  if (py::isinstance<py::bool_>(value)) return value.cast<bool>();
  if (py::isinstance<py::int_>(value)) return Integer(value, where, path);
  if (py::isinstance<py::float_>(value)) return value.cast<double>();
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  if (py::isinstance<py::dict>(value)) {
    nlohmann::ordered_json out = nlohmann::ordered_json::object();
    for (const auto& [k, v] : value.cast<py::dict>()) {
      if (!py::isinstance<py::str>(k)) {
        throw py::type_error(fmt::format("{}: {}{}key {} is not a string", where, path,
                                         path.empty() ? "" : ": ",
                                         py::repr(k).cast<std::string>()));
      }
      const std::string key = k.cast<std::string>();
      out[key] = Convert(v, where, path.empty() ? key : path + "." + key);
    }
    return out;
  }
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    nlohmann::ordered_json out = nlohmann::ordered_json::array();
    size_t i = 0;
    for (py::handle v : value) out.push_back(Convert(v, where, fmt::format("{}[{}]", path, i++)));
    return out;
  }
  const py::module_ numpy = py::module_::import("numpy");
  if (py::isinstance(value, numpy.attr("generic")))
    return Convert(value.attr("item")(), where, path);
  if (py::isinstance(value, numpy.attr("ndarray"))) {
    return Convert(value.attr("tolist")(), where, path);
  }
  NotJson(value, where, path);
}

}  // namespace

nlohmann::ordered_json ToJson(py::handle value, const std::string& where) {
  return Convert(value, where, "");
}

py::object FromJson(const nlohmann::ordered_json& j) {
  switch (j.type()) {
    case nlohmann::ordered_json::value_t::null:
      return py::none();
    case nlohmann::ordered_json::value_t::boolean:
      return py::bool_(j.get<bool>());
    case nlohmann::ordered_json::value_t::number_integer:
      return py::int_(j.get<long long>());
    case nlohmann::ordered_json::value_t::number_unsigned:
      return py::int_(j.get<unsigned long long>());
    case nlohmann::ordered_json::value_t::number_float:
      return py::float_(j.get<double>());
    case nlohmann::ordered_json::value_t::string:
      return py::str(j.get<std::string>());
    case nlohmann::ordered_json::value_t::array: {
      py::list out;
      for (const auto& v : j) out.append(FromJson(v));
      return out;
    }
    case nlohmann::ordered_json::value_t::object: {
      py::dict out;
      for (const auto& [k, v] : j.items()) out[py::str(k)] = FromJson(v);
      return out;
    }
    default:  // binary and discarded values: no file of asip holds them
      return py::none();
  }
}

}  // namespace asip::python
