// `fuzzy convert IN OUT`: converts a rulebase between JSON, FLL, FIS and FCL.

#include <string>
#include <string_view>
#include <vector>

#include "cli.hpp"

namespace fuzzy_cli {

const std::string_view k_convert_usage =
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

}  // namespace fuzzy_cli
