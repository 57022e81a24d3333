// The `fuzzy` command-line tool: checks, evaluates and explains rulebases (JSON, and
// fuzzylite's FLL, MATLAB's FIS and IEC FCL), converts between those formats and plots
// control surfaces. This file dispatches to the commands (one file each) and reports
// their errors.
//
// Exit status: 0 on success, 1 when a rulebase or an input value is wrong (the located
// message goes to stderr), 2 on a usage error (unknown command or option, missing
// argument; the message and the usage go to stderr).
#include <exception>
#include <iostream>
#include <string>
#include <string_view>
#include <vector>

#include "cli.hpp"

#ifndef FUZZYNAV_VERSION
#define FUZZYNAV_VERSION "unknown"
#endif

namespace fuzzy_cli {
namespace {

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
    "  codegen FILE --out DIR        write the rulebase as a standalone C function\n"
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

std::string_view usage_of(std::string_view command) {
  if (command == "convert") return k_convert_usage;
  if (command == "surface") return k_surface_usage;
  if (command == "check") return k_check_usage;
  if (command == "eval") return k_eval_usage;
  if (command == "explain") return k_explain_usage;
  if (command == "codegen") return k_codegen_usage;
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
  if (command == "codegen") return run_codegen(rest);
  if (!command.empty() && command[0] == '-') {
    throw UsageError("unknown option '" + command + "'", k_usage);
  }
  throw UsageError("unknown command '" + command + "'", k_usage);
}

}  // namespace
}  // namespace fuzzy_cli

int main(int argc, char** argv) {
  std::ios::sync_with_stdio(false);
  try {
    return fuzzy_cli::run(std::vector<std::string>(argv + 1, argv + argc));
  } catch (const fuzzy_cli::UsageError& e) {
    std::cerr << "fuzzy: " << e.what() << "\n\n" << e.usage();
    return fuzzy_cli::k_exit_usage;
  } catch (const fuzzy::Error& e) {
    std::cerr << "fuzzy: error: " << e.what() << '\n';
  } catch (const fuzzy_cli::InputError& e) {
    std::cerr << "fuzzy: error: " << e.what() << '\n';
  } catch (const std::exception& e) {
    std::cerr << "fuzzy: error: " << e.what() << '\n';
  }
  return fuzzy_cli::k_exit_error;
}
