// The `fuzzy` command-line tool: checks, evaluates and explains rulebases (JSON, and
// fuzzylite's FLL, MATLAB's FIS and IEC FCL), converts between those formats and plots
// control surfaces.
//
// Exit status: 0 on success, 1 when a rulebase or an input value is wrong (the located
// message goes to stderr), 2 on a usage error (unknown command or option, missing
// argument; the message and the usage go to stderr).
#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <iostream>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include <fuzzy/fuzzy.hpp>
#include <support/file.hpp>
#include <support/text.hpp>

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
    "Checks, evaluates, explains and converts fuzzy rulebases: fuzzynav JSON (see\n"
    "rulebase.schema.json), fuzzylite FLL, MATLAB FIS and IEC 61131-7 FCL, told apart by\n"
    "the file extension (.json .fll .fis .fcl) or by --from FORMAT.\n"
    "\n"
    "commands:\n"
    "  check FILE                    validate a rulebase and print a summary\n"
    "  eval FILE name=value ...      evaluate one sample, print output=value lines\n"
    "  eval FILE --csv               evaluate CSV rows from stdin, CSV on stdout\n"
    "  explain FILE name=value ...   print memberships, rule strengths and outputs\n"
    "  convert IN OUT                convert a rulebase between JSON, FLL, FIS and FCL\n"
    "  surface FILE --x IN --y IN --output OUT (--svg PATH | --csv)\n"
    "                                evaluate an output over a grid of two inputs\n"
    "  help [COMMAND]                print this help or a command's help\n"
    "\n"
    "options:\n"
    "  -h, --help                    print help (also after a command)\n"
    "  --version                     print the version\n"
    "  --from FORMAT                 read FILE as json, fll, fis or fcl (any command)\n"
    "  --exact                       a foreign file (FLL/FIS/FCL) gets fuzzynav's exact\n"
    "                                defuzzifiers and conventions instead of fuzzylite's\n"
    "\n"
    "exit status: 0 success, 1 invalid rulebase or input, 2 usage error\n";

constexpr std::string_view k_convert_usage =
    "usage: fuzzy convert IN OUT [--from FORMAT] [--to FORMAT] [--exact]\n"
    "\n"
    "Reads the rulebase IN and writes it to OUT. Formats: json (fuzzynav), fll\n"
    "(fuzzylite), fis (MATLAB), fcl (IEC 61131-7), taken from the extensions unless\n"
    "--from/--to name them. IN is validated first. OUT, a regular file or a new path, is\n"
    "written to a temporary file in its directory (fsync) renamed over it: an error leaves\n"
    "the old OUT as it was and no partial file. A symbolic link is followed (its target\n"
    "replaced, the link kept); a device or FIFO is written straight to, and - is stdout\n"
    "(give --to): a failed write there (a full disk) is an error, exit 1. What a format\n"
    "cannot express is an error naming it (docs/interop.md).\n"
    "\n"
    "A foreign file imports with fuzzylite's conventions (its resolution, its firing\n"
    "threshold), so that the engine reproduces fuzzylite; --exact drops them.\n"
    "\n"
    "options:\n"
    "  --from FORMAT  format of IN (json, fll, fis, fcl)\n"
    "  --to FORMAT    format of OUT\n"
    "  --exact        exact defuzzifiers and fuzzynav's conventions\n"
    "  -h, --help     print this help\n";

constexpr std::string_view k_check_usage =
    "usage: fuzzy check FILE\n"
    "\n"
    "Loads FILE (JSON, FLL, FIS or FCL; --from FORMAT overrides the extension), validates\n"
    "it (ranges, parameters, names, rules, tables) and compiles it.\n"
    "Prints its name, engine type, inputs and outputs (range and terms), the outputs'\n"
    "defuzzifier and aggregation, and the rule count of every rule block.\n"
    "On an invalid file prints the located message (JSON pointer, or file:line for FLL,\n"
    "FIS and FCL; rule line:column) on stderr and exits with status 1.\n";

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
    "significant digits. Rows are read, evaluated and written in blocks of 16384, so any\n"
    "length of input runs in bounded memory. A bad row is reported as stdin:LINE: ... and\n"
    "ends the run with status 1; the blocks before its block have been written by then\n"
    "(nothing is, when it is among the first 16384 rows).\n"
    "An output with lock-previous (fuzzylite's) keeps its value from the row before when\n"
    "no rule fires for it: such rulebases are evaluated row after row, on one thread.\n"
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

constexpr std::string_view k_surface_usage =
    "usage: fuzzy surface FILE --x INPUT --y INPUT --output OUTPUT (--svg PATH | --csv)\n"
    "                    [--steps N] [name=value ...]\n"
    "\n"
    "Evaluates OUTPUT of the rulebase in FILE on an N x N grid spanning the ranges of the\n"
    "inputs --x and --y (both ends included). Every other input is fixed at the value of\n"
    "its name=value argument or, when none is given, at the midpoint of its range.\n"
    "\n"
    "With --csv: prints a header naming x, y and OUTPUT, then one x,y,value row per grid\n"
    "point, x varying fastest, 17 significant digits (nan where no rule fires and the\n"
    "output declares no default).\n"
    "With --svg PATH: writes a self-contained SVG control surface: a heat map (viridis\n"
    "colours, nan cells grey and hatched), axes with the input names and ranges, and a\n"
    "colour bar with the minimum and maximum. PATH is written as convert writes OUT: a\n"
    "regular file through a temporary file renamed over it (a failure leaves the old file\n"
    "and no partial one), a symbolic link's target likewise, a device or FIFO straight;\n"
    "--svg - writes the SVG to stdout.\n"
    "\n"
    "options:\n"
    "  --x INPUT        the input along the horizontal axis\n"
    "  --y INPUT        the input along the vertical axis (not the same as --x)\n"
    "  --output OUTPUT  the output plotted\n"
    "  --svg PATH       write an SVG image to PATH\n"
    "  --csv            print the grid as CSV on stdout\n"
    "  --steps N        grid points per axis, 2 to 1001 (default 41)\n"
    "  -h, --help       print this help\n";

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

/// Appends `v` with 17 significant digits (round-trips a double; printf's %.17g, which
/// to_chars with a precision reproduces); nan/inf/-inf spelled as accepted back.
void append_full(std::string& out, double v) {
  if (std::isnan(v)) {
    out += "nan";
  } else if (std::isinf(v)) {
    out += v > 0 ? "inf" : "-inf";
  } else {
    std::array<char, 32> buf{};
    const auto result =
        std::to_chars(buf.data(), buf.data() + buf.size(), v, std::chars_format::general, 17);
    out.append(buf.data(), result.ptr);
  }
}

/// `append_full` as a string.
std::string format_full(double v) {
  std::string out;
  append_full(out, v);
  return out;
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

/// One `name=value` argument: the input's index (claimed in `named`) and the value.
std::pair<std::size_t, double> parse_assignment(fuzzy::NamedInputs& named, const std::string& arg) {
  const std::size_t eq = arg.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw InputError("malformed argument '" + arg + "': expected name=value");
  }
  const std::string name = arg.substr(0, eq);
  const std::string text = arg.substr(eq + 1);
  const std::size_t index = named.claim(name);
  const std::optional<double> value = parse_number(text);
  if (!value) {
    throw InputError("input '" + name + "': not a number: '" + text +
                     "' (expected a decimal number, nan, inf or -inf)");
  }
  return {index, *value};
}

/// Reads `name=value` arguments into a sample in the engine's input order.
std::vector<double> parse_assignments(const fuzzy::Engine& engine,
                                      const std::vector<std::string>& args) {
  std::vector<double> values(engine.input_count(), 0.0);
  fuzzy::NamedInputs named(engine);
  for (const std::string& arg : args) {
    const auto [index, value] = parse_assignment(named, arg);
    values[index] = value;
  }
  named.require_all();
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

/// How a rulebase file is read: its format (nothing: from the extension) and the import
/// options of foreign formats.
struct Source {
  std::optional<fuzzy::Format> format;
  fuzzy::ImportOptions options;
};

/// Loads and validates a rulebase in any format; errors name the file.
fuzzy::EngineSpec load_spec(const std::string& path, const Source& source) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw fuzzy::Error(path + ": no such file");
  try {
    return fuzzy::load(path, source.format, source.options);
  } catch (const fuzzy::Error& e) {
    const std::string_view what = e.what();
    if (what.substr(0, path.size()) == path) throw;
    throw fuzzy::Error(path + ": " + std::string(what));
  }
}

/// Loads, validates and compiles a rulebase; errors name the file.
fuzzy::Engine load_engine(const std::string& path, const Source& source) {
  const fuzzy::EngineSpec spec = load_spec(path, source);
  try {
    return fuzzy::Engine(spec);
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
  Source source;                    ///< --from, --exact
  std::optional<fuzzy::Format> to;  ///< --to (convert)
};

/// The format named by the value of option `option`.
fuzzy::Format parse_format(const std::string& option, const std::string& value,
                           std::string_view usage) {
  if (const auto f = fuzzy::format_from_string(value)) return *f;
  throw UsageError(
      "option " + option + " needs a format (json, fll, fis or fcl), got '" + value + "'", usage);
}

/// Handles --from, --to (when `with_to`) and --exact at args[i]; true when it was one.
bool parse_format_option(const std::vector<std::string>& args, std::size_t& i, Source& source,
                         std::optional<fuzzy::Format>* to, std::string_view usage) {
  const std::string& a = args[i];
  if (a == "--exact") {
    source.options.exact = true;
    return true;
  }
  for (const std::string name : {"--from", "--to"}) {
    if (name == "--to" && to == nullptr) continue;
    std::string value;
    if (a == name) {
      if (i + 1 >= args.size()) throw UsageError("option " + name + " needs a value", usage);
      value = args[++i];
    } else if (a.rfind(name + "=", 0) == 0) {
      value = a.substr(name.size() + 1);
    } else {
      continue;
    }
    const fuzzy::Format f = parse_format(name, value, usage);
    if (name == "--from") {
      source.format = f;
    } else {
      *to = f;
    }
    return true;
  }
  return false;
}

Arguments parse_arguments(const std::vector<std::string>& args, std::string_view usage,
                          bool eval_options, bool convert_options = false) {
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
    } else if (parse_format_option(args, i, out.source, convert_options ? &out.to : nullptr,
                                   usage)) {
      // --from, --to, --exact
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
  const fuzzy::Engine engine = load_engine(path, a.source);
  const fuzzy::EngineSpec& spec = engine.spec();

  std::string out;
  out += "file: " + path + "\n";
  out += "name: " + spec.name + "\n";
  if (!spec.description.empty()) out += "description: " + spec.description + "\n";
  out += "type: " + engine.type() + "\n";
  if (spec.compatibility != fuzzy::Compatibility::exact) {
    out += "compatibility: " + std::string(fuzzy::to_string(spec.compatibility)) +
           " (reproduces fuzzylite 6; --exact for fuzzynav's conventions)\n";
  }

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

/// Rows read, evaluated and written at a time by `eval --csv`: memory stays bounded
/// whatever the input's length, and each block is still one batch for the engine.
constexpr std::size_t k_csv_block_rows = std::size_t{1} << 14U;

/// One CSV data line parsed into `row` (input order, through `column`); nothing allocated.
/// @throws InputError "stdin:LINE: ..." on a wrong field count or a field that is no number.
void parse_csv_row(std::string_view line, std::size_t line_no,
                   const std::vector<std::string>& header, const std::vector<std::size_t>& column,
                   double* row) {
  const auto where = [&] { return "stdin:" + std::to_string(line_no) + ": "; };
  const std::size_t fields =
      static_cast<std::size_t>(std::count(line.begin(), line.end(), ',')) + 1;
  if (fields != header.size()) {
    throw InputError(where() + "expected " + std::to_string(header.size()) + " fields, got " +
                     std::to_string(fields));
  }
  std::size_t start = 0;
  for (std::size_t c = 0; c < fields; ++c) {
    const std::size_t comma = line.find(',', start);
    std::string_view field = trim(line.substr(
        start, comma == std::string_view::npos ? std::string_view::npos : comma - start));
    if (field.size() >= 2 && field.front() == '"' && field.back() == '"') {
      field = field.substr(1, field.size() - 2);
    }
    const std::optional<double> v = parse_number(field);
    if (!v) {
      throw InputError(where() + "column '" + header[c] + "': not a number: '" +
                       std::string(field) + "'");
    }
    row[column[c]] = *v;
    start = comma + 1;
  }
}

/// Reads the CSV on `in` and writes the inputs and outputs of every row, block after block
/// of `k_csv_block_rows` rows: read and checked, evaluated as one batch, written.
int eval_csv(const fuzzy::Engine& engine, std::istream& in, unsigned threads) {
  const std::size_t n_in = engine.input_count();
  const std::size_t n_out = engine.output_count();

  std::string line;
  std::size_t line_no = 0;
  std::vector<std::string> header;
  while (std::getline(in, line)) {
    ++line_no;
    // A UTF-8 byte-order mark (spreadsheets write one) is not part of the first name.
    const std::string_view text =
        line_no == 1 ? fuzzynav::support::strip_utf8_bom(line) : std::string_view(line);
    if (!trim(text).empty()) {
      header = split_csv(text);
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
  std::vector<std::string> unknown;
  for (std::size_t c = 0; c < header.size(); ++c) {
    const std::optional<std::size_t> index = engine.input_index(header[c]);
    if (!index || *index >= n_in) unknown.push_back(header[c]);
  }
  if (!unknown.empty()) {
    throw InputError(where_header + (unknown.size() == 1 ? "unknown column " : "unknown columns ") +
                     quoted_list(unknown) + " (inputs: " + join(input_names(engine), ", ") + ")");
  }
  try {
    fuzzy::NamedInputs named(engine);
    for (std::size_t c = 0; c < header.size(); ++c) column[c] = named.claim(header[c]);
    named.require_all();
  } catch (const fuzzy::Error& e) {
    throw InputError(where_header + e.what());
  }

  const auto& spec_outputs = engine.spec().outputs;
  const bool stateful = std::any_of(spec_outputs.begin(), spec_outputs.end(),
                                    [](const fuzzy::OutputVariable& v) { return v.lock_previous; });
  // fuzzylite's lock-previous: rows in order, each one's outputs the next one's previous.
  std::vector<double> sample(n_in), state(n_out, std::numeric_limits<double>::quiet_NaN());
  Eigen::MatrixXd inputs(static_cast<Eigen::Index>(k_csv_block_rows),
                         static_cast<Eigen::Index>(n_in));
  Eigen::MatrixXd outputs(static_cast<Eigen::Index>(k_csv_block_rows),
                          static_cast<Eigen::Index>(n_out));

  std::vector<std::string> names = input_names(engine);
  for (const fuzzy::OutputVariable& v : spec_outputs) names.push_back(v.name);
  std::string out = join(names, ",") + "\n";  // printed with the first block
  bool input_done = false;
  while (!input_done) {
    std::size_t rows = 0;
    while (rows < k_csv_block_rows && std::getline(in, line)) {
      ++line_no;
      if (trim(line).empty()) continue;
      parse_csv_row(line, line_no, header, column, sample.data());
      for (std::size_t i = 0; i < n_in; ++i) {
        inputs(static_cast<Eigen::Index>(rows), static_cast<Eigen::Index>(i)) = sample[i];
      }
      ++rows;
    }
    input_done = rows < k_csv_block_rows;
    const auto n_rows = static_cast<Eigen::Index>(rows);
    if (stateful) {
      for (Eigen::Index r = 0; r < n_rows; ++r) {
        for (std::size_t i = 0; i < n_in; ++i) sample[i] = inputs(r, static_cast<Eigen::Index>(i));
        engine.evaluate(sample, state, state);
        for (std::size_t o = 0; o < n_out; ++o) outputs(r, static_cast<Eigen::Index>(o)) = state[o];
      }
    } else if (rows > 0) {
      engine.evaluate_batch(inputs.topRows(n_rows), outputs.topRows(n_rows), threads);
    }
    for (Eigen::Index r = 0; r < n_rows; ++r) {
      for (Eigen::Index i = 0; i < inputs.cols(); ++i) {
        if (i > 0) out += ',';
        append_full(out, inputs(r, i));
      }
      for (Eigen::Index o = 0; o < outputs.cols(); ++o) {
        if (n_in > 0 || o > 0) out += ',';
        append_full(out, outputs(r, o));
      }
      out += '\n';
    }
    write_stdout(out);
    out.clear();
  }
  if (in.bad()) throw InputError("stdin: cannot read");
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
  const fuzzy::Engine engine = load_engine(a.positional[0], a.source);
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
  const fuzzy::Engine engine = load_engine(a.positional[0], a.source);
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

// ---------------------------------------------------------------- surface

constexpr std::size_t k_default_steps = 41;
constexpr std::size_t k_min_steps = 2;
constexpr std::size_t k_max_steps = 1001;

/// The options of `surface`; positionals are FILE then name=value arguments.
struct SurfaceArguments {
  std::vector<std::string> positional;
  bool help = false;
  bool csv = false;
  std::optional<std::string> x, y, output, svg, steps;
  Source source;  ///< --from, --exact
};

SurfaceArguments parse_surface_arguments(const std::vector<std::string>& args) {
  SurfaceArguments out;
  const std::array<std::pair<std::string_view, std::optional<std::string>*>, 5> valued = {{
      {"--x", &out.x},
      {"--y", &out.y},
      {"--output", &out.output},
      {"--svg", &out.svg},
      {"--steps", &out.steps},
  }};
  bool options_done = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (options_done || a.size() < 2 || a[0] != '-') {
      out.positional.push_back(a);
      continue;
    }
    if (a == "--") {
      options_done = true;
      continue;
    }
    if (a == "-h" || a == "--help") {
      out.help = true;
      continue;
    }
    if (a == "--csv") {
      out.csv = true;
      continue;
    }
    if (parse_format_option(args, i, out.source, nullptr, k_surface_usage)) continue;
    bool matched = false;
    for (const auto& [name, target] : valued) {
      const std::string prefix = std::string(name) + "=";
      if (a == name) {
        if (i + 1 >= args.size()) {
          throw UsageError("option " + std::string(name) + " needs a value", k_surface_usage);
        }
        *target = args[++i];
      } else if (a.rfind(prefix, 0) == 0) {
        *target = a.substr(prefix.size());
      } else {
        continue;
      }
      matched = true;
      break;
    }
    if (!matched) throw UsageError("unknown option '" + a + "'", k_surface_usage);
  }
  return out;
}

std::string output_names(const fuzzy::Engine& engine) {
  std::vector<std::string> names;
  for (const fuzzy::OutputVariable& v : engine.spec().outputs) names.push_back(v.name);
  return join(names, ", ");
}

std::size_t surface_input(const fuzzy::Engine& engine, const std::string& name,
                          std::string_view option) {
  const std::optional<std::size_t> index = engine.input_index(name);
  if (!index || *index >= engine.input_count()) {
    throw InputError(std::string(option) + ": unknown input '" + name +
                     "' (inputs: " + join(input_names(engine), ", ") + ")");
  }
  return *index;
}

std::size_t parse_steps(const std::optional<std::string>& text) {
  if (!text) return k_default_steps;
  std::size_t n = 0;
  const char* last = text->data() + text->size();
  const auto [ptr, ec] = std::from_chars(text->data(), last, n);
  if (text->empty() || ec != std::errc() || ptr != last || n < k_min_steps || n > k_max_steps) {
    throw InputError("--steps: expected an integer from " + std::to_string(k_min_steps) + " to " +
                     std::to_string(k_max_steps) + ", got '" + *text + "'");
  }
  return n;
}

/// `steps` points from lo to hi, both included exactly.
std::vector<double> grid_axis(double lo, double hi, std::size_t steps) {
  std::vector<double> axis(steps);
  const double last = static_cast<double>(steps - 1);
  for (std::size_t i = 0; i < steps; ++i) {
    axis[i] = lo + (hi - lo) * (static_cast<double>(i) / last);
  }
  axis.back() = hi;
  return axis;
}

using fuzzynav::support::xml_escape;

/// Viridis (matplotlib's perceptually uniform map) sampled at 9 evenly spaced points;
/// `viridis` interpolates linearly between them.
constexpr std::array<std::array<int, 3>, 9> k_viridis = {{{0x44, 0x01, 0x54},
                                                          {0x47, 0x2d, 0x7b},
                                                          {0x3b, 0x52, 0x8b},
                                                          {0x2c, 0x72, 0x8e},
                                                          {0x21, 0x90, 0x8c},
                                                          {0x27, 0xad, 0x81},
                                                          {0x5d, 0xc8, 0x63},
                                                          {0xaa, 0xdc, 0x32},
                                                          {0xfd, 0xe7, 0x25}}};

std::string hex_colour(const std::array<double, 3>& rgb) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", static_cast<unsigned>(std::lround(rgb[0])),
                static_cast<unsigned>(std::lround(rgb[1])),
                static_cast<unsigned>(std::lround(rgb[2])));
  return buf;
}

/// The colour of t in [0, 1] (clamped).
std::string viridis(double t) {
  t = std::clamp(t, 0.0, 1.0);
  const double pos = t * static_cast<double>(k_viridis.size() - 1);
  const auto k = std::min(static_cast<std::size_t>(pos), k_viridis.size() - 2);
  const double f = pos - static_cast<double>(k);
  std::array<double, 3> rgb{};
  for (std::size_t c = 0; c < 3; ++c) {
    rgb[c] = (1.0 - f) * k_viridis[k][c] + f * k_viridis[k + 1][c];
  }
  return hex_colour(rgb);
}

/// Coordinates in the SVG, 2 decimals.
std::string px(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

/// What a surface plot shows.
struct Surface {
  std::string title;
  std::string subtitle;  // the fixed inputs
  std::string x_name, y_name, output_name;
  double x_min = 0.0, x_max = 1.0, y_min = 0.0, y_max = 1.0;
  std::size_t steps = 0;
  Eigen::VectorXd values;  // steps x steps, x fastest
};

std::string render_svg(const Surface& s) {
  constexpr double k_left = 80.0, k_top = 70.0, k_size = 400.0;
  constexpr double k_bar_left = k_left + k_size + 40.0, k_bar_width = 20.0;
  constexpr double k_width = k_bar_left + k_bar_width + 90.0;
  constexpr double k_height = k_top + k_size + 70.0;
  constexpr int k_ticks = 4;

  double lo = 0.0, hi = 0.0;
  bool any_finite = false;
  std::size_t nan_cells = 0;
  for (Eigen::Index i = 0; i < s.values.size(); ++i) {
    const double v = s.values(i);
    if (!std::isfinite(v)) {
      ++nan_cells;
      continue;
    }
    if (!any_finite) lo = hi = v;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
    any_finite = true;
  }

  std::string o;
  o += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  o += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + px(k_width) + "\" height=\"" +
       px(k_height) + "\" viewBox=\"0 0 " + px(k_width) + " " + px(k_height) +
       "\" font-family=\"sans-serif\" font-size=\"12\">\n";
  o += "<title>" + xml_escape(s.title) + "</title>\n";
  o += "<defs>\n<pattern id=\"nan\" patternUnits=\"userSpaceOnUse\" width=\"6\" height=\"6\">"
       "<rect width=\"6\" height=\"6\" fill=\"#c8c8c8\"/>"
       "<path d=\"M0,6 L6,0 M-1,1 L1,-1 M5,7 L7,5\" stroke=\"#808080\" stroke-width=\"1\"/>"
       "</pattern>\n";
  o += "<linearGradient id=\"ramp\" x1=\"0\" y1=\"1\" x2=\"0\" y2=\"0\">";
  for (std::size_t k = 0; k < k_viridis.size(); ++k) {
    const double t = static_cast<double>(k) / static_cast<double>(k_viridis.size() - 1);
    o += "<stop offset=\"" + px(t) + "\" stop-color=\"" + viridis(t) + "\"/>";
  }
  o += "</linearGradient>\n</defs>\n";
  o += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  o += "<text x=\"" + px(k_width / 2) + "\" y=\"28\" text-anchor=\"middle\" font-size=\"16\">" +
       xml_escape(s.title) + "</text>\n";
  if (!s.subtitle.empty()) {
    o += "<text x=\"" + px(k_width / 2) + "\" y=\"48\" text-anchor=\"middle\" fill=\"#444\">" +
         xml_escape(s.subtitle) + "</text>\n";
  }

  // The heat map: row j (y) drawn from the bottom up, column i (x) from left to right.
  const double n = static_cast<double>(s.steps);
  auto edge = [&](std::size_t k) { return k_size * static_cast<double>(k) / n; };
  o += "<g shape-rendering=\"crispEdges\">\n";
  for (std::size_t j = 0; j < s.steps; ++j) {
    const double y0 = k_top + k_size - edge(j + 1);
    const double y1 = k_top + k_size - edge(j);
    for (std::size_t i = 0; i < s.steps; ++i) {
      const double v = s.values(static_cast<Eigen::Index>(j * s.steps + i));
      std::string fill;
      if (!std::isfinite(v)) {
        fill = "url(#nan)";
      } else {
        fill = viridis(hi > lo ? (v - lo) / (hi - lo) : 0.5);
      }
      const double x0 = k_left + edge(i);
      const double x1 = k_left + edge(i + 1);
      o += "<rect x=\"" + px(x0) + "\" y=\"" + px(y0) + "\" width=\"" + px(x1 - x0) +
           "\" height=\"" + px(y1 - y0) + "\" fill=\"" + fill + "\"/>\n";
    }
  }
  o += "</g>\n";
  o += "<rect x=\"" + px(k_left) + "\" y=\"" + px(k_top) + "\" width=\"" + px(k_size) +
       "\" height=\"" + px(k_size) + "\" fill=\"none\" stroke=\"black\"/>\n";

  // Axes: ticks at the range ends and in between, labels with the input names.
  for (int k = 0; k <= k_ticks; ++k) {
    const double f = static_cast<double>(k) / k_ticks;
    const double tx = k_left + f * k_size;
    const double ty = k_top + k_size - f * k_size;
    const double bottom = k_top + k_size;
    o += "<line x1=\"" + px(tx) + "\" y1=\"" + px(bottom) + "\" x2=\"" + px(tx) + "\" y2=\"" +
         px(bottom + 5) + "\" stroke=\"black\"/>\n";
    o += "<text x=\"" + px(tx) + "\" y=\"" + px(bottom + 19) + "\" text-anchor=\"middle\">" +
         format_short(s.x_min + f * (s.x_max - s.x_min)) + "</text>\n";
    o += "<line x1=\"" + px(k_left - 5) + "\" y1=\"" + px(ty) + "\" x2=\"" + px(k_left) +
         "\" y2=\"" + px(ty) + "\" stroke=\"black\"/>\n";
    o += "<text x=\"" + px(k_left - 8) + "\" y=\"" + px(ty + 4) + "\" text-anchor=\"end\">" +
         format_short(s.y_min + f * (s.y_max - s.y_min)) + "</text>\n";
  }
  o += "<text x=\"" + px(k_left + k_size / 2) + "\" y=\"" + px(k_top + k_size + 45) +
       "\" text-anchor=\"middle\" font-size=\"14\">" + xml_escape(s.x_name) + "</text>\n";
  const std::string y_label_x = px(k_left - 55), y_label_y = px(k_top + k_size / 2);
  o += "<text x=\"" + y_label_x + "\" y=\"" + y_label_y +
       "\" text-anchor=\"middle\" font-size=\"14\" transform=\"rotate(-90 " + y_label_x + " " +
       y_label_y + ")\">" + xml_escape(s.y_name) + "</text>\n";

  // The colour bar, its min and max, the output name and (if any) the nan swatch.
  const double bar_height = nan_cells > 0 ? k_size - 40 : k_size;
  o += "<rect x=\"" + px(k_bar_left) + "\" y=\"" + px(k_top) + "\" width=\"" + px(k_bar_width) +
       "\" height=\"" + px(bar_height) + "\" fill=\"" + (any_finite ? "url(#ramp)" : "url(#nan)") +
       "\" stroke=\"black\"/>\n";
  const std::string label_x = px(k_bar_left + k_bar_width + 6);
  o += "<text x=\"" + label_x + "\" y=\"" + px(k_top + 10) + "\">" +
       (any_finite ? format_short(hi) : "nan") + "</text>\n";
  o += "<text x=\"" + label_x + "\" y=\"" + px(k_top + bar_height) + "\">" +
       (any_finite ? format_short(lo) : "nan") + "</text>\n";
  o += "<text x=\"" + px(k_bar_left + k_bar_width / 2) + "\" y=\"" + px(k_top - 10) +
       "\" text-anchor=\"middle\" font-size=\"14\">" + xml_escape(s.output_name) + "</text>\n";
  if (nan_cells > 0) {
    const double swatch_top = k_top + k_size - 20;
    o += "<rect x=\"" + px(k_bar_left) + "\" y=\"" + px(swatch_top) + "\" width=\"" +
         px(k_bar_width) + "\" height=\"20\" fill=\"url(#nan)\" stroke=\"black\"/>\n";
    o += "<text x=\"" + label_x + "\" y=\"" + px(swatch_top + 14) + "\">nan</text>\n";
  }
  o += "</svg>\n";
  return o;
}

int run_surface(const std::vector<std::string>& args) {
  const SurfaceArguments a = parse_surface_arguments(args);
  if (a.help) {
    write_stdout(std::string(k_surface_usage));
    return k_exit_ok;
  }
  if (a.positional.empty()) throw UsageError("surface needs a FILE", k_surface_usage);
  std::vector<std::string> missing;
  if (!a.x) missing.emplace_back("--x");
  if (!a.y) missing.emplace_back("--y");
  if (!a.output) missing.emplace_back("--output");
  if (!missing.empty()) {
    throw UsageError("surface needs " + join(missing, ", "), k_surface_usage);
  }
  if (a.csv == a.svg.has_value()) {
    throw UsageError(
        a.csv ? "--svg and --csv exclude each other" : "surface needs --svg PATH or --csv",
        k_surface_usage);
  }
  if (a.svg && a.svg->empty()) throw UsageError("option --svg needs a PATH", k_surface_usage);
  const std::size_t steps = parse_steps(a.steps);

  const fuzzy::Engine engine = load_engine(a.positional[0], a.source);
  const fuzzy::EngineSpec& spec = engine.spec();
  const std::size_t xi = surface_input(engine, *a.x, "--x");
  const std::size_t yi = surface_input(engine, *a.y, "--y");
  if (xi == yi) {
    throw InputError("--x and --y are both '" + *a.x + "': choose two different inputs");
  }
  const std::optional<std::size_t> output = engine.output_index(*a.output);
  if (!output || *output >= engine.output_count()) {
    throw InputError("--output: unknown output '" + *a.output +
                     "' (outputs: " + output_names(engine) + ")");
  }

  // The fixed inputs: given as name=value, or the midpoint of their range.
  const std::size_t n_in = engine.input_count();
  std::vector<double> fixed(n_in);
  for (std::size_t i = 0; i < n_in; ++i) fixed[i] = 0.5 * (spec.inputs[i].min + spec.inputs[i].max);
  fuzzy::NamedInputs named(engine);
  for (auto it = a.positional.begin() + 1; it != a.positional.end(); ++it) {
    const auto [index, value] = parse_assignment(named, *it);
    if (index == xi || index == yi) {
      throw InputError("input '" + spec.inputs[index].name + "' is the " +
                       (index == xi ? "--x" : "--y") + " axis: it cannot be fixed");
    }
    fixed[index] = value;
  }

  const fuzzy::InputVariable& xv = spec.inputs[xi];
  const fuzzy::InputVariable& yv = spec.inputs[yi];
  const std::vector<double> xs = grid_axis(xv.min, xv.max, steps);
  const std::vector<double> ys = grid_axis(yv.min, yv.max, steps);
  const auto rows = static_cast<Eigen::Index>(steps * steps);
  Eigen::MatrixXd inputs(rows, static_cast<Eigen::Index>(n_in));
  for (std::size_t j = 0; j < steps; ++j) {
    for (std::size_t i = 0; i < steps; ++i) {
      const auto r = static_cast<Eigen::Index>(j * steps + i);
      for (std::size_t k = 0; k < n_in; ++k) inputs(r, static_cast<Eigen::Index>(k)) = fixed[k];
      inputs(r, static_cast<Eigen::Index>(xi)) = xs[i];
      inputs(r, static_cast<Eigen::Index>(yi)) = ys[j];
    }
  }
  Eigen::MatrixXd outputs(rows, static_cast<Eigen::Index>(engine.output_count()));
  engine.evaluate_batch(inputs, outputs, 0);
  const fuzzy::OutputVariable& ov = spec.outputs[*output];

  if (a.csv) {
    std::string out = xv.name + "," + yv.name + "," + ov.name + "\n";
    for (Eigen::Index r = 0; r < rows; ++r) {
      out += format_full(inputs(r, static_cast<Eigen::Index>(xi))) + "," +
             format_full(inputs(r, static_cast<Eigen::Index>(yi))) + "," +
             format_full(outputs(r, static_cast<Eigen::Index>(*output))) + "\n";
    }
    write_stdout(out);
    return k_exit_ok;
  }

  Surface s;
  s.title = (spec.name.empty() ? std::string("rulebase") : spec.name) + ": " + ov.name + " over " +
            xv.name + " and " + yv.name;
  std::vector<std::string> others;
  for (std::size_t k = 0; k < n_in; ++k) {
    if (k != xi && k != yi) others.push_back(spec.inputs[k].name + " = " + format_short(fixed[k]));
  }
  if (!others.empty()) s.subtitle = "fixed: " + join(others, ", ");
  s.x_name = xv.name;
  s.y_name = yv.name;
  s.output_name = ov.name;
  s.x_min = xv.min;
  s.x_max = xv.max;
  s.y_min = yv.min;
  s.y_max = yv.max;
  s.steps = steps;
  s.values = outputs.col(static_cast<Eigen::Index>(*output));
  fuzzynav::support::write_file(*a.svg, render_svg(s));
  if (!fuzzynav::support::is_stdout(*a.svg)) {
    write_stdout(*a.svg + ": " + std::to_string(steps) + " x " + std::to_string(steps) +
                 " surface of " + ov.name + "\n");
  }
  return k_exit_ok;
}

int run_convert(const std::vector<std::string>& args) {
  const Arguments a = parse_arguments(args, k_convert_usage, false, true);
  if (a.help) {
    write_stdout(std::string(k_convert_usage));
    return k_exit_ok;
  }
  if (a.positional.size() != 2) {
    throw UsageError(
        a.positional.size() < 2 ? "convert needs IN and OUT" : "convert takes IN and OUT",
        k_convert_usage);
  }
  const std::string& in = a.positional[0];
  const std::string& out = a.positional[1];
  if (!a.to && !fuzzy::format_from_path(out)) {
    throw UsageError("cannot tell the format of '" + out +
                         "' from its extension (.json, .fll, .fis, .fcl): give --to FORMAT",
                     k_convert_usage);
  }
  if (!a.source.format && !fuzzy::format_from_path(in)) {
    throw UsageError("cannot tell the format of '" + in +
                         "' from its extension (.json, .fll, .fis, .fcl): give --from FORMAT",
                     k_convert_usage);
  }
  const fuzzy::EngineSpec spec = load_spec(in, a.source);
  (void)fuzzy::Engine(spec);  // compiles: a file that loads but cannot run is not written
  fuzzy::save(spec, out, a.to);
  return k_exit_ok;
}

std::string_view usage_of(std::string_view command) {
  if (command == "convert") return k_convert_usage;
  if (command == "surface") return k_surface_usage;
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
  if (command == "surface") return run_surface(rest);
  if (command == "convert") return run_convert(rest);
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
