// What the commands of the `fuzzy` tool share: number formatting, text tables, stdout,
// name=value arguments, loading a rulebase and the common options (cli.hpp).

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

#include "cli.hpp"

namespace fuzzy_cli {

// ---------------------------------------------------------------- formatting

void append_full(std::string& out, double v) {
  if (std::isnan(v)) {
    out += "nan";
  } else if (std::isinf(v)) {
    out += v > 0 ? "inf" : "-inf";
  } else {
    // The shortest text that reads back as the same double (0.3, not 0.29999999999999999):
    // exact for scripts, readable for people.
    std::array<char, 32> buf{};
    const auto result = std::to_chars(buf.data(), buf.data() + buf.size(), v);
    out.append(buf.data(), result.ptr);
  }
}

std::string format_full(double v) {
  std::string out;
  append_full(out, v);
  return out;
}

std::string format_short(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

void Table::print(std::string& out, std::string_view indent) const {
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

// ---------------------------------------------------------------- loading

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

// ---------------------------------------------------------------- options

fuzzy::Format parse_format(const std::string& option, const std::string& value,
                           std::string_view usage) {
  if (const auto f = fuzzy::format_from_string(value)) return *f;
  throw UsageError(
      "option " + option + " needs a format (json, fll, fis or fcl), got '" + value + "'", usage);
}

bool parse_valued_option(
    const std::vector<std::string>& args, std::size_t& i,
    std::span<const std::pair<std::string_view, std::optional<std::string>*>> valued,
    std::string_view usage) {
  const std::string& a = args[i];
  for (const auto& [name, target] : valued) {
    const std::string prefix = std::string(name) + "=";
    if (a == name) {
      if (i + 1 >= args.size()) {
        throw UsageError("option " + std::string(name) + " needs a value", usage);
      }
      *target = args[++i];
      return true;
    }
    if (a.rfind(prefix, 0) == 0) {
      *target = a.substr(prefix.size());
      return true;
    }
  }
  return false;
}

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
                          bool eval_options, bool convert_options) {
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

}  // namespace fuzzy_cli
