// `fuzzy check FILE`: validates and compiles a rulebase and prints a summary of it.

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "cli.hpp"

namespace fuzzy_cli {

const std::string_view k_check_usage =
    "usage: fuzzy check FILE\n"
    "\n"
    "Loads FILE (JSON, FLL, FIS or FCL; --from FORMAT overrides the extension), validates\n"
    "it (ranges, parameters, names, rules, tables) and compiles it.\n"
    "Prints its name, engine type, inputs and outputs (range and terms), the outputs'\n"
    "defuzzifier and aggregation, and the rule count of every rule block.\n"
    "On an invalid file prints the located message (JSON pointer, or file:line for FLL,\n"
    "FIS and FCL; rule line:column) on stderr and exits with status 1.\n";

namespace {

std::string format_range(double lo, double hi) {
  return "[" + format_short(lo) + ", " + format_short(hi) + "]";
}

/// "1 rule", "2 rules".
std::string counted(std::size_t n, std::string_view noun) {
  return std::to_string(n) + " " + std::string(noun) + (n == 1 ? "" : "s");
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
std::string variable_name(const Variable& v) {
  return v.enabled ? v.name : v.name + " (disabled)";
}

}  // namespace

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
    inputs.add({variable_name(v), format_range(v.min, v.max), v.lock_range ? "yes" : "no",
                join(fuzzy::term_names(v), ", ")});
  }
  inputs.print(out);

  out += "\noutputs (" + std::to_string(spec.outputs.size()) + "):\n";
  Table outputs({"name", "range", "lock", "defuzzifier", "aggregation", "default", "terms"});
  for (const fuzzy::OutputVariable& v : spec.outputs) {
    outputs.add({variable_name(v), format_range(v.min, v.max), v.lock_range ? "yes" : "no",
                 describe_defuzzifier(v),
                 v.aggregation ? std::string(fuzzy::to_string(*v.aggregation)) : "none",
                 format_short(v.default_value), join(fuzzy::term_names(v), ", ")});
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

}  // namespace fuzzy_cli
