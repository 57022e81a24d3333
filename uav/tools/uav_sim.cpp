// uav-sim: runs UAV scenarios and writes, per scenario, DIR/NAME/{trajectory.csv, metrics.json,
// figure.svg}, plus DIR/index.html, and prints a metrics table. Every scenario is loaded and
// checked before anything is written: a bad file leaves the output directory untouched.

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
#include <iostream>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "battery_cli.hpp"

#include <fuzzy/error.hpp>
#include <uav/report.hpp>
#include <uav/scenario.hpp>
#include <uav/simulation.hpp>

namespace fs = std::filesystem;

namespace {

constexpr int k_ok = 0;
constexpr int k_bad_input = 1;
constexpr int k_usage = 2;
constexpr int k_check_failed = 3;

const char* const k_usage_text =
    "usage: uav-sim SCENARIO.json... --out DIR [--figure SVG]... [--check] [--quiet]\n"
    "\n"
    "Runs each scenario and writes DIR/NAME/trajectory.csv, DIR/NAME/metrics.json,\n"
    "DIR/NAME/figure.svg and DIR/index.html (every figure and the metrics on one page),\n"
    "then prints a metrics table. NAME is the scenario's \"name\" (default: the file stem).\n"
    "\n"
    "  --out DIR      output directory (created if missing)\n"
    "  --figure SVG   an extra figure for index.html, a path relative to DIR (repeatable),\n"
    "                 e.g. control surfaces written by `fuzzy surface`\n"
    "  --check        exit 3 unless every run is collision-free, keeps its safety radius,\n"
    "                 arrives and rejoins its path after every avoidance\n"
    "  --quiet        no table on stdout\n"
    "  --help, --version\n"
    "\n"
    "Exit status: 0 ok, 1 bad scenario or write failure (nothing written), 2 usage error,\n"
    "3 a --check failed.\n";

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Arguments {
  std::vector<std::string> scenarios;
  std::string out;
  std::vector<std::string> figures;
  bool check = false;
  bool quiet = false;
};

Arguments parse(int argc, char** argv) {
  Arguments a;
  bool have_out = false;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto value = [&](const char* name) {
      if (i + 1 >= argc) throw UsageError(std::string(name) + " needs a value");
      return std::string(argv[++i]);
    };
    if (arg == "--out") {
      a.out = value("--out");
      have_out = true;
    } else if (arg == "--figure") {
      a.figures.push_back(value("--figure"));
    } else if (arg == "--check") {
      a.check = true;
    } else if (arg == "--quiet") {
      a.quiet = true;
    } else if (arg.size() > 1 && arg[0] == '-') {
      throw UsageError("unknown option " + arg);
    } else {
      a.scenarios.push_back(arg);
    }
  }
  if (a.scenarios.empty()) throw UsageError("no scenario given");
  if (!have_out || a.out.empty()) throw UsageError("--out DIR is required");
  return a;
}

/// Writes `text` to `path` through a temporary file in the same directory and a rename.
void write_file(const fs::path& path, const std::string& text) {
  std::random_device seed;
  const fs::path temp =
      path.parent_path() / ("." + path.filename().string() + ".tmp" + std::to_string(seed()));
  std::FILE* file = std::fopen(temp.c_str(), "wx");
  if (file == nullptr) {
    throw uav::Error(path.string() + ": cannot write: " + std::strerror(errno));
  }
  const std::size_t written = std::fwrite(text.data(), 1, text.size(), file);
  const bool flushed = std::fflush(file) == 0 && std::ferror(file) == 0;
  const bool closed = std::fclose(file) == 0;
  std::error_code ec;
  if (written != text.size() || !flushed || !closed) {
    fs::remove(temp, ec);
    throw uav::Error(path.string() + ": cannot write: write failed");
  }
  fs::rename(temp, path, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(temp, ignored);
    throw uav::Error(path.string() + ": cannot write: " + ec.message());
  }
}

std::string fixed(double v, int precision = 1) {
  if (!std::isfinite(v)) return "-";
  std::ostringstream os;
  os.setf(std::ios::fixed);
  os.precision(precision);
  os << v;
  return os.str();
}

std::string optional(const std::optional<double>& v) { return v ? fixed(*v) : "-"; }

bool passes(const uav::ScenarioSpec& spec, const uav::Metrics& m) {
  return !m.collision && m.min_clearance >= spec.safety_radius && m.arrival_time.has_value() &&
         m.rejoined;
}

void print_table(const std::vector<uav::ScenarioSpec>& specs,
                 const std::vector<uav::Result>& results) {
  std::printf("%-18s %-8s %-9s %9s %7s %8s %8s %6s %8s %8s %8s %6s %s\n", "scenario", "model",
              "collision", "clearance", "safety", "xte_rms", "xte_max", "ratio", "rejoin_s",
              "arrive_s", "avoid_s", "modes", "ok");
  for (std::size_t i = 0; i < specs.size(); ++i) {
    const uav::Metrics& m = results[i].metrics;
    std::printf("%-18s %-8s %-9s %9s %7s %8s %8s %6s %8s %8s %8s %6zu %s\n", specs[i].name.c_str(),
                specs[i].model == uav::VehicleModel::paper ? "paper" : "unicycle",
                m.collision ? "YES" : "no", fixed(m.min_clearance).c_str(),
                fixed(specs[i].safety_radius).c_str(), fixed(m.cross_track_rms).c_str(),
                fixed(m.cross_track_max).c_str(), fixed(m.path_length_ratio, 3).c_str(),
                optional(m.time_to_rejoin).c_str(), optional(m.arrival_time).c_str(),
                fixed(m.time_avoiding).c_str(), m.mode_switches,
                passes(specs[i], m) ? "yes" : "NO");
  }
}

int run(const Arguments& a) {
  // 1. Load and check everything; nothing is written before this succeeds.
  std::vector<uav::ScenarioSpec> specs;
  std::vector<uav::Simulation> sims;
  std::set<std::string> names;
  for (const std::string& file : a.scenarios) {
    uav::ScenarioSpec spec = uav::load_scenario(file);
    if (spec.name.empty() || spec.name.find_first_of("/\\") != std::string::npos ||
        spec.name == "." || spec.name == "..") {
      throw uav::Error(file + ": /name: must be a plain file name, got \"" + spec.name + "\"");
    }
    if (!names.insert(spec.name).second) {
      throw uav::Error(file + ": /name: \"" + spec.name + "\" is used by another scenario");
    }
    try {
      sims.emplace_back(spec);
    } catch (const fuzzy::Error& e) {
      throw uav::Error(file + ": /rulebase: " + e.what());
    } catch (const uav::Error& e) {  // the rulebase lacks the avoider's variables
      throw uav::Error(file + ": /rulebase: " + e.what());
    }
    specs.push_back(std::move(spec));
  }
  // 2. Run and render in memory.
  std::vector<uav::Result> results;
  std::vector<std::string> figures, csvs, metrics;
  for (std::size_t i = 0; i < sims.size(); ++i) {
    results.push_back(sims[i].run());
    figures.push_back(uav::render_run_svg(specs[i], sims[i].path(), results.back()));
    csvs.push_back(uav::trajectory_csv(results.back()));
    metrics.push_back(uav::metrics_json(specs[i], results.back()));
  }
  const std::string index = uav::index_html(specs, results, a.figures);
  // 3. Write.
  const fs::path out(a.out);
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec) throw uav::Error(a.out + ": cannot create the directory: " + ec.message());
  for (std::size_t i = 0; i < specs.size(); ++i) {
    const fs::path dir = out / specs[i].name;
    fs::create_directories(dir, ec);
    if (ec) throw uav::Error(dir.string() + ": cannot create the directory: " + ec.message());
    write_file(dir / "trajectory.csv", csvs[i]);
    write_file(dir / "metrics.json", metrics[i]);
    write_file(dir / "figure.svg", figures[i]);
  }
  write_file(out / "index.html", index);
  if (!a.quiet) print_table(specs, results);
  if (a.check) {
    for (std::size_t i = 0; i < specs.size(); ++i) {
      if (!passes(specs[i], results[i].metrics)) return k_check_failed;
    }
  }
  return k_ok;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1 && std::string_view(argv[1]) == "battery") return battery_main(argc - 1, argv + 1);
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--help" || arg == "-h") {
      std::cout << k_usage_text;
      return k_ok;
    }
    if (arg == "--version") {
      std::cout << "uav-sim (fuzzynav) " << FUZZYNAV_VERSION << "\n";
      return k_ok;
    }
  }
  try {
    const Arguments a = parse(argc, argv);
    const int rc = run(a);
    std::cout.flush();
    if (!std::cout) {
      std::cerr << "uav-sim: error: cannot write to standard output\n";
      return k_bad_input;
    }
    return rc;
  } catch (const UsageError& e) {
    std::cerr << "uav-sim: " << e.what() << "\n\n" << k_usage_text;
    return k_usage;
  } catch (const std::exception& e) {
    std::cerr << "uav-sim: error: " << e.what() << "\n";
    return k_bad_input;
  }
}
