#pragma once

// The bodies of the fuzz harnesses (issue #7), kept out of
// LLVMFuzzerTestOneInput so that a gcc-built test (tests/hardening) can replay
// the regression inputs and the seeds through the very same code.
//
// Each harness feeds the bytes to one parser and, when they load, checks
// properties beyond survival (fuzz/README.md lists them). A broken property,
// or an exception other than fuzzy::Error / uav::Error, is reported through
// `violation`: by default it prints the message and aborts, which
// libFuzzer records as a crash.

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>

#include <fuzzy/engine_spec.hpp>

namespace fuzz {

/// Inputs longer than this are ignored by the file harnesses (bytes).
inline constexpr std::size_t k_max_file_input = 64 * 1024;
/// Inputs longer than this are ignored by the rule and expression harnesses.
inline constexpr std::size_t k_max_line_input = 8 * 1024;

/// The JSON rulebase loader (fuzzy::from_json).
int fuzz_json_rulebase(const std::uint8_t* data, std::size_t size);
/// One rule line (fuzzy::parse_rule, then validation against a fixed engine).
int fuzz_rule_parser(const std::uint8_t* data, std::size_t size);
/// The expression of a `function` term: checked, compiled and evaluated.
int fuzz_function(const std::uint8_t* data, std::size_t size);
/// The FLL importer (fuzzy::from_fll).
int fuzz_fll(const std::uint8_t* data, std::size_t size);
/// The FIS importer (fuzzy::from_fis).
int fuzz_fis(const std::uint8_t* data, std::size_t size);
/// The FCL importer (fuzzy::from_fcl).
int fuzz_fcl(const std::uint8_t* data, std::size_t size);
/// The UAV scenario loader (uav::scenario_from_json).
int fuzz_scenario(const std::uint8_t* data, std::size_t size);

/// A harness by name, as the fuzz/corpus/<name>/ directories are called.
struct Harness {
  std::string_view name;
  int (*run)(const std::uint8_t* data, std::size_t size);
};
/// Every harness, in the order above.
std::span<const Harness> harnesses() noexcept;

/// A broken property, thrown instead of aborting after `set_throw_on_violation(true)`.
struct Violation {
  std::string message;
};
/// By default a broken property prints its message and calls std::abort()
/// (libFuzzer records the input); the replay tests make it throw `Violation`.
void set_throw_on_violation(bool enabled) noexcept;

/// The checks every harness makes on a spec that loaded (fuzz/README.md):
/// the engine builds, evaluates to finite values or the default at the range
/// ends, the midpoints, points derived from `seed`, infinite and NaN inputs;
/// explain() agrees; to_json/from_json give the spec back. `what` names the
/// caller in messages. Reports a violation (see above) when one fails.
void check_loaded_spec(const fuzzy::EngineSpec& spec, std::uint64_t seed, std::string_view what);

}  // namespace fuzz
