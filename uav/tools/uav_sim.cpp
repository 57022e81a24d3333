// uav-sim: runs UAV scenarios and writes, per scenario, DIR/NAME/{trajectory.csv, metrics.json,
// figure.svg, replay.html}, plus DIR/index.html, and prints a metrics table. A bad scenario file is
// reported and skipped; the others run. Every run folder is written complete under a temporary name
// and then put in place, index.html last: a failure while writing leaves DIR as it was.

#include <cstdio>
#include <exception>
#include <filesystem>
#include <iostream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "battery_cli.hpp"

#include <fuzzy/error.hpp>
#include <support/file.hpp>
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
    "usage: uav-sim SCENARIO.json... --out DIR [--figure SVG [--caption TEXT]]... [--check]\n"
    "               [--quiet]\n"
    "       uav-sim battery [OPTIONS]   random layouts, three avoiders (uav-sim battery --help)\n"
    "\n"
    "Runs each scenario and writes DIR/NAME/trajectory.csv, DIR/NAME/metrics.json,\n"
    "DIR/NAME/figure.svg, DIR/NAME/replay.html (the interactive replay: a time slider\n"
    "over the run, the avoider's rule tables shaded by firing strength) and\n"
    "DIR/index.html (every figure and the metrics on one page, linking the replays),\n"
    "then prints a metrics table. NAME is the scenario's \"name\" (default: the file stem).\n"
    "\n"
    "  --out DIR      output directory (created if missing)\n"
    "  --figure SVG   an extra figure for index.html, a path relative to DIR (repeatable),\n"
    "                 e.g. control surfaces written by `fuzzy surface`\n"
    "  --caption TEXT what the --figure before it shows (default: its path)\n"
    "  --check        exit 3 unless every run is collision-free, keeps its safety radius,\n"
    "                 arrives and rejoins its path after every avoidance\n"
    "  --quiet        no table on stdout\n"
    "  --help, --version\n"
    "\n"
    "A bad scenario file (unreadable, invalid, a name used twice) is reported on stderr\n"
    "with its file name and skipped; the other scenarios still run and are written.\n"
    "\n"
    "Writing: every run folder is first written complete under a temporary name in DIR\n"
    "(.NAME.tmp-XXXXXXXX, files fsynced), then each is put in place of DIR/NAME as a\n"
    "whole (an atomic exchange; other files in an old DIR/NAME go with it), index.html\n"
    "last. A failure at any point before index.html is in place leaves DIR as it was\n"
    "(folders already put in place are put back, temporary ones removed; a DIR that did\n"
    "not exist stays, empty); a crash meanwhile can leave some folders new, each whole.\n"
    "Other files in DIR are never touched. If an old DIR/NAME cannot be removed (say, an\n"
    "immutable file in it), the new output stands, the old one is left in DIR under its\n"
    "temporary name, and the status is 1.\n"
    "\n"
    "Exit status: 0 ok; 1 a bad scenario file (the others written) or a write failure\n"
    "(DIR as it was, except as said above); 2 usage error (nothing run); 3 a --check\n"
    "failed. When 1 and 3 both apply, the status is 1.\n";

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Arguments {
  std::vector<std::string> scenarios;
  std::string out;
  std::vector<uav::IndexFigure> figures;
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
      a.figures.push_back({value("--figure"), ""});
    } else if (arg == "--caption") {
      if (a.figures.empty() || !a.figures.back().caption.empty()) {
        throw UsageError("--caption follows the --figure it describes (one caption each)");
      }
      a.figures.back().caption = value("--caption");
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

std::string fixed(double v, int precision = 1) {
  if (!std::isfinite(v)) return "-";
  std::ostringstream os;
  os.setf(std::ios::fixed);
  os.precision(precision);
  os << v;
  return os.str();
}

std::string optional(const std::optional<double>& v) { return v ? fixed(*v) : "-"; }

void print_table(const std::vector<uav::ScenarioSpec>& specs,
                 const std::vector<uav::Result>& results) {
  std::printf("%-18s %-8s %-9s %9s %7s %8s %8s %6s %8s %8s %8s %6s %s\n", "scenario", "model",
              "collision", "clearance", "safety", "xte_rms", "xte_max", "ratio", "rejoin_s",
              "arrive_s", "avoid_s", "modes", "ok");
  for (std::size_t i = 0; i < specs.size(); ++i) {
    const uav::Metrics& m = results[i].metrics;
    std::printf("%-18s %-8s %-9s %9s %7s %8s %8s %6s %8s %8s %8s %6zu %s\n", specs[i].name.c_str(),
                uav::to_string(specs[i].model), m.collision ? "YES" : "no",
                fixed(m.min_clearance).c_str(), fixed(specs[i].safety_radius).c_str(),
                fixed(m.cross_track_rms).c_str(), fixed(m.cross_track_max).c_str(),
                fixed(m.path_length_ratio, 3).c_str(), optional(m.time_to_rejoin).c_str(),
                optional(m.arrival_time).c_str(), fixed(m.time_avoiding).c_str(), m.mode_switches,
                uav::passed(specs[i], m) ? "yes" : "NO");
  }
}

/// A scenario that loaded: its spec, ready to run.
struct Loaded {
  uav::ScenarioSpec spec;
  uav::Simulation sim;
};

/// Loads and checks one scenario file; errors name the file.
Loaded load(const std::string& file, std::set<std::string>& names) {
  uav::ScenarioSpec spec = uav::load_scenario(file);
  if (spec.name.empty() || spec.name.find_first_of("/\\") != std::string::npos ||
      spec.name == "." || spec.name == "..") {
    throw uav::Error(file + ": /name: must be a plain file name, got \"" + spec.name + "\"");
  }
  if (names.contains(spec.name)) {
    throw uav::Error(file + ": /name: \"" + spec.name + "\" is used by another scenario");
  }
  try {
    uav::Simulation sim(spec);
    names.insert(spec.name);
    return {std::move(spec), std::move(sim)};
  } catch (const fuzzy::Error& e) {
    throw uav::Error(file + ": /rulebase: " + e.what());
  } catch (const uav::Error& e) {  // the rulebase lacks the avoider's variables
    throw uav::Error(file + ": /rulebase: " + e.what());
  }
}

/// Writes every run folder under a temporary name, puts them in place, then index.html;
/// on a failure puts back what was replaced (see the usage text). Returns false when an
/// old run folder could not be removed afterwards (reported on stderr).
bool write_outputs(const fs::path& out, const std::vector<uav::ScenarioSpec>& specs,
                   const std::vector<std::string>& csvs, const std::vector<std::string>& metrics,
                   const std::vector<std::string>& figures, const std::vector<std::string>& replays,
                   const std::string& index) {
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec) throw uav::Error(out.string() + ": cannot create the directory: " + ec.message());
  std::vector<fuzzynav::support::StagedDirectory> staged;
  staged.reserve(specs.size());
  for (std::size_t i = 0; i < specs.size(); ++i) {
    staged.emplace_back(out / specs[i].name);
    const fs::path dir = staged.back().path();
    fuzzynav::support::write_file(dir / "trajectory.csv", csvs[i]);
    fuzzynav::support::write_file(dir / "metrics.json", metrics[i]);
    fuzzynav::support::write_file(dir / "figure.svg", figures[i]);
    fuzzynav::support::write_file(dir / "replay.html", replays[i]);
  }
  std::size_t committed = 0;
  try {
    for (; committed < staged.size(); ++committed) staged[committed].commit();
    fuzzynav::support::write_file(out / "index.html", index);
  } catch (const std::exception&) {
    while (committed > 0) {
      if (!staged[--committed].roll_back()) {
        std::cerr << "uav-sim: error: " << staged[committed].target().string()
                  << ": cannot put the previous run folder back (it is in '"
                  << staged[committed].path().string() << "')\n";
      }
    }
    throw;
  }
  bool clean = true;
  for (fuzzynav::support::StagedDirectory& s : staged) {
    try {
      s.remove_previous();
    } catch (const std::exception& e) {
      std::cerr << "uav-sim: error: " << e.what() << "\n";
      clean = false;
    }
  }
  return clean;
}

int run(const Arguments& a) {
  // 1. Load and check every file; a bad one is reported and skipped.
  bool bad_file = false;
  std::vector<uav::ScenarioSpec> specs;
  std::vector<uav::Simulation> sims;
  std::set<std::string> names;
  for (const std::string& file : a.scenarios) {
    try {
      Loaded loaded = load(file, names);
      specs.push_back(std::move(loaded.spec));
      sims.push_back(std::move(loaded.sim));
    } catch (const std::exception& e) {
      std::cerr << "uav-sim: error: " << e.what() << "\n";
      bad_file = true;
    }
  }
  if (specs.empty()) return k_bad_input;  // nothing to run: nothing written
  // 2. Run and render in memory.
  std::vector<uav::Result> results;
  std::vector<std::string> figures, csvs, metrics, replays;
  for (std::size_t i = 0; i < sims.size(); ++i) {
    results.push_back(sims[i].run());
    figures.push_back(uav::render_run_svg(specs[i], sims[i].path(), results.back()));
    csvs.push_back(uav::trajectory_csv(results.back()));
    metrics.push_back(uav::metrics_json(specs[i], results.back()));
    const auto* fuzzy_policy = dynamic_cast<const uav::Avoider*>(&sims[i].policy());
    replays.push_back(uav::replay_html(specs[i], sims[i].path(), results.back(),
                                       fuzzy_policy ? &fuzzy_policy->engine() : nullptr));
  }
  const std::string index = uav::index_html(specs, results, a.figures);
  // 3. Write.
  const bool clean = write_outputs(fs::path(a.out), specs, csvs, metrics, figures, replays, index);
  if (!a.quiet) print_table(specs, results);
  if (bad_file || !clean) return k_bad_input;
  if (a.check) {
    for (std::size_t i = 0; i < specs.size(); ++i) {
      if (!uav::passed(specs[i], results[i].metrics)) return k_check_failed;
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
