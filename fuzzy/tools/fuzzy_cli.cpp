// The `fuzzy` command-line tool: checks, evaluates and explains JSON rulebases.
//
// Exit status: 0 on success, 1 when a rulebase or an input value is wrong (the located
// message goes to stderr), 2 on a usage error (unknown command or option, missing
// argument; the message and the usage go to stderr).
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <iostream>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include <fuzzy/fuzzy.hpp>

#ifndef FUZZYNAV_VERSION
#define FUZZYNAV_VERSION "unknown"
#endif

namespace {

constexpr int k_exit_ok = 0;
constexpr int k_exit_error = 1;
constexpr int k_exit_usage = 2;

constexpr std::string_view k_usage =
    "usage: fuzzy <command> [options] [arguments]\n"
    "\n"
    "Checks, evaluates and explains fuzzy rulebases (JSON, see rulebase.schema.json).\n"
    "\n"
    "commands:\n"
    "  check FILE                    validate a rulebase and print a summary\n"
    "  eval FILE name=value ...      evaluate one sample, print output=value lines\n"
    "  eval FILE --csv               evaluate CSV rows from stdin, CSV on stdout\n"
    "  explain FILE name=value ...   print memberships, rule strengths and outputs\n"
    "  help [COMMAND]                print this help or a command's help\n"
    "\n"
    "options:\n"
    "  -h, --help                    print help (also after a command)\n"
    "  --version                     print the version\n"
    "\n"
    "exit status: 0 success, 1 invalid rulebase or input, 2 usage error\n";

constexpr std::string_view k_check_usage =
    "usage: fuzzy check FILE\n"
    "\n"
    "Loads FILE, validates it (ranges, parameters, names, rules, tables) and compiles it.\n"
    "Prints its name, engine type, inputs and outputs (range and terms), the outputs'\n"
    "defuzzifier and aggregation, and the rule count of every rule block.\n"
    "On an invalid file prints the located message (JSON pointer, rule line:column) on\n"
    "stderr and exits with status 1.\n";

constexpr std::string_view k_eval_usage =
    "usage: fuzzy eval FILE name=value ...\n"
    "       fuzzy eval FILE --csv [--threads N]\n"
    "\n"
    "Evaluates the rulebase in FILE.\n"
    "\n"
    "With name=value arguments: every input is given exactly once; values are decimal\n"
    "numbers, nan, inf or -inf. Prints one output=value line per output (17 significant\n"
    "digits; nan when no rule fires and the output declares no default).\n"
    "\n"
    "With --csv: reads CSV from stdin whose header names the inputs (any order) and\n"
    "writes CSV to stdout: the inputs in the rulebase's order, then the outputs, 17\n"
    "significant digits. All rows are checked before anything is printed; a bad row is\n"
    "reported as stdin:LINE: ...\n"
    "\n"
    "options:\n"
    "  --csv          batch mode (stdin to stdout)\n"
    "  --threads N    threads used for the batch (default 1, 0 = all cores)\n"
    "  -h, --help     print this help\n";

constexpr std::string_view k_explain_usage =
    "usage: fuzzy explain FILE name=value ...\n"
    "\n"
    "Evaluates one sample (every input given once, as for eval) and prints:\n"
    "  - every input's value and the membership of each of its terms;\n"
    "  - every rule's block, firing strength, whether it was activated, and its text;\n"
    "  - every output's activated terms with their degrees, and its crisp value.\n";

/// A wrong command line: reported with the command's usage, exit status 2.
class UsageError : public std::runtime_error {
 public:
  UsageError(const std::string& message, std::string_view usage)
      : std::runtime_error(message), usage_(usage) {}
  std::string_view usage() const noexcept { return usage_; }

 private:
  std::string_view usage_;
};

/// Bad data given on the command line or stdin (not the rulebase): exit status 1.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// ---------------------------------------------------------------- formatting

/// 17 significant digits (round-trips a double); nan/inf/-inf spelled as accepted back.
std::string format_full(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

/// 6 significant digits, for tables a person reads.
std::string format_short(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::string format_range(double lo, double hi) {
  return "[" + format_short(lo) + ", " + format_short(hi) + "]";
}

std::string join(const std::vector<std::string>& items, std::string_view sep) {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i > 0) out += sep;
    out += items[i];
  }
  return out;
}

/// "1 rule", "2 rules".
std::string counted(std::size_t n, std::string_view noun) {
  return std::to_string(n) + " " + std::string(noun) + (n == 1 ? "" : "s");
}

std::string quoted_list(const std::vector<std::string>& names) {
  std::vector<std::string> q;
  q.reserve(names.size());
  for (const std::string& n : names) q.push_back("'" + n + "'");
  return join(q, ", ");
}

/// A left-aligned text table; columns separated by two spaces, no trailing blanks.
class Table {
 public:
  explicit Table(std::vector<std::string> header) : header_(std::move(header)) {}
  void add(std::vector<std::string> row) {
    row.resize(header_.size());
    rows_.push_back(std::move(row));
  }
  void print(std::string& out, std::string_view indent = "  ") const {
    std::vector<std::size_t> width(header_.size(), 0);
    auto widen = [&](const std::vector<std::string>& row) {
      for (std::size_t c = 0; c < row.size(); ++c) width[c] = std::max(width[c], row[c].size());
    };
    widen(header_);
    for (const auto& row : rows_) widen(row);
    auto line = [&](const std::vector<std::string>& row) {
      std::string text(indent);
      for (std::size_t c = 0; c < row.size(); ++c) {
        text += row[c];
        if (c + 1 < row.size()) text.append(width[c] - row[c].size() + 2, ' ');
      }
      while (!text.empty() && text.back() == ' ') text.pop_back();
      out += text;
      out += '\n';
    };
    line(header_);
    for (const auto& row : rows_) line(row);
  }

 private:
  std::vector<std::string> header_;
  std::vector<std::vector<std::string>> rows_;
};

// A full disk or a closed pipe is an error (exit 1), not a silent success.
void write_stdout(const std::string& text) {
  const std::size_t written = std::fwrite(text.data(), 1, text.size(), stdout);
  if (written != text.size() || std::fflush(stdout) != 0 || std::ferror(stdout)) {
    throw std::runtime_error("cannot write to standard output");
  }
}

// ---------------------------------------------------------------- parsing

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) {
    s.remove_suffix(1);
  }
  return s;
}

/// A complete decimal number, "nan", "inf" or "-inf" (any case, optional sign).
std::optional<double> parse_number(std::string_view s) {
  if (!s.empty() && s.front() == '+') {
    s.remove_prefix(1);
    if (!s.empty() && s.front() == '-') return std::nullopt;
  }
  if (s.empty()) return std::nullopt;
  double value = 0.0;
  const char* last = s.data() + s.size();
  const auto [ptr, ec] = std::from_chars(s.data(), last, value, std::chars_format::general);
  if (ec != std::errc() || ptr != last) return std::nullopt;
  return value;
}

std::vector<std::string> input_names(const fuzzy::Engine& engine) {
  std::vector<std::string> names;
  for (const fuzzy::InputVariable& v : engine.spec().inputs) names.push_back(v.name);
  return names;
}

/// Reads `name=value` arguments into a sample in the engine's input order.
std::vector<double> parse_assignments(const fuzzy::Engine& engine,
                                      const std::vector<std::string>& args) {
  const std::size_t n = engine.input_count();
  std::vector<double> values(n, 0.0);
  std::vector<bool> given(n, false);
  for (const std::string& arg : args) {
    const std::size_t eq = arg.find('=');
    if (eq == std::string::npos || eq == 0) {
      throw InputError("malformed argument '" + arg + "': expected name=value");
    }
    const std::string name = arg.substr(0, eq);
    const std::string text = arg.substr(eq + 1);
    const std::optional<std::size_t> index = engine.input_index(name);
    if (!index || *index >= n) {
      throw InputError("unknown input '" + name + "' (inputs: " + join(input_names(engine), ", ") +
                       ")");
    }
    if (given[*index]) throw InputError("input '" + name + "' given more than once");
    const std::optional<double> value = parse_number(text);
    if (!value) {
      throw InputError("input '" + name + "': not a number: '" + text +
                       "' (expected a decimal number, nan, inf or -inf)");
    }
    values[*index] = *value;
    given[*index] = true;
  }
  std::vector<std::string> missing;
  for (std::size_t i = 0; i < n; ++i) {
    if (!given[i]) missing.push_back(engine.spec().inputs[i].name);
  }
  if (missing.size() == 1) throw InputError("missing input " + quoted_list(missing));
  if (!missing.empty()) throw InputError("missing inputs " + quoted_list(missing));
  return values;
}

/// Splits a CSV line at commas; fields are trimmed, a field in double quotes loses them.
std::vector<std::string> split_csv(std::string_view line) {
  std::vector<std::string> fields;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    std::string_view field = trim(line.substr(
        start, comma == std::string_view::npos ? std::string_view::npos : comma - start));
    if (field.size() >= 2 && field.front() == '"' && field.back() == '"') {
      field = field.substr(1, field.size() - 2);
    }
    fields.emplace_back(field);
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return fields;
}

// ---------------------------------------------------------------- loading

/// Loads, validates and compiles a rulebase; errors name the file.
fuzzy::Engine load_engine(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw fuzzy::Error(path + ": no such file");
  try {
    return fuzzy::Engine(fuzzy::load_json(path));
  } catch (const fuzzy::Error& e) {
    const std::string_view what = e.what();
    if (what.substr(0, path.size()) == path) throw;
    throw fuzzy::Error(path + ": " + std::string(what));
  }
}

// ---------------------------------------------------------------- commands

/// The command's arguments split into options and positionals (after `--`, all positional).
struct Arguments {
  std::vector<std::string> positional;
  bool help = false;
  bool csv = false;
  std::optional<unsigned> threads;
};

Arguments parse_arguments(const std::vector<std::string>& args, std::string_view usage,
                          bool eval_options) {
  Arguments out;
  bool options_done = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (options_done || a.size() < 2 || a[0] != '-') {
      out.positional.push_back(a);
    } else if (a == "--") {
      options_done = true;
    } else if (a == "-h" || a == "--help") {
      out.help = true;
    } else if (eval_options && a == "--csv") {
      out.csv = true;
    } else if (eval_options && (a == "--threads" || a.rfind("--threads=", 0) == 0)) {
      std::string value;
      if (a == "--threads") {
        if (i + 1 >= args.size()) throw UsageError("option --threads needs a value", usage);
        value = args[++i];
      } else {
        value = a.substr(std::string_view("--threads=").size());
      }
      unsigned n = 0;
      const auto [ptr, ec] = std::from_chars(value.data(), value.data() + value.size(), n);
      if (ec != std::errc() || ptr != value.data() + value.size()) {
        throw UsageError("option --threads needs a non-negative integer, got '" + value + "'",
                         usage);
      }
      out.threads = n;
    } else {
      throw UsageError("unknown option '" + a + "'", usage);
    }
  }
  return out;
}

std::string describe_activation(const fuzzy::Activation& a) {
  std::string text(fuzzy::to_string(a.kind));
  using Kind = fuzzy::Activation::Kind;
  switch (a.kind) {
    case Kind::first:
    case Kind::last:
      text += " " + std::to_string(a.count);
      if (a.threshold > 0.0) text += " (strength >= " + format_short(a.threshold) + ")";
      break;
    case Kind::highest:
    case Kind::lowest:
      text += " " + std::to_string(a.count);
      break;
    case Kind::threshold:
      text += " " + std::string(fuzzy::to_string(a.comparison)) + " " + format_short(a.threshold);
      break;
    default:
      break;
  }
  return text;
}

std::string describe_defuzzifier(const fuzzy::OutputVariable& v) {
  std::string text(fuzzy::to_string(v.defuzzifier));
  if (fuzzy::is_integral(v.defuzzifier)) {
    text += v.resolution ? " (resolution " + std::to_string(*v.resolution) + ")" : " (exact)";
  } else if (v.weighted_type != fuzzy::WeightedType::automatic) {
    text += " (" + std::string(fuzzy::to_string(v.weighted_type)) + ")";
  }
  return text;
}

template <typename Variable>
std::string term_names(const Variable& v) {
  std::vector<std::string> names;
  for (const fuzzy::Term& t : v.terms) names.push_back(t.name);
  return join(names, ", ");
}

template <typename Variable>
std::string variable_name(const Variable& v) {
  return v.enabled ? v.name : v.name + " (disabled)";
}

int run_check(const std::vector<std::string>& args) {
  const Arguments a = parse_arguments(args, k_check_usage, false);
  if (a.help) {
    write_stdout(std::string(k_check_usage));
    return k_exit_ok;
  }
  if (a.positional.size() != 1) {
    throw UsageError(a.positional.empty() ? "check needs a FILE" : "check takes one FILE",
                     k_check_usage);
  }
  const std::string& path = a.positional[0];
  const fuzzy::Engine engine = load_engine(path);
  const fuzzy::EngineSpec& spec = engine.spec();

  std::string out;
  out += "file: " + path + "\n";
  out += "name: " + spec.name + "\n";
  if (!spec.description.empty()) out += "description: " + spec.description + "\n";
  out += "type: " + engine.type() + "\n";

  out += "\ninputs (" + std::to_string(spec.inputs.size()) + "):\n";
  Table inputs({"name", "range", "lock", "terms"});
  for (const fuzzy::InputVariable& v : spec.inputs) {
    inputs.add(
        {variable_name(v), format_range(v.min, v.max), v.lock_range ? "yes" : "no", term_names(v)});
  }
  inputs.print(out);

  out += "\noutputs (" + std::to_string(spec.outputs.size()) + "):\n";
  Table outputs({"name", "range", "lock", "defuzzifier", "aggregation", "default", "terms"});
  for (const fuzzy::OutputVariable& v : spec.outputs) {
    outputs.add({variable_name(v), format_range(v.min, v.max), v.lock_range ? "yes" : "no",
                 describe_defuzzifier(v),
                 v.aggregation ? std::string(fuzzy::to_string(*v.aggregation)) : "none",
                 format_short(v.default_value), term_names(v)});
  }
  outputs.print(out);

  out += "\nrule blocks (" + std::to_string(spec.rule_blocks.size()) + "):\n";
  Table blocks({"name", "rules", "and", "or", "implication", "activation"});
  std::size_t total = 0;
  for (std::size_t b = 0; b < spec.rule_blocks.size(); ++b) {
    const fuzzy::RuleBlock& block = spec.rule_blocks[b];
    std::size_t from_tables = 0;
    for (const fuzzy::RuleTable& t : block.tables) from_tables += t.to_rules().size();
    const std::size_t count = block.rules.size() + from_tables;
    total += count;
    std::string rules = std::to_string(count);
    if (!block.tables.empty()) {
      rules += " (" + std::to_string(block.rules.size()) + " written, " +
               std::to_string(from_tables) + " from " + std::to_string(block.tables.size()) +
               (block.tables.size() == 1 ? " table)" : " tables)");
    }
    std::string name = block.name.empty() ? "#" + std::to_string(b) : block.name;
    if (!block.enabled) name += " (disabled)";
    blocks.add({name, rules, std::string(fuzzy::to_string(block.conjunction)),
                std::string(fuzzy::to_string(block.disjunction)),
                std::string(fuzzy::to_string(block.implication)),
                describe_activation(block.activation)});
  }
  blocks.print(out);
  out += "\nOK: " + counted(spec.inputs.size(), "input") + ", " +
         counted(spec.outputs.size(), "output") + ", " + counted(total, "rule") + "\n";
  write_stdout(out);
  return k_exit_ok;
}

/// Reads the CSV on `in`, checks every row, then evaluates them all and prints the result.
int eval_csv(const fuzzy::Engine& engine, std::istream& in, unsigned threads) {
  const std::size_t n_in = engine.input_count();
  const std::size_t n_out = engine.output_count();

  std::string line;
  std::size_t line_no = 0;
  std::vector<std::string> header;
  while (std::getline(in, line)) {
    ++line_no;
    if (!trim(line).empty()) {
      header = split_csv(line);
      break;
    }
  }
  if (header.empty()) {
    throw InputError(
        "stdin: no header line (expected the input names: " + join(input_names(engine), ",") + ")");
  }
  const std::string where_header = "stdin:" + std::to_string(line_no) + ": ";
  // column[c] = the input index of CSV column c.
  std::vector<std::size_t> column(header.size());
  std::vector<bool> seen(n_in, false);
  std::vector<std::string> unknown;
  for (std::size_t c = 0; c < header.size(); ++c) {
    const std::optional<std::size_t> index = engine.input_index(header[c]);
    if (!index || *index >= n_in) {
      unknown.push_back(header[c]);
      continue;
    }
    if (seen[*index]) throw InputError(where_header + "column '" + header[c] + "' given twice");
    seen[*index] = true;
    column[c] = *index;
  }
  if (!unknown.empty()) {
    throw InputError(where_header + (unknown.size() == 1 ? "unknown column " : "unknown columns ") +
                     quoted_list(unknown) + " (inputs: " + join(input_names(engine), ", ") + ")");
  }
  std::vector<std::string> missing;
  for (std::size_t i = 0; i < n_in; ++i) {
    if (!seen[i]) missing.push_back(engine.spec().inputs[i].name);
  }
  if (!missing.empty()) {
    throw InputError(where_header + (missing.size() == 1 ? "missing input " : "missing inputs ") +
                     quoted_list(missing));
  }

  std::vector<double> values;  // row-major, input order
  std::size_t rows = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (trim(line).empty()) continue;
    const std::string where = "stdin:" + std::to_string(line_no) + ": ";
    const std::vector<std::string> fields = split_csv(line);
    if (fields.size() != header.size()) {
      throw InputError(where + "expected " + std::to_string(header.size()) + " fields, got " +
                       std::to_string(fields.size()));
    }
    values.resize(values.size() + n_in);
    double* row = values.data() + rows * n_in;
    for (std::size_t c = 0; c < fields.size(); ++c) {
      const std::optional<double> v = parse_number(fields[c]);
      if (!v) {
        throw InputError(where + "column '" + header[c] + "': not a number: '" + fields[c] + "'");
      }
      row[column[c]] = *v;
    }
    ++rows;
  }

  const auto n_rows = static_cast<Eigen::Index>(rows);
  Eigen::MatrixXd inputs(n_rows, static_cast<Eigen::Index>(n_in));
  for (std::size_t r = 0; r < rows; ++r) {
    for (std::size_t i = 0; i < n_in; ++i) {
      inputs(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(i)) = values[r * n_in + i];
    }
  }
  Eigen::MatrixXd outputs(n_rows, static_cast<Eigen::Index>(n_out));
  if (rows > 0) engine.evaluate_batch(inputs, outputs, threads);

  std::string out;
  std::vector<std::string> names = input_names(engine);
  for (const fuzzy::OutputVariable& v : engine.spec().outputs) names.push_back(v.name);
  out += join(names, ",") + "\n";
  for (Eigen::Index r = 0; r < n_rows; ++r) {
    for (Eigen::Index i = 0; i < inputs.cols(); ++i) {
      if (i > 0) out += ',';
      out += format_full(inputs(r, i));
    }
    for (Eigen::Index o = 0; o < outputs.cols(); ++o) {
      if (n_in > 0 || o > 0) out += ',';
      out += format_full(outputs(r, o));
    }
    out += '\n';
  }
  write_stdout(out);
  return k_exit_ok;
}

int run_eval(const std::vector<std::string>& args) {
  const Arguments a = parse_arguments(args, k_eval_usage, true);
  if (a.help) {
    write_stdout(std::string(k_eval_usage));
    return k_exit_ok;
  }
  if (a.positional.empty()) throw UsageError("eval needs a FILE", k_eval_usage);
  if (a.threads && !a.csv) throw UsageError("--threads only applies with --csv", k_eval_usage);
  if (a.csv && a.positional.size() > 1) {
    throw UsageError("--csv reads the inputs from stdin: no name=value arguments", k_eval_usage);
  }
  const fuzzy::Engine engine = load_engine(a.positional[0]);
  if (a.csv) return eval_csv(engine, std::cin, a.threads.value_or(1));

  const std::vector<std::string> assignments(a.positional.begin() + 1, a.positional.end());
  const std::vector<double> inputs = parse_assignments(engine, assignments);
  std::vector<double> outputs(engine.output_count());
  engine.evaluate(inputs, outputs);
  std::string out;
  for (std::size_t o = 0; o < outputs.size(); ++o) {
    out += engine.spec().outputs[o].name + "=" + format_full(outputs[o]) + "\n";
  }
  write_stdout(out);
  return k_exit_ok;
}

int run_explain(const std::vector<std::string>& args) {
  const Arguments a = parse_arguments(args, k_explain_usage, false);
  if (a.help) {
    write_stdout(std::string(k_explain_usage));
    return k_exit_ok;
  }
  if (a.positional.empty()) throw UsageError("explain needs a FILE", k_explain_usage);
  const fuzzy::Engine engine = load_engine(a.positional[0]);
  const fuzzy::EngineSpec& spec = engine.spec();
  const std::vector<std::string> assignments(a.positional.begin() + 1, a.positional.end());
  const std::vector<double> given = parse_assignments(engine, assignments);
  const fuzzy::Explanation ex = engine.explain(given);

  std::string out = spec.name + " (" + engine.type() + ")\n\ninputs:\n";
  Table inputs({"input", "value", "term", "membership"});
  for (std::size_t i = 0; i < spec.inputs.size(); ++i) {
    const fuzzy::InputVariable& v = spec.inputs[i];
    const double used = i < ex.inputs.size() ? ex.inputs[i] : given[i];
    std::string value = format_full(used);
    const bool same = used == given[i] || (std::isnan(used) && std::isnan(given[i]));
    if (!same) value += " (given " + format_full(given[i]) + ")";
    if (v.terms.empty()) inputs.add({v.name, value, "", ""});
    for (std::size_t t = 0; t < v.terms.size(); ++t) {
      const double mu = i < ex.memberships.size() && t < ex.memberships[i].size()
                            ? ex.memberships[i][t]
                            : std::nan("");
      inputs.add({t == 0 ? v.name : "", t == 0 ? value : "", v.terms[t].name, format_short(mu)});
    }
  }
  inputs.print(out);

  out += "\nrules:\n";
  Table rules({"#", "block", "strength", "activated", "rule"});
  for (std::size_t r = 0; r < ex.rules.size(); ++r) {
    const fuzzy::Explanation::RuleFiring& f = ex.rules[r];
    std::string block = "#" + std::to_string(f.block);
    if (f.block < spec.rule_blocks.size() && !spec.rule_blocks[f.block].name.empty()) {
      block = spec.rule_blocks[f.block].name;
    }
    rules.add({std::to_string(r + 1), block, format_short(f.strength), f.activated ? "yes" : "no",
               f.text});
  }
  rules.print(out);

  out += "\noutputs:\n";
  Table outputs({"output", "value", "term", "degree"});
  for (std::size_t o = 0; o < spec.outputs.size(); ++o) {
    const fuzzy::OutputVariable& v = spec.outputs[o];
    const std::string value = format_full(o < ex.outputs.size() ? ex.outputs[o] : std::nan(""));
    const std::vector<fuzzy::Explanation::ActivatedTerm> none;
    const auto& activated = o < ex.sets.size() ? ex.sets[o].activated : none;
    if (activated.empty()) outputs.add({v.name, value, "(no rule activated)", ""});
    for (std::size_t k = 0; k < activated.size(); ++k) {
      const std::size_t t = activated[k].term;
      const std::string term = t < v.terms.size() ? v.terms[t].name : "#" + std::to_string(t);
      outputs.add(
          {k == 0 ? v.name : "", k == 0 ? value : "", term, format_short(activated[k].degree)});
    }
  }
  outputs.print(out);
  write_stdout(out);
  return k_exit_ok;
}

std::string_view usage_of(std::string_view command) {
  if (command == "check") return k_check_usage;
  if (command == "eval") return k_eval_usage;
  if (command == "explain") return k_explain_usage;
  return {};
}

int run(const std::vector<std::string>& args) {
  if (args.empty()) throw UsageError("missing command", k_usage);
  const std::string& command = args[0];
  const std::vector<std::string> rest(args.begin() + 1, args.end());
  if (command == "-h" || command == "--help") {
    write_stdout(std::string(k_usage));
    return k_exit_ok;
  }
  if (command == "--version") {
    write_stdout("fuzzy " FUZZYNAV_VERSION "\n");
    return k_exit_ok;
  }
  if (command == "help") {
    if (rest.empty()) {
      write_stdout(std::string(k_usage));
      return k_exit_ok;
    }
    const std::string_view usage = usage_of(rest[0]);
    if (rest.size() > 1 || usage.empty()) {
      throw UsageError("help: unknown command '" + join(rest, " ") + "'", k_usage);
    }
    write_stdout(std::string(usage));
    return k_exit_ok;
  }
  if (command == "check") return run_check(rest);
  if (command == "eval") return run_eval(rest);
  if (command == "explain") return run_explain(rest);
  if (!command.empty() && command[0] == '-') {
    throw UsageError("unknown option '" + command + "'", k_usage);
  }
  throw UsageError("unknown command '" + command + "'", k_usage);
}

}  // namespace

int main(int argc, char** argv) {
  std::ios::sync_with_stdio(false);
  try {
    return run(std::vector<std::string>(argv + 1, argv + argc));
  } catch (const UsageError& e) {
    std::cerr << "fuzzy: " << e.what() << "\n\n" << e.usage();
    return k_exit_usage;
  } catch (const fuzzy::Error& e) {
    std::cerr << "fuzzy: error: " << e.what() << '\n';
  } catch (const InputError& e) {
    std::cerr << "fuzzy: error: " << e.what() << '\n';
  } catch (const std::exception& e) {
    std::cerr << "fuzzy: error: " << e.what() << '\n';
  }
  return k_exit_error;
}
