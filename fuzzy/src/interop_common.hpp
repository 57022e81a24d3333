#pragma once

// Helpers shared by the FLL, FIS and FCL readers and writers. Internal.

#include <cstddef>
#include <filesystem>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <fuzzy/engine_spec.hpp>
#include <fuzzy/interop.hpp>

namespace fuzzy::detail {

/// The whole rulebase file (support::read_file, at most 64 MiB; docs/limits.md).
/// @throws Error "path: cannot open: reason", "path: file larger than 64 MiB ...".
std::string read_rulebase_file(const std::filesystem::path& path);
/// Writes a saved rulebase with support::write_file: atomically to a regular file or a
/// new path, straight to a device or FIFO, "-" to stdout. @throws Error "path: cannot write: ...".
void write_rulebase_file(const std::filesystem::path& path, std::string_view text);

/// "gaussian-product" -> "GaussianProduct" (fuzzylite's class names).
std::string pascal_case(std::string_view kebab);

/// The value of `values` whose `to_string` in PascalCase is `name`.
template <typename E, typename Values>
std::optional<E> from_pascal(std::string_view name, const Values& values) {
  for (const E v : values) {
    if (pascal_case(to_string(v)) == name) return v;
  }
  return std::nullopt;
}

using fuzzy::format_number;
/// Parses a whole token as a double ("nan", "inf", "-inf" too); nothing if it is not one.
std::optional<double> parse_number(std::string_view token);

/// Splits on runs of blanks (spaces, tabs, CR).
std::vector<std::string_view> split_words(std::string_view text);
/// Without leading and trailing blanks.
std::string_view trim(std::string_view text);

/// A text quoted for a message: control characters replaced, long text cut.
std::string quote_text(std::string_view text);

/// Where each part of a spec came from in a text file, to turn the JSON
/// pointers of `validate` into `source:line` messages.
class SourceMap {
 public:
  explicit SourceMap(std::string_view source) : source_(source) {}
  /// Records that the element at JSON pointer `pointer` is on line `line`
  /// (1-based), whose text is `text`.
  void add(const std::string& pointer, std::size_t line, std::string_view text);
  /// "source:line: message 'text'".
  [[noreturn]] void fail(std::size_t line, std::string_view message, std::string_view text) const;
  /// Validates `spec`; an error is re-thrown located at the line of the
  /// longest recorded prefix of its pointer.
  void validate(const EngineSpec& spec) const;
  const std::string& source() const { return source_; }

 private:
  std::string source_;
  std::map<std::string, std::pair<std::size_t, std::string>> lines_;
};

/// The rules a block stands for: its rules, then its tables' cells.
std::vector<std::string> all_rules(const RuleBlock& block);

/// True when some rule of `block` uses `and` (conjunction) or `or`
/// (disjunction) in its antecedent. Rules that do not parse count as using both.
bool uses_connective(const RuleBlock& block, bool conjunction);

/// True when every output a block assigns to has a weighted defuzzifier.
bool targets_only_weighted(const EngineSpec& spec, const RuleBlock& block);

}  // namespace fuzzy::detail
