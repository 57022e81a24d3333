// FuzzyError: every fuzzy::Error and uav::Error arrives in Python with the same message.
#include <exception>

#include <pybind11/pybind11.h>

#include <fuzzy/error.hpp>
#include <uav/error.hpp>

#include "bindings.hpp"

namespace py = pybind11;

namespace fuzzynav::python {

void bind_errors(py::module_& m) {
  static py::exception<fuzzy::Error> error(m, "FuzzyError", PyExc_ValueError);
  error.doc() =
      "Raised for an invalid rulebase, scenario or argument.\n\n"
      "A ValueError carrying the C++ library's message unchanged: it names the place\n"
      "(file, JSON pointer such as ``/inputs/0/terms/2/params``, or ``line:column``\n"
      "inside a rule) and the offending value.";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const fuzzy::Error& e) {
      error(e.what());
    } catch (const uav::Error& e) {
      error(e.what());
    }
  });
}

}  // namespace fuzzynav::python
