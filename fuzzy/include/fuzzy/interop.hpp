#pragma once

#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include <fuzzy/engine_spec.hpp>

namespace fuzzy {

/// The rulebase file formats fuzzynav reads and writes.
enum class Format {
  json,  ///< fuzzynav's own (rules/rulebase.schema.json)
  fll,   ///< fuzzylite's FuzzyLite Language
  fis,   ///< MATLAB's Fuzzy Inference System
  fcl,   ///< IEC 61131-7 Fuzzy Control Language
};

/// Every format, in declaration order (json first).
[[nodiscard]] std::span<const Format> all_formats() noexcept;
/// `"json"`, `"fll"`, `"fis"` or `"fcl"`.
[[nodiscard]] std::string_view to_string(Format format) noexcept;
/// The format called `name` (lower case, as `to_string`), or nothing.
[[nodiscard]] std::optional<Format> format_from_string(std::string_view name) noexcept;
/// The format of a file from its extension (`.json`, `.fll`, `.fis`, `.fcl`,
/// any case), or nothing.
[[nodiscard]] std::optional<Format> format_from_path(const std::filesystem::path& path) noexcept;

/// How foreign files are read.
struct ImportOptions {
  /// By default an imported spec reproduces fuzzylite 6's numbers: it keeps
  /// the sampling resolution of integral defuzzifiers (`Centroid 200`; 100
  /// when none is written) and gets `Compatibility::fuzzylite`.
  /// `exact = true` drops both: the engine then integrates exactly and
  /// follows fuzzynav's conventions (docs/engine.md).
  bool exact = false;
};

/// Reads an FLL engine (fuzzylite 6: every section and property its
/// FllExporter writes, and the obsolete `accumulation`/`lock-valid` keys).
/// The result is validated. `source` names the text in messages.
/// @throws Error "source:line: message 'offending text'".
[[nodiscard]] EngineSpec from_fll(std::string_view text, std::string_view source = "<fll>",
                                  const ImportOptions& options = {});
/// Writes a spec as FLL. Rule tables are written as the rules they stand for.
/// `from_fll(to_fll(s))` equals `s` for specs read from FLL (docs/interop.md
/// lists what FLL cannot hold).
[[nodiscard]] std::string to_fll(const EngineSpec& spec);

/// Reads a MATLAB FIS file (`[System]`, `[Input*]`, `[Output*]`, `[Rules]` in
/// the index form; mamdani and sugeno). @throws Error as `from_fll`.
[[nodiscard]] EngineSpec from_fis(std::string_view text, std::string_view source = "<fis>",
                                  const ImportOptions& options = {});
/// Writes a spec as a FIS file. @throws Error naming what FIS cannot express
/// (several rule blocks with different operators, hedges other than `not`,
/// nested or mixed and/or antecedents, shapes MATLAB lacks).
[[nodiscard]] std::string to_fis(const EngineSpec& spec);

/// Reads an IEC 61131-7 FCL function block (VAR_INPUT, VAR_OUTPUT, FUZZIFY,
/// DEFUZZIFY, RULEBLOCK; fuzzylite's extensions for shapes and norms).
/// @throws Error as `from_fll`.
[[nodiscard]] EngineSpec from_fcl(std::string_view text, std::string_view source = "<fcl>",
                                  const ImportOptions& options = {});
/// Writes a spec as FCL (fuzzylite's dialect). @throws Error naming what FCL
/// cannot express.
[[nodiscard]] std::string to_fcl(const EngineSpec& spec);

/// Reads `text` in `format` (JSON ignores `options`).
[[nodiscard]] EngineSpec parse(std::string_view text, Format format,
                               std::string_view source = "<input>",
                               const ImportOptions& options = {});
/// Writes `spec` in `format`.
[[nodiscard]] std::string write(const EngineSpec& spec, Format format);

/// Reads a rulebase file; the format comes from the extension unless given.
/// @throws Error starting with the path on any problem (unknown extension,
///         unreadable file, or a located parse error).
[[nodiscard]] EngineSpec load(const std::filesystem::path& path,
                              std::optional<Format> format = std::nullopt,
                              const ImportOptions& options = {});
/// Writes a rulebase file atomically (a temporary file in the same directory,
/// renamed over `path`): on error nothing is left half-written. The format
/// comes from the extension unless given.
void save(const EngineSpec& spec, const std::filesystem::path& path,
          std::optional<Format> format = std::nullopt);

}  // namespace fuzzy
