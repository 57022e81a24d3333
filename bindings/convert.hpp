#pragma once

/// Conversions shared by the bind_*.cpp files (Python objects <-> C++ values). No computation.

#include <array>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <fuzzy/engine_spec.hpp>
#include <fuzzy/error.hpp>
#include <fuzzy/json.hpp>
#include <fuzzy/term.hpp>
#include <support/file.hpp>

namespace fuzzynav::python {

/// Numbers in reprs as the C++ side prints them.
using fuzzy::format_number;

inline pybind11::array_t<double> numbers(const pybind11::handle& value, std::string_view where,
                                         std::string_view name);

/// Applies `f` to every element of `x` (a Python number or an array of numbers, as numbers()
/// takes them: text is an error, not parsed): a float for a number, otherwise a new array of
/// x's shape.
template <typename F>
pybind11::object map_array(const pybind11::object& x, F&& f) {
  namespace py = pybind11;
  if (py::isinstance<py::float_>(x) || py::isinstance<py::int_>(x)) {
    return py::float_(f(x.cast<double>()));
  }
  const auto in = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(
      numbers(x, "membership", "x"));
  if (!in) throw fuzzy::Error("membership: expected a number or an array of numbers");
  std::vector<py::ssize_t> shape(in.shape(), in.shape() + in.ndim());
  py::array_t<double> out(shape);
  const double* src = in.data();
  double* dst = out.mutable_data();
  const auto n = static_cast<std::size_t>(in.size());
  for (std::size_t i = 0; i < n; ++i) dst[i] = f(src[i]);
  return out;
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

/// The class of a plain value type `T`: named by its public module (`module`, e.g.
/// "fuzzynav", also in the signatures pybind11 writes into the docstrings that follow), with
/// copy.copy and copy.deepcopy through T's copy constructor.
template <typename T>
pybind11::class_<T> value_class(pybind11::handle scope, const char* name, const char* doc,
                                const char* module) {
  namespace py = pybind11;
  py::class_<T> cls(scope, name, doc);
  cls.attr("__module__") = module;
  cls.def("__copy__", [](const T& self) { return T(self); });
  cls.def(
      "__deepcopy__", [](const T& self, const py::dict&) { return T(self); }, py::arg("memo"));
  return cls;
}

/// The extensions of the rulebase formats, for support::looks_like_file_path.
inline constexpr std::array<std::string_view, 4> k_rulebase_extensions = {".json", ".fll", ".fis",
                                                                          ".fcl"};

/// Whether `text`, given where JSON text was expected, reads as a file path instead.
inline bool looks_like_path(const std::string& text) {
  return support::looks_like_file_path(text, k_rulebase_extensions);
}

/// fuzzy::from_json on a str or dict; a str that is a file path gets a hint toward `load`.
inline fuzzy::EngineSpec spec_from_json(const pybind11::object& source, const char* load) {
  if (pybind11::isinstance(source, pybind11::module_::import("os").attr("PathLike"))) {
    throw fuzzy::Error("from_json: got the path '" + pybind11::str(source).cast<std::string>() +
                       "'; from_json takes JSON text or a dict, use " + load + "(path) for files");
  }
  const std::string text = json_text(source);
  try {
    return fuzzy::from_json(text);
  } catch (const fuzzy::Error& err) {
    if (!looks_like_path(text)) throw;
    throw fuzzy::Error("from_json: '" + text +
                       "' looks like a file path; from_json takes JSON text (or a dict), use " +
                       load + "(path) for files (" + err.what() + ")");
  }
}

/// Lets every pickle protocol use the __getstate__/__setstate__ of py::pickle on `cls`:
/// pybind11's support needs protocol >= 2 (0 and 1 go through copyreg's reconstructor, which
/// terminates the interpreter). __reduce__ returns what protocol 2 does: (copyreg.__newobj__,
/// (type,), state).
template <typename Class>
void reduce_by_state(Class& cls) {
  namespace py = pybind11;
  cls.def("__reduce__", [](const py::object& self) {
    return py::make_tuple(py::module_::import("copyreg").attr("__newobj__"),
                          py::make_tuple(self.get_type()), self.attr("__getstate__")());
  });
}

/// `repr(value)` cut to a length that fits in an error message, and its type's name.
inline std::string describe(const pybind11::handle& value) {
  namespace py = pybind11;
  std::string text = py::repr(value).cast<std::string>();
  if (text.size() > 60) text = text.substr(0, 57) + "...";
  return text + " (" + py::str(value.get_type().attr("__name__")).cast<std::string>() + ")";
}

/// `value` as a double: a Python or numpy number, or a 0-d array. Anything else (a str, None,
/// an array of several values) is fuzzy::Error "where: input 'name' must be a number, got
/// '3' (str)" (an empty name: "the inputs").
inline double number(const pybind11::handle& value, std::string_view where, std::string_view name) {
  namespace py = pybind11;
  // The usual cases first: a float (numpy.float64 is one) or an int.
  if (PyFloat_Check(value.ptr())) return PyFloat_AS_DOUBLE(value.ptr());
  if (PyLong_CheckExact(value.ptr())) {
    const double v = PyLong_AsDouble(value.ptr());
    if (v != -1.0 || !PyErr_Occurred()) return v;
    PyErr_Clear();  // too large for a double: reported below
  }
  if (!value.is_none() && !py::isinstance<py::str>(value) && !py::isinstance<py::bytes>(value)) {
    bool scalar = true;
    if (py::hasattr(value, "ndim")) {
      const py::object ndim = value.attr("ndim");
      scalar = py::isinstance<py::int_>(ndim) && ndim.cast<long>() == 0;
    }
    py::detail::make_caster<double> caster;
    if (scalar && caster.load(value, true)) return py::detail::cast_op<double>(caster);
  }
  throw fuzzy::Error(std::string(where) + ": " +
                     (name.empty() ? "the inputs" : "input '" + std::string(name) + "'") +
                     " must be a number, got " + describe(value));
}

/// `value` (anything numpy converts) as a float64 array of any shape and layout (no copy when
/// it is one). Numbers are taken as they are; an object array element by element through
/// number(), so that None or a str among them is an error rather than NaN; text or other
/// dtypes are fuzzy::Error naming `where` and input `name` (empty: "the inputs").
inline pybind11::array_t<double> numbers(const pybind11::handle& value, std::string_view where,
                                         std::string_view name) {
  namespace py = pybind11;
  const std::string what = std::string(where) + ": " +
                           (name.empty() ? "the inputs" : "input '" + std::string(name) + "'");
  if (py::isinstance<py::str>(value) || py::isinstance<py::bytes>(value) || value.is_none()) {
    throw fuzzy::Error(what + " must be numbers, got " + describe(value));
  }
  py::array a;
  try {
    a = py::module_::import("numpy").attr("asarray")(value);
  } catch (const py::error_already_set&) {
    throw fuzzy::Error(what + " must be numbers, got " + describe(value));
  }
  const char kind = a.dtype().kind();
  if (kind == 'b' || kind == 'i' || kind == 'u' || kind == 'f') {
    return py::array_t<double>::ensure(a);
  }
  if (kind == 'O') {
    py::array_t<double> out(std::vector<py::ssize_t>(a.shape(), a.shape() + a.ndim()));
    double* dst = out.mutable_data();
    py::ssize_t i = 0;
    for (const py::handle item : a.attr("ravel")()) {
      dst[i++] = number(item, where, name);
    }
    return out;
  }
  std::string first;
  if (a.size() > 0) {
    const py::object item = a.attr("ravel")()[py::int_(0)];
    first = ", first " + describe(item);
  }
  throw fuzzy::Error(what + " must be numbers, got an array of dtype " +
                     py::str(a.dtype()).cast<std::string>() + first);
}

/// Calls f(name, value) for every (name, value) pair of `named`: a dict, a Mapping, a pandas
/// Series (its index labels), a pandas DataFrame (its column labels), or another object with
/// column labels (`named[label]` for each label of `named.columns`). False, having called nothing,
/// for anything else. Labels must be str; fuzzy::Error naming `where` otherwise.
template <typename F>
bool for_each_named(const pybind11::handle& named, std::string_view where, F&& f) {
  namespace py = pybind11;
  const auto key = [where](const py::handle& k) {
    if (!py::isinstance<py::str>(k)) {
      throw fuzzy::Error(std::string(where) + ": input names must be str, got " + describe(k));
    }
    return k.cast<std::string>();
  };
  if (py::isinstance<py::dict>(named)) {
    for (const auto& [k, v] : py::reinterpret_borrow<py::dict>(named)) f(key(k), v);
    return true;
  }
  if (py::isinstance<py::array>(named) || py::isinstance<py::str>(named)) return false;
  if (py::hasattr(named, "columns") && !py::hasattr(named, "items") &&
      py::hasattr(named, "__getitem__")) {
    for (const py::handle label : named.attr("columns")) {
      const std::string name = key(label);
      f(name, py::object(named[label]));
    }
    return true;
  }
  static const auto* mapping =
      new py::object(py::module_::import("collections.abc").attr("Mapping"));
  // A pandas Series or DataFrame: items() gives (label, value) or (label, column) pairs, in
  // order, repeated labels included.
  const bool series = py::hasattr(named, "index") && py::hasattr(named, "items") &&
                      (py::hasattr(named, "dtype") || py::hasattr(named, "columns"));
  if (series || py::isinstance(named, *mapping)) {
    for (const py::handle item : named.attr("items")()) {
      const py::object label = item[py::int_(0)];
      f(key(label), py::object(item[py::int_(1)]));
    }
    return true;
  }
  return false;
}

}  // namespace fuzzynav::python
