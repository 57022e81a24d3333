// Helpers shared by the FLL, FIS and FCL readers and writers, and the
// format-independent entry points of <fuzzy/interop.hpp>.

#include "interop_common.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <limits>
#include <system_error>

#include <fuzzy/error.hpp>
#include <fuzzy/json.hpp>
#include <fuzzy/rule.hpp>

#include <support/file.hpp>
#include <support/text.hpp>

namespace fuzzy::detail {

std::string read_rulebase_file(const std::filesystem::path& path) {
  try {
    return fuzzynav::support::read_file(path, "rulebase file");
  } catch (const fuzzynav::support::FileError& e) {
    throw Error(e.what());
  }
}

void write_rulebase_file(const std::filesystem::path& path, std::string_view text) {
  try {
    fuzzynav::support::write_file(path, text);
  } catch (const fuzzynav::support::FileError& e) {
    throw Error(e.what());
  }
}

std::string pascal_case(std::string_view kebab) {
  std::string out;
  bool upper = true;
  for (const char c : kebab) {
    if (c == '-' || c == '_') {
      upper = true;
      continue;
    }
    out += upper ? static_cast<char>(std::toupper(static_cast<unsigned char>(c))) : c;
    upper = false;
  }
  return out;
}

std::optional<double> parse_number(std::string_view token) {
  if (token.empty()) return std::nullopt;
  std::string_view body = token;
  bool negative = false;
  if (body.front() == '+' || body.front() == '-') {
    negative = body.front() == '-';
    body.remove_prefix(1);
  }
  std::string lower;
  for (const char c : body) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (lower == "nan") return std::numeric_limits<double>::quiet_NaN();
  if (lower == "inf" || lower == "infinity") {
    return negative ? -std::numeric_limits<double>::infinity()
                    : std::numeric_limits<double>::infinity();
  }
  if (body.empty() || body.front() == '+' || body.front() == '-') return std::nullopt;
  double value = 0.0;
  const auto [ptr, ec] = std::from_chars(body.data(), body.data() + body.size(), value);
  if (ec != std::errc{} || ptr != body.data() + body.size()) return std::nullopt;
  return negative ? -value : value;
}

namespace {
bool blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }
}  // namespace

std::vector<std::string_view> split_words(std::string_view text) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < text.size()) {
    while (i < text.size() && blank(text[i])) ++i;
    const std::size_t start = i;
    while (i < text.size() && !blank(text[i])) ++i;
    if (i > start) out.push_back(text.substr(start, i - start));
  }
  return out;
}

std::string_view trim(std::string_view text) {
  while (!text.empty() && blank(text.front())) text.remove_prefix(1);
  while (!text.empty() && blank(text.back())) text.remove_suffix(1);
  return text;
}

std::string quote_text(std::string_view text) {
  return fuzzynav::support::quote_for_message(text, 80);
}

void SourceMap::add(const std::string& pointer, std::size_t line, std::string_view text) {
  lines_[pointer] = {line, std::string(trim(text))};
}

void SourceMap::fail(std::size_t line, std::string_view message, std::string_view text) const {
  std::string out = source_ + ":" + std::to_string(line) + ": " + std::string(message);
  if (!text.empty()) out += " " + quote_text(trim(text));
  throw Error(out);
}

void SourceMap::validate(const EngineSpec& spec) const {
  try {
    fuzzy::validate(spec);
  } catch (const Error& e) {
    const std::string message = e.what();
    std::string pointer;
    std::string rest = message;
    if (!message.empty() && message.front() == '/') {
      const std::size_t colon = message.find(": ");
      if (colon != std::string::npos) {
        pointer = message.substr(0, colon);
        rest = message.substr(colon + 2);
      }
    }
    // The longest recorded prefix (at a '/' boundary) of the pointer.
    std::string probe = pointer;
    for (;;) {
      const auto it = lines_.find(probe);
      if (it != lines_.end()) fail(it->second.first, rest, it->second.second);
      const std::size_t slash = probe.rfind('/');
      if (slash == std::string::npos || probe.empty()) break;
      probe.resize(slash);
    }
    throw Error(source_ + ": " + message);
  }
}

std::vector<std::string> all_rules(const RuleBlock& block) {
  std::vector<std::string> out = block.rules;
  for (const RuleTable& table : block.tables) {
    const std::vector<std::string> more = table.to_rules();
    out.insert(out.end(), more.begin(), more.end());
  }
  return out;
}

namespace {
bool has_kind(const RuleExpression& e, RuleExpression::Kind kind) {
  if (e.kind == kind) return true;
  return std::any_of(e.operands.begin(), e.operands.end(),
                     [&](const RuleExpression& o) { return has_kind(o, kind); });
}
}  // namespace

bool uses_connective(const RuleBlock& block, bool conjunction) {
  if (conjunction && !block.tables.empty()) return true;
  const auto kind =
      conjunction ? RuleExpression::Kind::conjunction : RuleExpression::Kind::disjunction;
  for (const std::string& text : block.rules) {
    try {
      if (has_kind(parse_rule(text).antecedent, kind)) return true;
    } catch (const Error&) {
      return true;
    }
  }
  return false;
}

bool targets_only_weighted(const EngineSpec& spec, const RuleBlock& block) {
  bool any = false;
  const auto weighted = [&](const std::string& name) {
    for (const OutputVariable& o : spec.outputs) {
      if (o.name == name) return !is_integral(o.defuzzifier);
    }
    return false;
  };
  for (const std::string& text : block.rules) {
    try {
      for (const Consequent& c : parse_rule(text).consequents) {
        if (!weighted(c.variable)) return false;
        any = true;
      }
    } catch (const Error&) {
      return false;
    }
  }
  for (const RuleTable& table : block.tables) {
    if (!weighted(table.output)) return false;
    any = true;
  }
  return any;
}

}  // namespace fuzzy::detail

namespace fuzzy {

namespace {
constexpr std::array<std::pair<Format, std::string_view>, 4> k_formats = {{
    {Format::json, "json"},
    {Format::fll, "fll"},
    {Format::fis, "fis"},
    {Format::fcl, "fcl"},
}};
}  // namespace

std::span<const Format> all_formats() noexcept {
  static constexpr std::array<Format, 4> k_all = {Format::json, Format::fll, Format::fis,
                                                  Format::fcl};
  return k_all;
}

std::string_view to_string(Format format) noexcept {
  for (const auto& [f, name] : k_formats) {
    if (f == format) return name;
  }
  return "unknown";
}

std::optional<Format> format_from_string(std::string_view name) noexcept {
  for (const auto& [f, n] : k_formats) {
    if (n == name) return f;
  }
  return std::nullopt;
}

std::optional<Format> format_from_path(const std::filesystem::path& path) noexcept {
  std::string ext;
  try {
    ext = path.extension().string();
  } catch (...) {
    return std::nullopt;
  }
  if (ext.size() < 2) return std::nullopt;
  std::string lower;
  for (std::size_t i = 1; i < ext.size(); ++i) {
    lower += static_cast<char>(std::tolower(static_cast<unsigned char>(ext[i])));
  }
  return format_from_string(lower);
}

EngineSpec parse(std::string_view text, Format format, std::string_view source,
                 const ImportOptions& options) {
  switch (format) {
    case Format::json:
      try {
        return from_json(text);
      } catch (const Error& e) {
        throw Error(std::string(source) + ": " + e.what());
      }
    case Format::fll:
      return from_fll(text, source, options);
    case Format::fis:
      return from_fis(text, source, options);
    case Format::fcl:
      return from_fcl(text, source, options);
  }
  throw Error(std::string(source) + ": unknown format");
}

std::string write(const EngineSpec& spec, Format format) {
  switch (format) {
    case Format::json:
      return to_json(spec);
    case Format::fll:
      return to_fll(spec);
    case Format::fis:
      return to_fis(spec);
    case Format::fcl:
      return to_fcl(spec);
  }
  throw Error("unknown format");
}

namespace {
Format resolve_format(const std::filesystem::path& path, std::optional<Format> format) {
  if (format) return *format;
  if (const auto f = format_from_path(path)) return *f;
  throw Error(path.string() + ": unknown rulebase format " +
              detail::quote_text(path.extension().string()) +
              " (extensions: .json, .fll, .fis, .fcl; or name the format)");
}
}  // namespace

EngineSpec load(const std::filesystem::path& path, std::optional<Format> format,
                const ImportOptions& options) {
  const Format f = resolve_format(path, format);
  const std::string text = detail::read_rulebase_file(path);
  return parse(text, f, path.string(), options);
}

void save(const EngineSpec& spec, const std::filesystem::path& path, std::optional<Format> format) {
  const Format f = resolve_format(path, format);
  std::string text;
  try {
    text = write(spec, f);  // fails before touching the disk
  } catch (const Error& e) {
    throw Error(path.string() + ": " + e.what());
  }
  detail::write_rulebase_file(path, text);
}

}  // namespace fuzzy

namespace fuzzy {

std::string format_number(double value) {
  if (std::isnan(value)) return "nan";  // to_chars writes "-nan" for a negative NaN
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  std::array<char, 32> buffer{};
  const auto [end, ec] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  if (ec != std::errc{}) return "nan";
  return std::string(buffer.data(), end);
}

}  // namespace fuzzy
