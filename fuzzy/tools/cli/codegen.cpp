// `fuzzy codegen FILE --lang c [--type double|float] [--name NAME] --out DIR`: a rulebase
// written out as a standalone C function (fuzzy::generate_c, docs/codegen.md).

#include <array>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

#include <fuzzy/codegen.hpp>
#include <support/file.hpp>

#include "cli.hpp"

namespace fuzzy_cli {

const std::string_view k_codegen_usage =
    "usage: fuzzy codegen FILE --out DIR [--lang c] [--type double] [--name NAME]\n"
    "\n"
    "Writes the rulebase in FILE as standalone C99: DIR/NAME.h declares\n"
    "void NAME_evaluate(const double in[NAME_N_IN], double out[NAME_N_OUT]) and the\n"
    "index and range of every input and output (NAME_IN_<INPUT>, NAME_OUT_<OUTPUT>,\n"
    "..._MIN, ..._MAX); DIR/NAME.c defines it with <math.h> alone: no heap, no recursion,\n"
    "no mutable global, its worst-case stack stated in a comment. It computes what\n"
    "`fuzzy eval` computes, bit for bit (docs/codegen.md). A construct that is not\n"
    "generated yet (a centroid that needs quadrature, a chained output, ...) is an error\n"
    "naming it and its place: exit 1, nothing written.\n"
    "Both files are generated before either is written; each is replaced atomically, as\n"
    "convert writes OUT. DIR is created when missing (its parent must exist).\n"
    "\n"
    "options:\n"
    "  --out DIR      the folder of the two files (required)\n"
    "  --lang c       the language: c (cpp is not generated yet)\n"
    "  --type double  the scalar type: double (float is not generated yet)\n"
    "  --name NAME    the C prefix and file name (default: the rulebase's name, made an\n"
    "                 identifier)\n"
    "  --from FORMAT  format of FILE (json, fll, fis, fcl)\n"
    "  --exact        a foreign file imports with fuzzynav's conventions (fuzzylite's\n"
    "                 are not generated yet)\n"
    "  -h, --help     print this help\n";

namespace {

struct CodegenArguments {
  std::vector<std::string> positional;
  bool help = false;
  std::optional<std::string> out, lang, type, name;
  Source source;
};

CodegenArguments parse_codegen_arguments(const std::vector<std::string>& args) {
  CodegenArguments out;
  const std::array<std::pair<std::string_view, std::optional<std::string>*>, 4> valued = {{
      {"--out", &out.out},
      {"--lang", &out.lang},
      {"--type", &out.type},
      {"--name", &out.name},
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
    if (parse_format_option(args, i, out.source, nullptr, k_codegen_usage)) continue;
    if (parse_valued_option(args, i, valued, k_codegen_usage)) continue;
    throw UsageError("unknown option '" + a + "'", k_codegen_usage);
  }
  return out;
}

}  // namespace

int run_codegen(const std::vector<std::string>& args) {
  const CodegenArguments a = parse_codegen_arguments(args);
  if (a.help) {
    write_stdout(std::string(k_codegen_usage));
    return k_exit_ok;
  }
  if (a.positional.size() != 1) {
    throw UsageError(a.positional.empty() ? "codegen needs a FILE" : "codegen takes one FILE",
                     k_codegen_usage);
  }
  if (!a.out) throw UsageError("codegen needs --out DIR", k_codegen_usage);
  const std::string lang = a.lang.value_or("c");
  if (lang != "c" && lang != "cpp") {
    throw UsageError("option --lang needs c or cpp, got '" + lang + "'", k_codegen_usage);
  }
  const std::string type = a.type.value_or("double");
  if (type != "double" && type != "float") {
    throw UsageError("option --type needs double or float, got '" + type + "'", k_codegen_usage);
  }
  if (lang == "cpp") throw InputError("codegen: --lang cpp is not generated yet (docs/codegen.md)");

  const std::string& path = a.positional[0];
  const fuzzy::EngineSpec spec = load_spec(path, a.source);
  fuzzy::CodegenOptions options;
  options.name = a.name.value_or("");
  options.type = type == "float" ? fuzzy::CodegenType::float_ : fuzzy::CodegenType::double_;
  std::map<std::string, std::string> files;
  try {
    files = fuzzy::generate_c(spec, options);
  } catch (const fuzzy::Error& e) {
    throw fuzzy::Error(path + ": " + e.what());
  }

  const std::filesystem::path dir(*a.out);
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) {
    std::filesystem::create_directory(dir, ec);
    if (ec) throw InputError(dir.string() + ": cannot create the folder: " + ec.message());
  }
  std::string written;
  for (const auto& [name, text] : files) {
    const std::filesystem::path file = dir / name;
    fuzzynav::support::write_file(file, text);
    written += file.string() + "\n";
  }
  write_stdout(written);
  return k_exit_ok;
}

}  // namespace fuzzy_cli
