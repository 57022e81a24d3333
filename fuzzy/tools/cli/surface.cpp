// `fuzzy surface FILE --x IN --y IN --output OUT (--svg PATH | --csv)`: one output over a
// grid of two inputs (the grid is fuzzy::surface_grid's), as CSV or as an SVG picture.

#include <array>
#include <charconv>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include <fuzzy/surface.hpp>
#include <support/file.hpp>

#include "cli.hpp"
#include "surface_svg.hpp"

namespace fuzzy_cli {

const std::string_view k_surface_usage =
    "usage: fuzzy surface FILE --x INPUT --y INPUT --output OUTPUT (--svg PATH | --csv)\n"
    "                    [--steps N] [name=value ...]\n"
    "\n"
    "Evaluates OUTPUT of the rulebase in FILE on an N x N grid spanning the ranges of the\n"
    "inputs --x and --y (both ends included). Every other input is fixed at the value of\n"
    "its name=value argument or, when none is given, at the midpoint of its range.\n"
    "\n"
    "With --csv: prints a header naming x, y and OUTPUT, then one x,y,value row per grid\n"
    "point, x varying fastest, shortest exact numbers (nan where no rule fires and the\n"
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

namespace {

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
    if (parse_valued_option(args, i, valued, k_surface_usage)) continue;
    throw UsageError("unknown option '" + a + "'", k_surface_usage);
  }
  return out;
}

std::string output_names(const fuzzy::Engine& engine) { return join(engine.output_names(), ", "); }

std::size_t surface_input(const fuzzy::Engine& engine, const std::string& name,
                          std::string_view option) {
  const std::optional<std::size_t> index = engine.input_index(name);
  if (!index || *index >= engine.input_count()) {
    throw InputError(std::string(option) + ": unknown input '" + name +
                     "' (inputs: " + join(engine.input_names(), ", ") + ")");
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

}  // namespace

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
  const fuzzy::SurfaceGrid grid = fuzzy::surface_grid(engine, xi, yi, *output, steps, fixed, 0);
  const fuzzy::OutputVariable& ov = spec.outputs[*output];

  if (a.csv) {
    std::string out = xv.name + "," + yv.name + "," + ov.name + "\n";
    for (Eigen::Index j = 0; j < grid.y.size(); ++j) {
      for (Eigen::Index i = 0; i < grid.x.size(); ++i) {
        out += format_full(grid.x(i)) + "," + format_full(grid.y(j)) + "," +
               format_full(grid.values(j, i)) + "\n";
      }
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
  s.values = grid.values;
  fuzzynav::support::write_file(*a.svg, render_svg(s));
  if (!fuzzynav::support::is_stdout(*a.svg)) {
    write_stdout(*a.svg + ": " + std::to_string(steps) + " x " + std::to_string(steps) +
                 " surface of " + ov.name + "\n");
  }
  return k_exit_ok;
}

}  // namespace fuzzy_cli
