// The Python module `asip`: scenes, plans, runs and their metrics from Python, through the
// same library calls as the command line. Bad input raises OSError when the file system
// refuses (a missing file, an unwritable folder) and ValueError otherwise, with the library's
// one-line message; a failure of the computation raises RuntimeError.
#include <pybind11/pybind11.h>

#include <exception>

#include "bindings.h"
#include "common/error.h"

namespace py = pybind11;

PYBIND11_MODULE(asip, m) {
  m.doc() =
      "asip: plan, fly and evaluate UAV surface inspections of indoor spaces. Options are "
      "dicts with the keys of the JSON config files; arrays are numpy views of the results.";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const asip::FileError& e) {
      PyErr_SetString(PyExc_OSError, e.what());
    } catch (const asip::InputError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });
  asip::python::BindWorld(m);
  asip::python::BindMetrics(m);
  asip::python::BindFunctions(m);
}
