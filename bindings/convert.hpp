#pragma once

/// Conversions shared by the bind_*.cpp files (Python objects <-> C++ values). No computation.

#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <fuzzy/error.hpp>
#include <fuzzy/term.hpp>

namespace fuzzynav::python {

/// Numbers in reprs as the C++ side prints them.
using fuzzy::format_number;

/// Applies `f` to every element of `x` (a Python number or anything numpy converts to a float64
/// array): a float for a number, otherwise a new array of x's shape.
template <typename F>
pybind11::object map_array(const pybind11::object& x, F&& f) {
  namespace py = pybind11;
  if (py::isinstance<py::float_>(x) || py::isinstance<py::int_>(x)) {
    return py::float_(f(x.cast<double>()));
  }
  const auto in = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(x);
  if (!in) throw fuzzy::Error("expected a number or an array of numbers");
  std::vector<py::ssize_t> shape(in.shape(), in.shape() + in.ndim());
  py::array_t<double> out(shape);
  const double* src = in.data();
  double* dst = out.mutable_data();
  const auto n = static_cast<std::size_t>(in.size());
  for (std::size_t i = 0; i < n; ++i) dst[i] = f(src[i]);
  return out;
}

/// The term called `name` among `terms` of `variable`; fuzzy::Error listing the terms otherwise.
inline const fuzzy::Term& find_term(const std::vector<fuzzy::Term>& terms,
                                    const std::string& variable, const std::string& name) {
  std::string list;
  for (const fuzzy::Term& t : terms) {
    if (t.name == name) return t;
    list += (list.empty() ? "" : ", ") + t.name;
  }
  throw fuzzy::Error("unknown term '" + name + "' of '" + variable + "' (terms: " + list + ")");
}

/// JSON text from a str, or from a dict/list through the json module.
inline std::string json_text(const pybind11::object& source) {
  namespace py = pybind11;
  if (py::isinstance<py::str>(source)) return source.cast<std::string>();
  if (py::isinstance<py::dict>(source)) {
    return py::module_::import("json").attr("dumps")(source).cast<std::string>();
  }
  throw fuzzy::Error("expected JSON text (str) or a dict, got " +
                     std::string(py::str(source.get_type().attr("__name__"))));
}

}  // namespace fuzzynav::python
