// Python values to and from JSON, so that an options dict goes through the same readers as
// a config file (the keys of the JSON files, their defaults and their error messages).
#pragma once

#include <pybind11/pybind11.h>

#include <nlohmann/json.hpp>
#include <string>

namespace asip::python {

/// The JSON value of a Python value: None, bool, int, float, str, dict with str keys, list
/// and tuple, numpy scalars and arrays (by their .item() / .tolist()). `where` names the
/// argument in errors. Throws pybind11::type_error "config: asip.viewpoints: set is not a
/// JSON value" for anything else.
nlohmann::ordered_json ToJson(pybind11::handle value, const std::string& where);

/// The Python value of a JSON value (dicts keep the key order).
pybind11::object FromJson(const nlohmann::ordered_json& j);

}  // namespace asip::python
