// The JSON rulebase format: loading (with located errors) and saving (readable,
// every field explicit). The format is described by
// rules/rulebase.schema.json and docs/json-format.md.

#include <fuzzy/json.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <iterator>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <tuple>
#include <unordered_set>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>
#include <support/json_location.hpp>

#include <fuzzy/error.hpp>
#include <fuzzy/hedge.hpp>
#include <fuzzy/norm.hpp>
#include <fuzzy/rule.hpp>
#include <fuzzy/term.hpp>
#include <fuzzy/variable.hpp>

#include "interop_common.hpp"
#include "suggest.hpp"

namespace fuzzy::detail {
namespace {

using Json = nlohmann::ordered_json;
using Keys = std::span<const std::string_view>;

constexpr std::string_view k_schema_file = "rulebase.schema.json";
/// Saved files put a value on one line when it fits in this many columns.
constexpr std::size_t k_line_width = 100;
/// Doubles with a magnitude below this are exact integers and written as such.
constexpr double k_exact_integer_limit = 9007199254740992.0;  // 2^53

constexpr std::array<std::string_view, 7> k_root_keys = {
    "$schema", "name", "description", "compatibility", "inputs", "outputs", "rule_blocks"};
constexpr std::array<std::string_view, 6> k_input_keys = {"name",  "description", "enabled",
                                                          "range", "lock_range",  "terms"};
constexpr std::array<std::string_view, 12> k_output_keys = {
    "name",        "description", "enabled",       "range",   "lock_range",    "defuzzifier",
    "aggregation", "resolution",  "weighted_type", "default", "lock_previous", "terms"};
constexpr std::array<std::string_view, 5> k_term_keys = {"name", "shape", "params", "height",
                                                         "expression"};
constexpr std::array<std::string_view, 9> k_block_keys = {
    "name", "description", "enabled", "and", "or", "implication", "activation", "rules", "tables"};
constexpr std::array<std::string_view, 6> k_table_keys = {"rows",         "columns", "output",
                                                          "column_terms", "cells",   "weight"};
constexpr std::array<std::string_view, 1> k_activation_plain_keys = {"method"};
constexpr std::array<std::string_view, 3> k_activation_first_keys = {"method", "count",
                                                                     "threshold"};
constexpr std::array<std::string_view, 2> k_activation_highest_keys = {"method", "count"};
constexpr std::array<std::string_view, 3> k_activation_threshold_keys = {"method", "comparison",
                                                                         "threshold"};

constexpr std::array<WeightedType, 3> k_weighted_types = {
    WeightedType::automatic, WeightedType::takagi_sugeno, WeightedType::tsukamoto};
constexpr std::array<Activation::Kind, 7> k_activation_kinds = {
    Activation::Kind::general,  Activation::Kind::first,  Activation::Kind::last,
    Activation::Kind::highest,  Activation::Kind::lowest, Activation::Kind::proportional,
    Activation::Kind::threshold};
constexpr std::array<Activation::Comparison, 6> k_comparisons = {
    Activation::Comparison::less,          Activation::Comparison::less_equal,
    Activation::Comparison::equal,         Activation::Comparison::not_equal,
    Activation::Comparison::greater_equal, Activation::Comparison::greater};

// ---------------------------------------------------------------------------
// Messages

using fuzzynav::support::json_pointer::child;

/// Length of the valid UTF-8 sequence starting at text[i], or 0.
std::size_t utf8_length(std::string_view text, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char lead = byte(i);
  std::size_t n = 0;
  if (lead < 0x80U) return 1;
  if (lead >= 0xC2U && lead <= 0xDFU) n = 2;
  if (lead >= 0xE0U && lead <= 0xEFU) n = 3;
  if (lead >= 0xF0U && lead <= 0xF4U) n = 4;
  if (n == 0 || i + n > text.size()) return 0;
  for (std::size_t k = 1; k < n; ++k) {
    if ((byte(i + k) & 0xC0U) != 0x80U) return 0;
  }
  return n;
}

/// A message safe to print and to hand to Python: control characters and
/// bytes that are not UTF-8 become '?'.
std::string printable(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t n = utf8_length(text, i);
    const auto c = static_cast<unsigned char>(text[i]);
    if (n == 0 || (n == 1 && (c < 0x20U || c == 0x7FU))) {
      out += '?';
      ++i;
    } else {
      out.append(text.substr(i, n));
      i += n;
    }
  }
  return out;
}

/// A name from the file, quoted for a message ('centriod'); very long names are cut.
std::string quote(std::string_view name) {
  constexpr std::size_t k_max_shown = 60;
  if (name.size() <= k_max_shown) return "'" + std::string(name) + "'";
  std::size_t cut = k_max_shown;
  while (cut > 0 && (static_cast<unsigned char>(name[cut]) & 0xC0U) == 0x80U) --cut;
  return "'" + std::string(name.substr(0, cut)) + "...'";
}

[[noreturn]] void fail(const std::string& pointer, const std::string& what) {
  throw Error(printable((pointer.empty() ? std::string("(root)") : pointer) + ": " + what));
}

std::string preview(const Json& value) { return fuzzynav::support::json_preview(value); }

std::string_view type_phrase(const Json& value) {
  switch (value.type()) {
    case Json::value_t::null:
      return "null";
    case Json::value_t::boolean:
      return "a boolean";
    case Json::value_t::string:
      return "a string";
    case Json::value_t::array:
      return "an array";
    case Json::value_t::object:
      return "an object";
    case Json::value_t::number_integer:
    case Json::value_t::number_unsigned:
    case Json::value_t::number_float:
      return "a number";
    default:
      return "an unsupported value";
  }
}

/// The value and its type, for "expected X, got ..." messages.
std::string describe(const Json& value) {
  if (value.is_null()) return "null";
  return preview(value) + " (" + std::string(type_phrase(value)) + ")";
}

std::string join(Keys names) {
  std::string out;
  for (const std::string_view name : names) {
    if (!out.empty()) out += ", ";
    out += name;
  }
  return out;
}

/// "; did you mean 'x'?" when one candidate is within a typo's distance of `wrong`.
template <typename Names>
std::string suggestion(std::string_view wrong, const Names& candidates) {
  const std::vector<std::string_view> views(std::begin(candidates), std::end(candidates));
  return detail::did_you_mean(wrong, views);
}

// ---------------------------------------------------------------------------
// Parsing: a SAX handler that builds the document, rejects duplicate keys and
// keeps the position of a syntax error.

class DocumentBuilder {
 public:
  using number_integer_t = Json::number_integer_t;
  using number_unsigned_t = Json::number_unsigned_t;
  using number_float_t = Json::number_float_t;
  using string_t = Json::string_t;
  using binary_t = Json::binary_t;

  bool null() { return add(Json(nullptr)) != nullptr; }
  bool boolean(bool value) { return add(Json(value)) != nullptr; }
  bool number_integer(number_integer_t value) { return add(Json(value)) != nullptr; }
  bool number_unsigned(number_unsigned_t value) { return add(Json(value)) != nullptr; }
  bool number_float(number_float_t value, const string_t& /*text*/) {
    return add(Json(value)) != nullptr;
  }
  bool string(string_t& value) { return add(Json(std::move(value))) != nullptr; }
  bool binary(binary_t& value) { return add(Json::binary(std::move(value))) != nullptr; }

  bool start_object(std::size_t /*elements*/) {
    Json* object = add(Json::object());
    stack_.push_back({object, {}});
    return true;
  }
  bool end_object() {
    stack_.pop_back();
    return true;
  }
  bool start_array(std::size_t /*elements*/) {
    Json* array = add(Json::array());
    stack_.push_back({array, {}});
    return true;
  }
  bool end_array() {
    stack_.pop_back();
    return true;
  }

  bool key(string_t& name) {
    // A set per object: ordered_json looks keys up linearly.
    if (!stack_.back().keys.insert(name).second) {
      duplicate_ = child(open_pointer(), name) + ": duplicate key " + quote(name);
      return false;
    }
    key_ = std::move(name);
    return true;
  }

  bool parse_error(std::size_t position, const std::string& /*last_token*/,
                   const Json::exception& error) {
    syntax_error_ = true;
    position_ = position;
    // "[json.exception.parse_error.101] parse error at line 1, column 2: what" -> "what".
    std::string_view what = error.what();
    if (const auto end = what.find("] ");
        what.starts_with("[json.exception.") && end != std::string_view::npos) {
      what.remove_prefix(end + 2);
    }
    if (what.starts_with("parse error")) {
      if (const auto colon = what.find(": "); colon != std::string_view::npos) {
        what.remove_prefix(colon + 2);
      }
    }
    syntax_message_ = std::string(what);
    return false;
  }

  Json& document() { return root_; }
  bool syntax_error() const { return syntax_error_; }
  std::size_t position() const { return position_; }
  const std::string& syntax_message() const { return syntax_message_; }
  const std::string& duplicate_message() const { return duplicate_; }

 private:
  // Puts a value where the document is being built; returns where it went.
  Json* add(Json value) {
    if (stack_.empty()) {
      root_ = std::move(value);
      return &root_;
    }
    Json& parent = *stack_.back().container;
    if (parent.is_array()) {
      parent.push_back(std::move(value));
      return &parent.back();
    }
    // The key is new (checked in key()): append without ordered_map's linear search.
    auto& members = static_cast<Json::object_t::Container&>(parent.get_ref<Json::object_t&>());
    members.emplace_back(std::move(key_), std::move(value));
    return &members.back().second;
  }

  // The pointer of the innermost open container.
  std::string open_pointer() const {
    std::string pointer;
    for (std::size_t i = 0; i + 1 < stack_.size(); ++i) {
      const Json& container = *stack_[i].container;
      if (container.is_array()) {
        pointer = child(pointer, container.size() - 1);
      } else {
        pointer = child(pointer, std::prev(container.end()).key());
      }
    }
    return pointer;
  }

  struct Open {
    Json* container;
    std::unordered_set<std::string> keys;  // objects only
  };

  Json root_;
  std::vector<Open> stack_;
  std::string key_;
  bool syntax_error_ = false;
  std::size_t position_ = 0;
  std::string syntax_message_;
  std::string duplicate_;
};

using fuzzynav::support::line_column;

Json parse_document(std::string_view text) {
  if (const auto nul = fuzzynav::support::nul_byte_error(text)) throw Error(*nul);
  DocumentBuilder builder;
  if (Json::sax_parse(text.begin(), text.end(), &builder)) return std::move(builder.document());
  if (builder.syntax_error()) {
    throw Error(line_column(text, builder.position()) +
                ": malformed JSON: " + printable(builder.syntax_message()));
  }
  throw Error(printable(builder.duplicate_message()));
}

// ---------------------------------------------------------------------------
// Reading the structure

/// An object of the format: checked to be an object whose keys are all known.
class Object {
 public:
  Object(const Json& value, std::string pointer, Keys keys, std::string_view context = {})
      : value_(value), pointer_(std::move(pointer)) {
    if (!value.is_object()) fail(pointer_, "expected an object, got " + describe(value));
    for (auto it = value.begin(); it != value.end(); ++it) {
      bool known = false;
      for (const std::string_view key : keys) known = known || key == it.key();
      if (!known) {
        fail(child(pointer_, it.key()), "unknown key " + quote(it.key()) + std::string(context) +
                                            " (valid: " + join(keys) + ")" +
                                            suggestion(it.key(), keys));
      }
    }
  }

  /// The member `key`, or nullptr when absent.
  const Json* find(std::string_view key) const {
    const auto it = value_.find(key);
    return it == value_.end() ? nullptr : &*it;
  }
  /// The member `key`; an error when absent.
  const Json& need(std::string_view key) const {
    const Json* member = find(key);
    if (member == nullptr) fail(at(key), "missing required key '" + std::string(key) + "'");
    return *member;
  }
  std::string at(std::string_view key) const { return child(pointer_, key); }

 private:
  const Json& value_;
  std::string pointer_;
};

std::string read_string(const Json& value, const std::string& pointer) {
  if (!value.is_string()) fail(pointer, "expected a string, got " + describe(value));
  return value.get<std::string>();
}

bool read_bool(const Json& value, const std::string& pointer) {
  if (!value.is_boolean()) fail(pointer, "expected true or false, got " + describe(value));
  return value.get<bool>();
}

double read_number(const Json& value, const std::string& pointer) {
  if (!value.is_number()) fail(pointer, "expected a number, got " + describe(value));
  return value.get<double>();
}

int read_int(const Json& value, const std::string& pointer) {
  constexpr auto k_min = static_cast<double>(std::numeric_limits<int>::min());
  constexpr auto k_max = static_cast<double>(std::numeric_limits<int>::max());
  if (!value.is_number()) fail(pointer, "expected an integer, got " + describe(value));
  if (value.is_number_unsigned()) {
    const auto u = value.get<std::uint64_t>();
    if (u > static_cast<std::uint64_t>(std::numeric_limits<int>::max())) {
      fail(pointer, "integer out of range, got " + preview(value));
    }
    return static_cast<int>(u);
  }
  if (value.is_number_integer()) {
    const auto i = value.get<std::int64_t>();
    if (i < std::numeric_limits<int>::min() || i > std::numeric_limits<int>::max()) {
      fail(pointer, "integer out of range, got " + preview(value));
    }
    return static_cast<int>(i);
  }
  const auto d = value.get<double>();
  if (d != std::trunc(d)) fail(pointer, "expected an integer, got " + preview(value));
  if (d < k_min || d > k_max) fail(pointer, "integer out of range, got " + preview(value));
  return static_cast<int>(d);
}

std::vector<double> read_numbers(const Json& value, const std::string& pointer) {
  if (!value.is_array()) fail(pointer, "expected an array of numbers, got " + describe(value));
  std::vector<double> numbers;
  numbers.reserve(value.size());
  for (std::size_t i = 0; i < value.size(); ++i) {
    numbers.push_back(read_number(value[i], child(pointer, i)));
  }
  return numbers;
}

std::pair<double, double> read_range(const Json& value, const std::string& pointer) {
  const bool ok =
      value.is_array() && value.size() == 2 && value[0].is_number() && value[1].is_number();
  if (!ok) {
    fail(pointer, "expected [min, max] (two numbers), got " +
                      (value.is_array() ? preview(value) : describe(value)));
  }
  return {value[0].get<double>(), value[1].get<double>()};
}

/// Reads a name of one of `values`, through `from_string`.
template <typename E, typename Values, typename FromString>
E read_name(const Json& value, const std::string& pointer, std::string_view kind,
            const Values& values, FromString from_string, std::string_view extra = {}) {
  if (!value.is_string()) {
    // "an s-norm", "an activation method", "a shape".
    const bool an = kind.starts_with("s-") || kind.starts_with("a");
    fail(pointer, std::string("expected ") + (an ? "an " : "a ") + std::string(kind) +
                      " name, got " + describe(value));
  }
  const auto& name = value.get_ref<const std::string&>();
  if (const std::optional<E> found = from_string(name)) return *found;
  std::vector<std::string_view> names;
  for (const auto v : values) names.push_back(to_string(v));
  fail(pointer, "unknown " + std::string(kind) + " " + quote(name) + " (valid: " + join(names) +
                    std::string(extra) + ")" + suggestion(name, names));
}

template <typename F>
void for_each_element(const Json& value, const std::string& pointer, std::string_view what,
                      F&& read) {
  if (!value.is_array()) {
    fail(pointer, "expected an array of " + std::string(what) + ", got " + describe(value));
  }
  for (std::size_t i = 0; i < value.size(); ++i) read(value[i], child(pointer, i));
}

std::vector<Term> read_terms(const Json& value, const std::string& pointer) {
  std::vector<Term> terms;
  for_each_element(value, pointer, "terms", [&](const Json& item, const std::string& at) {
    const Object o(item, at, k_term_keys);
    Term term;
    term.name = read_string(o.need("name"), o.at("name"));
    term.shape =
        read_name<Shape>(o.need("shape"), o.at("shape"), "shape", all_shapes(), shape_from_string);
    // A function term is its expression; its params, when written, must be [].
    if (term.shape == Shape::function) {
      term.expression = read_string(o.need("expression"), o.at("expression"));
      if (const Json* p = o.find("params")) term.params = read_numbers(*p, o.at("params"));
    } else {
      term.params = read_numbers(o.need("params"), o.at("params"));
      if (const Json* e = o.find("expression")) {
        term.expression = read_string(*e, o.at("expression"));
      }
    }
    if (const Json* h = o.find("height")) term.height = read_number(*h, o.at("height"));
    terms.push_back(std::move(term));
  });
  return terms;
}

InputVariable read_input(const Json& value, const std::string& pointer) {
  const Object o(value, pointer, k_input_keys);
  InputVariable input;
  input.name = read_string(o.need("name"), o.at("name"));
  if (const Json* d = o.find("description"))
    input.description = read_string(*d, o.at("description"));
  if (const Json* e = o.find("enabled")) input.enabled = read_bool(*e, o.at("enabled"));
  std::tie(input.min, input.max) = read_range(o.need("range"), o.at("range"));
  if (const Json* l = o.find("lock_range")) input.lock_range = read_bool(*l, o.at("lock_range"));
  input.terms = read_terms(o.need("terms"), o.at("terms"));
  return input;
}

OutputVariable read_output(const Json& value, const std::string& pointer) {
  const Object o(value, pointer, k_output_keys);
  OutputVariable output;
  output.name = read_string(o.need("name"), o.at("name"));
  if (const Json* d = o.find("description")) {
    output.description = read_string(*d, o.at("description"));
  }
  if (const Json* e = o.find("enabled")) output.enabled = read_bool(*e, o.at("enabled"));
  std::tie(output.min, output.max) = read_range(o.need("range"), o.at("range"));
  if (const Json* l = o.find("lock_range")) output.lock_range = read_bool(*l, o.at("lock_range"));
  if (const Json* d = o.find("defuzzifier")) {
    output.defuzzifier = read_name<Defuzzifier>(*d, o.at("defuzzifier"), "defuzzifier",
                                                all_defuzzifiers(), defuzzifier_from_string);
  }
  if (const Json* a = o.find("aggregation")) {
    if (a->is_null()) {
      output.aggregation = std::nullopt;
    } else {
      output.aggregation = read_name<SNorm>(*a, o.at("aggregation"), "s-norm", all_snorms(),
                                            snorm_from_string, "; or null for none");
    }
  } else {
    output.aggregation =
        is_integral(output.defuzzifier) ? std::optional<SNorm>(SNorm::maximum) : std::nullopt;
  }
  if (const Json* r = o.find("resolution"); r != nullptr && !r->is_null()) {
    output.resolution = read_int(*r, o.at("resolution"));
  }
  if (const Json* w = o.find("weighted_type")) {
    output.weighted_type = read_name<WeightedType>(*w, o.at("weighted_type"), "weighted type",
                                                   k_weighted_types, weighted_type_from_string);
  }
  if (const Json* d = o.find("default"); d != nullptr && !d->is_null()) {
    if (!d->is_number()) fail(o.at("default"), "expected a number or null, got " + describe(*d));
    output.default_value = d->get<double>();
  }
  if (const Json* l = o.find("lock_previous")) {
    output.lock_previous = read_bool(*l, o.at("lock_previous"));
  }
  output.terms = read_terms(o.need("terms"), o.at("terms"));
  return output;
}

Activation read_activation(const Json& value, const std::string& pointer) {
  Activation activation;
  const auto read_kind = [](const Json& name, const std::string& at) {
    return read_name<Activation::Kind>(name, at, "activation method", k_activation_kinds,
                                       activation_from_string);
  };
  if (value.is_string()) {
    activation.kind = read_kind(value, pointer);
    return activation;
  }
  if (!value.is_object()) {
    fail(pointer, "expected an activation method name or an object {\"method\": ...}, got " +
                      describe(value));
  }
  const auto method = value.find("method");
  if (method == value.end()) fail(child(pointer, "method"), "missing required key 'method'");
  activation.kind = read_kind(*method, child(pointer, "method"));

  using Kind = Activation::Kind;
  Keys keys = k_activation_plain_keys;
  switch (activation.kind) {
    case Kind::first:
    case Kind::last:
      keys = k_activation_first_keys;
      break;
    case Kind::highest:
    case Kind::lowest:
      keys = k_activation_highest_keys;
      break;
    case Kind::threshold:
      keys = k_activation_threshold_keys;
      break;
    case Kind::general:
    case Kind::proportional:
      break;
  }
  const Object o(value, pointer, keys,
                 " for activation '" + std::string(to_string(activation.kind)) + "'");
  if (const Json* c = o.find("count")) activation.count = read_int(*c, o.at("count"));
  if (const Json* t = o.find("threshold"))
    activation.threshold = read_number(*t, o.at("threshold"));
  if (const Json* c = o.find("comparison")) {
    activation.comparison = read_name<Activation::Comparison>(
        *c, o.at("comparison"), "comparison", k_comparisons, comparison_from_string);
  }
  return activation;
}

RuleTable read_table(const Json& value, const std::string& pointer) {
  const Object o(value, pointer, k_table_keys);
  RuleTable table;
  table.rows = read_string(o.need("rows"), o.at("rows"));
  table.columns = read_string(o.need("columns"), o.at("columns"));
  table.output = read_string(o.need("output"), o.at("output"));
  for_each_element(o.need("column_terms"), o.at("column_terms"), "term names",
                   [&](const Json& item, const std::string& at) {
                     table.column_terms.push_back(read_string(item, at));
                   });
  const Json& cells = o.need("cells");
  const std::string cells_at = o.at("cells");
  if (!cells.is_object()) {
    fail(cells_at, "expected an object {\"<row term>\": [<cell per column term>, ...], ...}, got " +
                       describe(cells));
  }
  for (auto it = cells.begin(); it != cells.end(); ++it) {
    table.row_terms.push_back(it.key());
    std::vector<std::string>& row = table.cells.emplace_back();
    for_each_element(*it, child(cells_at, it.key()), "output term names (or null)",
                     [&](const Json& cell, const std::string& at) {
                       if (cell.is_null()) {
                         row.emplace_back();
                       } else if (cell.is_string()) {
                         row.push_back(cell.get<std::string>());
                       } else {
                         fail(at, "expected an output term name or null, got " + describe(cell));
                       }
                     });
  }
  if (const Json* w = o.find("weight")) table.weight = read_number(*w, o.at("weight"));
  return table;
}

RuleBlock read_block(const Json& value, const std::string& pointer) {
  const Object o(value, pointer, k_block_keys);
  RuleBlock block;
  if (const Json* n = o.find("name")) block.name = read_string(*n, o.at("name"));
  if (const Json* d = o.find("description"))
    block.description = read_string(*d, o.at("description"));
  if (const Json* e = o.find("enabled")) block.enabled = read_bool(*e, o.at("enabled"));
  if (const Json* a = o.find("and")) {
    block.conjunction =
        read_name<TNorm>(*a, o.at("and"), "t-norm", all_tnorms(), tnorm_from_string);
  }
  if (const Json* r = o.find("or")) {
    block.disjunction = read_name<SNorm>(*r, o.at("or"), "s-norm", all_snorms(), snorm_from_string);
  }
  if (const Json* i = o.find("implication")) {
    block.implication =
        read_name<TNorm>(*i, o.at("implication"), "t-norm", all_tnorms(), tnorm_from_string);
  }
  if (const Json* a = o.find("activation"))
    block.activation = read_activation(*a, o.at("activation"));
  if (const Json* r = o.find("rules")) {
    for_each_element(*r, o.at("rules"), "rule strings",
                     [&](const Json& item, const std::string& at) {
                       block.rules.push_back(read_string(item, at));
                     });
  }
  if (const Json* t = o.find("tables")) {
    for_each_element(*t, o.at("tables"), "rule tables",
                     [&](const Json& item, const std::string& at) {
                       block.tables.push_back(read_table(item, at));
                     });
  }
  return block;
}

EngineSpec read_spec(const Json& document) {
  const Object o(document, "", k_root_keys);
  EngineSpec spec;
  if (const Json* s = o.find("$schema")) read_string(*s, o.at("$schema"));
  spec.name = read_string(o.need("name"), o.at("name"));
  if (const Json* d = o.find("description"))
    spec.description = read_string(*d, o.at("description"));
  if (const Json* c = o.find("compatibility")) {
    spec.compatibility = read_name<Compatibility>(
        *c, o.at("compatibility"), "compatibility",
        std::array{Compatibility::exact, Compatibility::fuzzylite}, compatibility_from_string);
  }
  for_each_element(o.need("inputs"), o.at("inputs"), "input variables",
                   [&](const Json& item, const std::string& at) {
                     spec.inputs.push_back(read_input(item, at));
                   });
  for_each_element(o.need("outputs"), o.at("outputs"), "output variables",
                   [&](const Json& item, const std::string& at) {
                     spec.outputs.push_back(read_output(item, at));
                   });
  for_each_element(o.need("rule_blocks"), o.at("rule_blocks"), "rule blocks",
                   [&](const Json& item, const std::string& at) {
                     spec.rule_blocks.push_back(read_block(item, at));
                   });
  return spec;
}

// ---------------------------------------------------------------------------
// Writing

/// A number as JSON: integral values as integers (`5`, not `5.0`), others with
/// nlohmann's shortest round-trip form. JSON has no NaN or infinity.
Json number(double value, const std::string& pointer) {
  if (!std::isfinite(value)) {
    const char* what = std::isnan(value) ? "NaN" : (value > 0 ? "inf" : "-inf");
    throw Error(pointer + ": cannot write " + what + " in JSON");
  }
  if (value == std::trunc(value) && std::fabs(value) < k_exact_integer_limit &&
      !(value == 0.0 && std::signbit(value))) {
    return Json(static_cast<std::int64_t>(value));
  }
  return Json(value);
}

Json numbers(std::span<const double> values, const std::string& pointer) {
  Json out = Json::array();
  for (std::size_t i = 0; i < values.size(); ++i)
    out.push_back(number(values[i], child(pointer, i)));
  return out;
}

Json write_terms(const std::vector<Term>& terms, const std::string& pointer) {
  Json out = Json::array();
  for (std::size_t i = 0; i < terms.size(); ++i) {
    const Term& term = terms[i];
    const std::string at = child(pointer, i);
    Json t = Json::object();
    t["name"] = term.name;
    t["shape"] = std::string(to_string(term.shape));
    if (term.shape == Shape::function) {
      t["expression"] = term.expression;
    } else {
      t["params"] = numbers(term.params, child(at, "params"));
    }
    t["height"] = number(term.height, child(at, "height"));
    out.push_back(std::move(t));
  }
  return out;
}

Json write_range(double min, double max, const std::string& pointer) {
  return Json::array({number(min, child(pointer, 0)), number(max, child(pointer, 1))});
}

// The fields inputs and outputs share, in the order the format documents.
template <typename Variable>
Json write_variable_head(const Variable& v, const std::string& pointer) {
  Json j = Json::object();
  j["name"] = v.name;
  j["description"] = v.description;
  j["enabled"] = v.enabled;
  j["range"] = write_range(v.min, v.max, child(pointer, "range"));
  j["lock_range"] = v.lock_range;
  return j;
}

Json write_activation(const Activation& activation, const std::string& pointer) {
  using Kind = Activation::Kind;
  const std::string method(to_string(activation.kind));
  if (activation.kind == Kind::general || activation.kind == Kind::proportional) {
    return Json(method);
  }
  Json out = Json::object();
  out["method"] = method;
  if (activation.kind == Kind::threshold) {
    out["comparison"] = std::string(to_string(activation.comparison));
  } else {
    out["count"] = activation.count;
  }
  if (activation.kind != Kind::highest && activation.kind != Kind::lowest) {
    out["threshold"] = number(activation.threshold, child(pointer, "threshold"));
  }
  return out;
}

Json write_table(const RuleTable& table, const std::string& pointer) {
  Json out = Json::object();
  out["rows"] = table.rows;
  out["columns"] = table.columns;
  out["output"] = table.output;
  out["column_terms"] = table.column_terms;
  const std::string cells_at = child(pointer, "cells");
  if (table.row_terms.size() != table.cells.size()) {
    throw Error(cells_at + ": cannot write " + std::to_string(table.cells.size()) +
                " rows of cells for " + std::to_string(table.row_terms.size()) + " row terms");
  }
  Json cells = Json::object();
  auto& rows = static_cast<Json::object_t::Container&>(cells.get_ref<Json::object_t&>());
  std::unordered_set<std::string_view> seen;
  for (std::size_t r = 0; r < table.cells.size(); ++r) {
    const std::string& row_term = table.row_terms[r];
    if (!seen.insert(row_term).second) {
      throw Error(printable(child(cells_at, row_term) + ": cannot write the row term " +
                            quote(row_term) + " twice (rows are keys)"));
    }
    Json row = Json::array();
    for (const std::string& cell : table.cells[r]) {
      row.push_back(cell.empty() ? Json(nullptr) : Json(cell));
    }
    rows.emplace_back(row_term, std::move(row));
  }
  out["cells"] = std::move(cells);
  out["weight"] = number(table.weight, child(pointer, "weight"));
  return out;
}

Json write_spec(const EngineSpec& spec) {
  Json root = Json::object();
  root["$schema"] = std::string(k_schema_file);
  root["name"] = spec.name;
  root["description"] = spec.description;
  root["compatibility"] = std::string(to_string(spec.compatibility));

  Json inputs = Json::array();
  for (std::size_t i = 0; i < spec.inputs.size(); ++i) {
    const InputVariable& v = spec.inputs[i];
    const std::string at = child("/inputs", i);
    Json j = write_variable_head(v, at);
    j["terms"] = write_terms(v.terms, child(at, "terms"));
    inputs.push_back(std::move(j));
  }
  root["inputs"] = std::move(inputs);

  Json outputs = Json::array();
  for (std::size_t i = 0; i < spec.outputs.size(); ++i) {
    const OutputVariable& v = spec.outputs[i];
    const std::string at = child("/outputs", i);
    Json j = write_variable_head(v, at);
    j["defuzzifier"] = std::string(to_string(v.defuzzifier));
    j["aggregation"] = v.aggregation ? Json(std::string(to_string(*v.aggregation))) : Json(nullptr);
    j["resolution"] = v.resolution ? Json(*v.resolution) : Json(nullptr);
    j["weighted_type"] = std::string(to_string(v.weighted_type));
    j["default"] =
        std::isnan(v.default_value) ? Json(nullptr) : number(v.default_value, child(at, "default"));
    j["lock_previous"] = v.lock_previous;
    j["terms"] = write_terms(v.terms, child(at, "terms"));
    outputs.push_back(std::move(j));
  }
  root["outputs"] = std::move(outputs);

  Json blocks = Json::array();
  for (std::size_t i = 0; i < spec.rule_blocks.size(); ++i) {
    const RuleBlock& b = spec.rule_blocks[i];
    const std::string at = child("/rule_blocks", i);
    Json j = Json::object();
    j["name"] = b.name;
    j["description"] = b.description;
    j["enabled"] = b.enabled;
    j["and"] = std::string(to_string(b.conjunction));
    j["or"] = std::string(to_string(b.disjunction));
    j["implication"] = std::string(to_string(b.implication));
    j["activation"] = write_activation(b.activation, child(at, "activation"));
    j["rules"] = b.rules;
    Json tables = Json::array();
    for (std::size_t t = 0; t < b.tables.size(); ++t) {
      tables.push_back(write_table(b.tables[t], child(child(at, "tables"), t)));
    }
    j["tables"] = std::move(tables);
    blocks.push_back(std::move(j));
  }
  root["rule_blocks"] = std::move(blocks);
  return root;
}

bool is_scalar(const Json& value) { return !value.is_array() && !value.is_object(); }

bool is_scalar_array(const Json& value) {
  if (!value.is_array()) return false;
  for (const Json& element : value) {
    if (!is_scalar(element)) return false;
  }
  return true;
}

// Whether a value may be written on one line: scalars, arrays of scalars,
// objects of scalars, and array elements that are objects of scalars and
// scalar arrays (terms). Anything bigger gets one member per line.
bool may_inline(const Json& value, bool array_element) {
  if (is_scalar(value) || value.empty()) return true;
  if (value.is_array()) return is_scalar_array(value);
  for (const Json& member : value) {
    if (!is_scalar(member) && !(array_element && is_scalar_array(member))) return false;
  }
  return true;
}

std::string compact(const Json& value) {
  if (is_scalar(value)) return value.dump();
  std::string out(1, value.is_object() ? '{' : '[');
  bool first = true;
  for (auto it = value.begin(); it != value.end(); ++it) {
    if (!first) out += ", ";
    first = false;
    if (value.is_object()) out += Json(it.key()).dump() + ": ";
    out += compact(*it);
  }
  out += value.is_object() ? '}' : ']';
  return out;
}

// Appends `value`; `column` is where it starts on the current line.
void write_pretty(std::string& out, const Json& value, std::size_t indent, std::size_t column,
                  bool array_element) {
  if (may_inline(value, array_element)) {
    std::string line = compact(value);
    if (column + line.size() + 1 <= k_line_width || is_scalar(value) || value.empty()) {
      out += line;
      return;
    }
  }
  const bool object = value.is_object();
  const std::string pad(indent + 2, ' ');
  out += object ? "{\n" : "[\n";
  for (auto it = value.begin(); it != value.end(); ++it) {
    out += pad;
    std::size_t start = pad.size();
    if (object) {
      const std::string key = Json(it.key()).dump() + ": ";
      out += key;
      start += key.size();
    }
    write_pretty(out, *it, indent + 2, start, !object);
    if (std::next(it) != value.end()) out += ',';
    out += '\n';
  }
  out += std::string(indent, ' ');
  out += object ? '}' : ']';
}

}  // namespace
}  // namespace fuzzy::detail

namespace fuzzy {

EngineSpec from_json(std::string_view text) {
  EngineSpec spec;
  try {
    spec = detail::read_spec(detail::parse_document(text));
  } catch (const detail::Json::exception& e) {
    // Every value is type-checked before it is read; this is a safety net.
    throw Error(std::string("unexpected JSON error: ") + e.what());
  }
  validate(spec);
  return spec;
}

EngineSpec load_json(const std::filesystem::path& path) {
  const std::string text = detail::read_rulebase_file(path);
  try {
    return from_json(text);
  } catch (const Error& e) {
    throw Error(path.string() + ": " + e.what());
  }
}

std::string to_json(const EngineSpec& spec) {
  std::string out;
  try {
    detail::write_pretty(out, detail::write_spec(spec), 0, 0, false);
  } catch (const detail::Json::exception& e) {
    // nlohmann refuses strings that are not UTF-8.
    throw Error(std::string("cannot write JSON: ") + e.what());
  }
  out += '\n';
  return out;
}

void save_json(const EngineSpec& spec, const std::filesystem::path& path) {
  const std::string text = to_json(spec);  // fails before touching the disk
  detail::write_rulebase_file(path, text);
}

}  // namespace fuzzy
