// The description types (fuzzy/engine_spec.hpp and what it holds), for building engines in code.
// Enumerations are exchanged as the rulebase names (strings), as in the JSON format.
#include <cmath>
#include <limits>
#include <optional>
#include <span>
#include <sstream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/operators.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <fuzzy/engine_spec.hpp>
#include <fuzzy/error.hpp>
#include <fuzzy/hedge.hpp>
#include <fuzzy/json.hpp>
#include <fuzzy/names.hpp>
#include <fuzzy/norm.hpp>
#include <fuzzy/rule.hpp>
#include <fuzzy/term.hpp>
#include <fuzzy/variable.hpp>
#include <support/text.hpp>

#include "bindings.hpp"
#include "convert.hpp"

namespace py = pybind11;
using namespace pybind11::literals;
using fuzzynav::support::join;

namespace fuzzynav::python {
namespace {

fuzzy::Shape to_shape(const std::string& s) { return fuzzy::parse_name<fuzzy::Shape>(s); }
fuzzy::TNorm to_tnorm(const std::string& s) { return fuzzy::parse_name<fuzzy::TNorm>(s); }
fuzzy::SNorm to_snorm(const std::string& s) { return fuzzy::parse_name<fuzzy::SNorm>(s); }
fuzzy::Defuzzifier to_defuzzifier(const std::string& s) {
  return fuzzy::parse_name<fuzzy::Defuzzifier>(s);
}
fuzzy::WeightedType to_weighted_type(const std::string& s) {
  return fuzzy::parse_name<fuzzy::WeightedType>(s);
}
fuzzy::Activation::Kind to_activation(const std::string& s) {
  return fuzzy::parse_name<fuzzy::Activation::Kind>(s);
}
fuzzy::Activation::Comparison to_comparison(const std::string& s) {
  return fuzzy::parse_name<fuzzy::Activation::Comparison>(s);
}
fuzzy::Compatibility to_compatibility(const std::string& s) {
  return fuzzy::parse_name<fuzzy::Compatibility>(s);
}

std::optional<fuzzy::SNorm> to_aggregation(const std::optional<std::string>& s) {
  if (!s) return std::nullopt;
  return to_snorm(*s);
}
std::optional<std::string> aggregation_name(const std::optional<fuzzy::SNorm>& s) {
  if (!s) return std::nullopt;
  return std::string(fuzzy::to_string(*s));
}

std::string repr_range(double lo, double hi) {
  return "[" + format_number(lo) + ", " + format_number(hi) + "]";
}

}  // namespace

void bind_spec(py::module_& m) {
  m.attr("SHAPES") = py::tuple(py::cast(fuzzy::names_of<fuzzy::Shape>()));
  m.attr("TNORMS") = py::tuple(py::cast(fuzzy::names_of<fuzzy::TNorm>()));
  m.attr("SNORMS") = py::tuple(py::cast(fuzzy::names_of<fuzzy::SNorm>()));
  m.attr("HEDGES") = py::tuple(py::cast(fuzzy::names_of<fuzzy::Hedge>()));
  m.attr("DEFUZZIFIERS") = py::tuple(py::cast(fuzzy::names_of<fuzzy::Defuzzifier>()));
  m.attr("ACTIVATIONS") = py::tuple(py::cast(fuzzy::names_of<fuzzy::Activation::Kind>()));

  // ------------------------------------------------------------------------------ Term
  value_class<fuzzy::Term>(m, "Term", R"doc(
A named membership function: a shape, its parameters and a height.

Parameters
----------
name : str
    The term's name, as the rules write it.
shape : str
    One of ``fuzzynav.SHAPES`` (``"triangle"``, ``"trapezoid"``, ``"gaussian"``, ...).
params : sequence of float
    The shape's parameters in fuzzylite's order (``docs/json-format.md``).
height : float, optional
    The membership is scaled by it, in (0, 1]. Default 1.
expression : str, optional
    The formula of a ``function`` term (docs/json-format.md).

Notes
-----
Parameters are checked when an `Engine` is built from the spec, with a located message.
)doc",
                           "fuzzynav")
      .def(py::init([](std::string name, const std::string& shape, std::vector<double> params,
                       double height, std::string expression) {
             fuzzy::Term t;
             t.name = std::move(name);
             t.shape = to_shape(shape);
             t.params = std::move(params);
             t.height = height;
             t.expression = std::move(expression);
             return t;
           }),
           "name"_a, "shape"_a, "params"_a = std::vector<double>{}, "height"_a = 1.0,
           "expression"_a = "")
      .def_readwrite("name", &fuzzy::Term::name)
      .def_property(
          "shape", [](const fuzzy::Term& t) { return std::string(fuzzy::to_string(t.shape)); },
          [](fuzzy::Term& t, const std::string& s) { t.shape = to_shape(s); },
          "The shape's rulebase name (str).")
      .def_readwrite("params", &fuzzy::Term::params, "The parameters (list of float, a copy).")
      .def_readwrite("height", &fuzzy::Term::height)
      .def_readwrite("expression", &fuzzy::Term::expression,
                     "The formula of a ``function`` term (empty for other shapes).")
      .def(
          "membership",
          [](const fuzzy::Term& t, const py::object& x) {
            return map_array(x, [&t](double v) { return fuzzy::membership(t, v); });
          },
          "x"_a, R"doc(
The membership of `x` in this term (a ``linear`` term reads no inputs here).

Parameters
----------
x : float or array_like

Returns
-------
float or numpy.ndarray
    Same shape as `x`, values in [0, height]; NaN for NaN.
)doc")
      .def(py::self == py::self)
      .def("__repr__", [](const fuzzy::Term& t) {
        std::string p;
        for (const double v : t.params) p += (p.empty() ? "" : ", ") + format_number(v);
        std::string out =
            "Term('" + t.name + "', '" + std::string(fuzzy::to_string(t.shape)) + "', [" + p + "]";
        if (t.height != 1.0) out += ", height=" + format_number(t.height);
        return out + ")";
      });

  // --------------------------------------------------------------------- InputVariable
  value_class<fuzzy::InputVariable>(m, "InputVariable", R"doc(
An input variable: a name, a range [min, max] and its terms.

Parameters
----------
name : str
min, max : float
    The range; min < max.
terms : list of Term, optional
lock_range : bool, optional
    Clamp the input to [min, max] before fuzzification. Default False.
description : str, optional
enabled : bool, optional

Notes
-----
``terms`` returns a copy: assign a new list to change it.
)doc",
                                    "fuzzynav")
      .def(py::init([](std::string name, double min, double max, std::vector<fuzzy::Term> terms,
                       bool lock_range, std::string description, bool enabled) {
             fuzzy::InputVariable v;
             v.name = std::move(name);
             v.min = min;
             v.max = max;
             v.terms = std::move(terms);
             v.lock_range = lock_range;
             v.description = std::move(description);
             v.enabled = enabled;
             return v;
           }),
           "name"_a, "min"_a, "max"_a, "terms"_a = std::vector<fuzzy::Term>{}, py::kw_only(),
           "lock_range"_a = false, "description"_a = "", "enabled"_a = true)
      .def_readwrite("name", &fuzzy::InputVariable::name)
      .def_readwrite("description", &fuzzy::InputVariable::description)
      .def_readwrite("enabled", &fuzzy::InputVariable::enabled)
      .def_readwrite("min", &fuzzy::InputVariable::min)
      .def_readwrite("max", &fuzzy::InputVariable::max)
      .def_property_readonly(
          "range", [](const fuzzy::InputVariable& v) { return py::make_tuple(v.min, v.max); },
          "(min, max)")
      .def_readwrite("lock_range", &fuzzy::InputVariable::lock_range)
      .def_readwrite("terms", &fuzzy::InputVariable::terms)
      .def(
          "term",
          [](const fuzzy::InputVariable& v, const std::string& name) {
            return v.terms[fuzzy::term_index(v, name)];
          },
          "name"_a, "The term called `name`; FuzzyError when there is none.")
      .def(py::self == py::self)
      .def("__repr__", [](const fuzzy::InputVariable& v) {
        return "InputVariable('" + v.name + "', " + repr_range(v.min, v.max) +
               ", terms: " + join(fuzzy::term_names(v)) + ")";
      });

  // -------------------------------------------------------------------- OutputVariable
  value_class<fuzzy::OutputVariable>(m, "OutputVariable", R"doc(
An output variable: range, terms, aggregation, defuzzifier and default.

Parameters
----------
name : str
min, max : float
terms : list of Term, optional
defuzzifier : str, optional
    One of ``fuzzynav.DEFUZZIFIERS``. Default ``"centroid"``.
aggregation : str or None, optional
    An s-norm (``fuzzynav.SNORMS``) or None. Default ``"maximum"``.
default : float, optional
    The value when no rule fires. Default NaN.
lock_range : bool, optional
    Clamp the crisp output to [min, max].
resolution : int or None, optional
    None: exact integration; a number: fuzzylite's midpoint sampling.
weighted_type : str, optional
    ``"automatic"``, ``"takagi-sugeno"`` or ``"tsukamoto"``.
description : str, optional
enabled : bool, optional
lock_previous : bool, optional
)doc",
                                     "fuzzynav")
      .def(
          py::init([](std::string name, double min, double max, std::vector<fuzzy::Term> terms,
                      const std::string& defuzzifier, const std::optional<std::string>& aggregation,
                      double default_value, bool lock_range, std::optional<int> resolution,
                      const std::string& weighted_type, std::string description, bool enabled,
                      bool lock_previous) {
            fuzzy::OutputVariable v;
            v.name = std::move(name);
            v.min = min;
            v.max = max;
            v.terms = std::move(terms);
            v.defuzzifier = to_defuzzifier(defuzzifier);
            v.aggregation = to_aggregation(aggregation);
            v.default_value = default_value;
            v.lock_range = lock_range;
            v.resolution = resolution;
            v.weighted_type = to_weighted_type(weighted_type);
            v.description = std::move(description);
            v.enabled = enabled;
            v.lock_previous = lock_previous;
            return v;
          }),
          "name"_a, "min"_a, "max"_a, "terms"_a = std::vector<fuzzy::Term>{}, py::kw_only(),
          "defuzzifier"_a = "centroid", "aggregation"_a = "maximum",
          "default"_a = std::numeric_limits<double>::quiet_NaN(), "lock_range"_a = false,
          "resolution"_a = py::none(), "weighted_type"_a = "automatic", "description"_a = "",
          "enabled"_a = true, "lock_previous"_a = false)
      .def_readwrite("name", &fuzzy::OutputVariable::name)
      .def_readwrite("description", &fuzzy::OutputVariable::description)
      .def_readwrite("enabled", &fuzzy::OutputVariable::enabled)
      .def_readwrite("min", &fuzzy::OutputVariable::min)
      .def_readwrite("max", &fuzzy::OutputVariable::max)
      .def_property_readonly(
          "range", [](const fuzzy::OutputVariable& v) { return py::make_tuple(v.min, v.max); },
          "(min, max)")
      .def_readwrite("lock_range", &fuzzy::OutputVariable::lock_range)
      .def_property(
          "aggregation",
          [](const fuzzy::OutputVariable& v) { return aggregation_name(v.aggregation); },
          [](fuzzy::OutputVariable& v, const std::optional<std::string>& s) {
            v.aggregation = to_aggregation(s);
          })
      .def_property(
          "defuzzifier",
          [](const fuzzy::OutputVariable& v) {
            return std::string(fuzzy::to_string(v.defuzzifier));
          },
          [](fuzzy::OutputVariable& v, const std::string& s) { v.defuzzifier = to_defuzzifier(s); })
      .def_readwrite("resolution", &fuzzy::OutputVariable::resolution)
      .def_property(
          "weighted_type",
          [](const fuzzy::OutputVariable& v) {
            return std::string(fuzzy::to_string(v.weighted_type));
          },
          [](fuzzy::OutputVariable& v, const std::string& s) {
            v.weighted_type = to_weighted_type(s);
          })
      .def_readwrite("default", &fuzzy::OutputVariable::default_value)
      .def_readwrite("lock_previous", &fuzzy::OutputVariable::lock_previous)
      .def_readwrite("terms", &fuzzy::OutputVariable::terms)
      .def(
          "term",
          [](const fuzzy::OutputVariable& v, const std::string& name) {
            return v.terms[fuzzy::term_index(v, name)];
          },
          "name"_a, "The term called `name`; FuzzyError when there is none.")
      .def(py::self == py::self)
      .def("__repr__", [](const fuzzy::OutputVariable& v) {
        return "OutputVariable('" + v.name + "', " + repr_range(v.min, v.max) + ", " +
               std::string(fuzzy::to_string(v.defuzzifier)) +
               ", terms: " + join(fuzzy::term_names(v)) + ")";
      });

  // ------------------------------------------------------------------------ Activation
  value_class<fuzzy::Activation>(m, "Activation", R"doc(
How a rule block chooses the fired rules that contribute.

Parameters
----------
kind : str, optional
    One of ``fuzzynav.ACTIVATIONS``. Default ``"general"``.
count : int, optional
    first/last/highest/lowest: how many rules.
threshold : float, optional
    first/last: minimum strength; threshold: the value compared with.
comparison : str, optional
    threshold only: ``"<"``, ``"<="``, ``"=="``, ``"!="``, ``">="`` or ``">"``.
)doc",
                                 "fuzzynav")
      .def(py::init([](const std::string& kind, int count, double threshold,
                       const std::string& comparison) {
             return fuzzy::Activation{to_activation(kind), count, threshold,
                                      to_comparison(comparison)};
           }),
           "kind"_a = "general", "count"_a = 1, "threshold"_a = 0.0, "comparison"_a = ">=")
      .def_property(
          "kind", [](const fuzzy::Activation& a) { return std::string(fuzzy::to_string(a.kind)); },
          [](fuzzy::Activation& a, const std::string& s) { a.kind = to_activation(s); })
      .def_readwrite("count", &fuzzy::Activation::count)
      .def_readwrite("threshold", &fuzzy::Activation::threshold)
      .def_property(
          "comparison",
          [](const fuzzy::Activation& a) { return std::string(fuzzy::to_string(a.comparison)); },
          [](fuzzy::Activation& a, const std::string& s) { a.comparison = to_comparison(s); })
      .def(py::self == py::self)
      .def("__repr__", [](const fuzzy::Activation& a) {
        return "Activation('" + std::string(fuzzy::to_string(a.kind)) +
               "', count=" + std::to_string(a.count) + ", threshold=" + format_number(a.threshold) +
               ", comparison='" + std::string(fuzzy::to_string(a.comparison)) + "')";
      });

  // ------------------------------------------------------------------------- RuleTable
  value_class<fuzzy::RuleTable>(m, "RuleTable", R"doc(
A 2-D grid of consequents: cell (r, c) is the rule
``if <rows> is <row_terms[r]> and <columns> is <column_terms[c]> then <output> is <cells[r][c]>``.

Parameters
----------
rows, columns : str
    The input variables of the rows and of the columns.
output : str
    The output variable of the cells.
row_terms, column_terms : list of str
cells : list of list of str
    ``cells[r][c]``; an empty string means no rule.
weight : float, optional
)doc",
                                "fuzzynav")
      .def(py::init([](std::string rows, std::string columns, std::string output,
                       std::vector<std::string> row_terms, std::vector<std::string> column_terms,
                       std::vector<std::vector<std::string>> cells, double weight) {
             return fuzzy::RuleTable{std::move(rows),
                                     std::move(columns),
                                     std::move(output),
                                     std::move(row_terms),
                                     std::move(column_terms),
                                     std::move(cells),
                                     weight};
           }),
           "rows"_a, "columns"_a, "output"_a, "row_terms"_a, "column_terms"_a, "cells"_a,
           "weight"_a = 1.0)
      .def_readwrite("rows", &fuzzy::RuleTable::rows)
      .def_readwrite("columns", &fuzzy::RuleTable::columns)
      .def_readwrite("output", &fuzzy::RuleTable::output)
      .def_readwrite("row_terms", &fuzzy::RuleTable::row_terms)
      .def_readwrite("column_terms", &fuzzy::RuleTable::column_terms)
      .def_readwrite("cells", &fuzzy::RuleTable::cells)
      .def_readwrite("weight", &fuzzy::RuleTable::weight)
      .def("to_rules", &fuzzy::RuleTable::to_rules,
           "The rules this table stands for, row by row (list of str).")
      .def(py::self == py::self)
      .def("__repr__", [](const fuzzy::RuleTable& t) {
        return "RuleTable(rows='" + t.rows + "', columns='" + t.columns + "', output='" + t.output +
               "', " + std::to_string(t.row_terms.size()) + "x" +
               std::to_string(t.column_terms.size()) + ")";
      });

  // ------------------------------------------------------------------------- RuleBlock
  value_class<fuzzy::RuleBlock>(m, "RuleBlock", R"doc(
A block of rules sharing their operators.

Parameters
----------
rules : list of str, optional
    Rules in the rule language, e.g. ``"if service is poor then tip is cheap"``.
name : str, optional
conjunction : str, optional
    The t-norm of ``and`` (``fuzzynav.TNORMS``). Default ``"minimum"``.
disjunction : str, optional
    The s-norm of ``or``. Default ``"maximum"``.
implication : str, optional
    The t-norm shaping a consequent. Default ``"minimum"``.
activation : Activation or str, optional
tables : list of RuleTable, optional
description : str, optional
enabled : bool, optional
)doc",
                                "fuzzynav")
      .def(
          py::init([](std::vector<std::string> rules, std::string name,
                      const std::string& conjunction, const std::string& disjunction,
                      const std::string& implication, const py::object& activation,
                      std::vector<fuzzy::RuleTable> tables, std::string description, bool enabled) {
            fuzzy::RuleBlock b;
            b.rules = std::move(rules);
            b.name = std::move(name);
            b.conjunction = to_tnorm(conjunction);
            b.disjunction = to_snorm(disjunction);
            b.implication = to_tnorm(implication);
            if (py::isinstance<py::str>(activation)) {
              b.activation.kind = to_activation(activation.cast<std::string>());
            } else if (!activation.is_none()) {
              b.activation = activation.cast<fuzzy::Activation>();
            }
            b.tables = std::move(tables);
            b.description = std::move(description);
            b.enabled = enabled;
            return b;
          }),
          "rules"_a = std::vector<std::string>{}, py::kw_only(), "name"_a = "",
          "conjunction"_a = "minimum", "disjunction"_a = "maximum", "implication"_a = "minimum",
          "activation"_a = py::none(), "tables"_a = std::vector<fuzzy::RuleTable>{},
          "description"_a = "", "enabled"_a = true)
      .def_readwrite("name", &fuzzy::RuleBlock::name)
      .def_readwrite("description", &fuzzy::RuleBlock::description)
      .def_readwrite("enabled", &fuzzy::RuleBlock::enabled)
      .def_property(
          "conjunction",
          [](const fuzzy::RuleBlock& b) { return std::string(fuzzy::to_string(b.conjunction)); },
          [](fuzzy::RuleBlock& b, const std::string& s) { b.conjunction = to_tnorm(s); })
      .def_property(
          "disjunction",
          [](const fuzzy::RuleBlock& b) { return std::string(fuzzy::to_string(b.disjunction)); },
          [](fuzzy::RuleBlock& b, const std::string& s) { b.disjunction = to_snorm(s); })
      .def_property(
          "implication",
          [](const fuzzy::RuleBlock& b) { return std::string(fuzzy::to_string(b.implication)); },
          [](fuzzy::RuleBlock& b, const std::string& s) { b.implication = to_tnorm(s); })
      .def_readwrite("activation", &fuzzy::RuleBlock::activation)
      .def_readwrite("rules", &fuzzy::RuleBlock::rules)
      .def_readwrite("tables", &fuzzy::RuleBlock::tables)
      .def(py::self == py::self)
      .def("__repr__", [](const fuzzy::RuleBlock& b) {
        return "RuleBlock('" + b.name + "', " + std::to_string(b.rules.size()) + " rules, " +
               std::to_string(b.tables.size()) + " tables)";
      });

  // ------------------------------------------------------------------------ EngineSpec
  auto engine_spec = value_class<fuzzy::EngineSpec>(m, "EngineSpec", R"doc(
The description of an engine: inputs, outputs and rule blocks. Plain data; build an
`Engine` from it.

Parameters
----------
name : str, optional
inputs : list of InputVariable, optional
outputs : list of OutputVariable, optional
rule_blocks : list of RuleBlock, optional
description : str, optional
compatibility : {"exact", "fuzzylite"}, optional
    fuzzynav's conventions (default) or fuzzylite 6's (docs/interop.md).

Examples
--------
>>> import fuzzynav as fz
>>> spec = fz.EngineSpec("dimmer",
...     inputs=[fz.InputVariable("light", 0, 1, [fz.Term("dark", "ramp", [0.6, 0]),
...                                              fz.Term("bright", "ramp", [0.4, 1])])],
...     outputs=[fz.OutputVariable("power", 0, 1, [fz.Term("low", "triangle", [0, 0.25, 0.5]),
...                                                fz.Term("high", "triangle", [0.5, 0.75, 1])])],
...     rule_blocks=[fz.RuleBlock(["if light is dark then power is high",
...                                "if light is bright then power is low"])])
>>> engine = fz.Engine(spec)
)doc",
                                                    "fuzzynav");
  engine_spec
      .def(py::init([](std::string name, std::vector<fuzzy::InputVariable> inputs,
                       std::vector<fuzzy::OutputVariable> outputs,
                       std::vector<fuzzy::RuleBlock> rule_blocks, std::string description,
                       const std::string& compatibility) {
             fuzzy::EngineSpec spec;
             spec.name = std::move(name);
             spec.description = std::move(description);
             spec.inputs = std::move(inputs);
             spec.outputs = std::move(outputs);
             spec.rule_blocks = std::move(rule_blocks);
             spec.compatibility = to_compatibility(compatibility);
             return spec;
           }),
           "name"_a = "", "inputs"_a = std::vector<fuzzy::InputVariable>{},
           "outputs"_a = std::vector<fuzzy::OutputVariable>{},
           "rule_blocks"_a = std::vector<fuzzy::RuleBlock>{}, "description"_a = "",
           "compatibility"_a = "exact")
      .def_readwrite("name", &fuzzy::EngineSpec::name)
      .def_readwrite("description", &fuzzy::EngineSpec::description)
      .def_readwrite("inputs", &fuzzy::EngineSpec::inputs)
      .def_readwrite("outputs", &fuzzy::EngineSpec::outputs)
      .def_readwrite("rule_blocks", &fuzzy::EngineSpec::rule_blocks)
      .def_property(
          "compatibility",
          [](const fuzzy::EngineSpec& s) { return std::string(fuzzy::to_string(s.compatibility)); },
          [](fuzzy::EngineSpec& s, const std::string& c) { s.compatibility = to_compatibility(c); },
          "Whose numerical conventions the engine follows: ``\"exact\"`` or ``\"fuzzylite\"``.")
      .def("validate", &fuzzy::validate, "Raises FuzzyError (located message) if invalid.")
      .def(py::pickle(
          [](const fuzzy::EngineSpec& s) {
            fuzzy::validate(s);  // fails now, with the place, rather than when unpickled
            return fuzzy::to_json(s);
          },
          [](const std::string& text) { return fuzzy::from_json(text); }))
      .def(
          "to_json", [](const fuzzy::EngineSpec& s) { return fuzzy::to_json(s); },
          "The spec as a JSON rulebase (str).")
      .def_static(
          "from_json",
          [](const py::object& source) { return spec_from_json(source, "fuzzynav.Engine.load"); },
          "source"_a,
          "Reads and validates a JSON rulebase given as str or dict (not a file name: "
          "`Engine.load` reads files).")
      .def(py::self == py::self)
      .def("__repr__", [](const fuzzy::EngineSpec& s) {
        std::ostringstream out;
        out << "EngineSpec('" << s.name << "', " << s.inputs.size() << " inputs, "
            << s.outputs.size() << " outputs, " << s.rule_blocks.size() << " rule blocks)";
        return out.str();
      });
  reduce_by_state(engine_spec);
}

}  // namespace fuzzynav::python
