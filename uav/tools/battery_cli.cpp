// uav-sim battery: random layouts flown by one or more avoiders, side by side
// (docs/uav-battery.md).

#include "battery_cli.hpp"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <fuzzy/error.hpp>
#include <support/file.hpp>
#include <uav/battery.hpp>
#include <uav/scenario.hpp>

namespace fs = std::filesystem;

namespace {

const char* const k_usage =
    "usage: uav-sim battery [--kind KIND]... [--count N] [--seed S] [--model MODEL]\n"
    "                       [--avoider NAME]... [--rulebase FILE] [--threads T]\n"
    "                       [--out DIR] [--quiet]\n"
    "\n"
    "Generates N random layouts of each KIND (deterministic per seed), flies each with\n"
    "every avoider on both vehicle models (or MODEL), and prints a summary per kind,\n"
    "model and avoider. With --out, writes DIR/battery.csv (one row per run),\n"
    "DIR/battery.json (the summary) and DIR/failures/NAME-AVOIDER.json: each failing\n"
    "layout as a scenario file that `uav-sim` replays exactly.\n"
    "\n"
    "  --kind KIND      static, moving, hostile, clutter, narrow-gap, near-end, waypoints\n"
    "                   or all (repeatable; default static)\n"
    "  --count N        layouts per kind (default 100)\n"
    "  --seed S         the battery's seed (default 1)\n"
    "  --model MODEL    unicycle, paper or both (default both)\n"
    "  --avoider NAME   fuzzy (default), apf, velocity-obstacle, all (the three), or\n"
    "                   fuzzy-nearest (the fuzzy avoider before the battery); repeatable\n"
    "  --rulebase FILE  the fuzzy avoider's rulebase (default: the installed or\n"
    "                   source tree's rules/uav_avoidance.json)\n"
    "  --threads T      threads (default: one per core)\n"
    "  --quiet          no progress bar, no table\n"
    "\n"
    "Exit status: 0 every run passed, 1 bad input or write failure, 2 usage error,\n"
    "3 some run failed (collision, clearance, arrival or rejoin).\n";

struct Usage : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Options {
  std::vector<uav::LayoutKind> kinds;
  std::size_t count = 100;
  std::uint64_t seed = 1;
  std::vector<uav::VehicleModel> models{uav::VehicleModel::unicycle, uav::VehicleModel::paper};
  std::vector<std::string> avoiders;
  std::string rulebase;
  unsigned threads = 0;
  std::string out;
  bool quiet = false;
};

std::uint64_t parse_unsigned(const std::string& flag, const std::string& text, std::uint64_t max) {
  std::size_t used = 0;
  unsigned long long v = 0;
  try {
    if (text.empty() || text[0] == '-') throw std::invalid_argument(text);
    v = std::stoull(text, &used);
  } catch (const std::exception&) {
    throw Usage(flag + " needs a whole number, got '" + text + "'");
  }
  if (used != text.size() || v > max) {
    throw Usage(flag + " needs a whole number up to " + std::to_string(max) + ", got '" + text +
                "'");
  }
  return v;
}

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto value = [&] {
      if (i + 1 >= argc) throw Usage(arg + " needs a value");
      return std::string(argv[++i]);
    };
    if (arg == "--kind") {
      const std::string v = value();
      if (v == "all") {
        for (const auto k : uav::all_layout_kinds()) o.kinds.push_back(k);
      } else if (const auto k = uav::layout_kind(v)) {
        o.kinds.push_back(*k);
      } else {
        throw Usage("--kind: unknown kind '" + v +
                    "' (kinds: static, moving, hostile, clutter, narrow-gap, near-end, waypoints, "
                    "all)");
      }
    } else if (arg == "--count") {
      o.count = parse_unsigned(arg, value(), 1000000);
    } else if (arg == "--seed") {
      o.seed = parse_unsigned(arg, value(), UINT64_MAX);
    } else if (arg == "--threads") {
      o.threads = static_cast<unsigned>(parse_unsigned(arg, value(), 1024));
    } else if (arg == "--model") {
      const std::string v = value();
      if (v == "both") {
        o.models = {uav::VehicleModel::unicycle, uav::VehicleModel::paper};
      } else if (v == "unicycle") {
        o.models = {uav::VehicleModel::unicycle};
      } else if (v == "paper") {
        o.models = {uav::VehicleModel::paper};
      } else {
        throw Usage("--model: expected unicycle, paper or both, got '" + v + "'");
      }
    } else if (arg == "--avoider") {
      const std::string v = value();
      if (v == "all") {
        for (const char* a : {"fuzzy", "apf", "velocity-obstacle"}) o.avoiders.emplace_back(a);
        continue;
      }
      if (v != "fuzzy" && v != "fuzzy-nearest" && v != "apf" && v != "velocity-obstacle") {
        throw Usage("--avoider: unknown avoider '" + v +
                    "' (avoiders: fuzzy, apf, velocity-obstacle, all, fuzzy-nearest)");
      }
      o.avoiders.push_back(v);
    } else if (arg == "--rulebase") {
      o.rulebase = value();
    } else if (arg == "--out") {
      o.out = value();
      if (o.out.empty()) throw Usage("--out needs a directory");
    } else if (arg == "--quiet") {
      o.quiet = true;
    } else {
      throw Usage("unknown argument '" + arg + "'");
    }
  }
  if (o.kinds.empty()) o.kinds = {uav::LayoutKind::static_obstacles};
  if (o.avoiders.empty()) o.avoiders = {"fuzzy"};
  if (o.count == 0) throw Usage("--count must be at least 1");
  return o;
}

/// The default rulebase: beside the executable's installed share directory, or the source
/// tree's rules/ (the build tree's tools sit three levels below the source in `cmake -B
/// build`, four in a preset's build/NAME), or rules/ below the working directory.
std::string default_rulebase(const char* argv0) {
  std::error_code ec;
  const fs::path exe = fs::canonical("/proc/self/exe", ec);
  const fs::path from = ec ? fs::path(argv0).parent_path() : exe.parent_path();
  for (const fs::path& candidate :
       {from / "../share/fuzzynav/rules/uav_avoidance.json",
        from / "../../../../rules/uav_avoidance.json", from / "../../../rules/uav_avoidance.json",
        from / "../../rules/uav_avoidance.json", fs::path("rules/uav_avoidance.json")}) {
    if (fs::is_regular_file(candidate, ec)) return fs::weakly_canonical(candidate, ec).string();
  }
  throw std::runtime_error(
      "cannot find rules/uav_avoidance.json beside uav-sim: give --rulebase FILE");
}

std::string fixed(double v, int digits) {
  if (!std::isfinite(v)) return v > 0 ? "inf" : (v < 0 ? "-inf" : "nan");
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

std::string percent(std::size_t n, std::size_t of) {
  return of == 0 ? "-" : fixed(100.0 * static_cast<double>(n) / static_cast<double>(of), 1) + "%";
}

void write_text(const fs::path& path, const std::string& text) {
  fuzzynav::support::write_file(path, text);
}

struct Group {
  uav::LayoutKind kind;
  uav::VehicleModel model;
  std::string avoider;
  std::vector<const uav::BatteryRun*> runs;
  std::vector<const uav::BatteryRun*> target;  // in the target class
};

}  // namespace

int battery_main(int argc, char** argv) {
  Options o;
  try {
    for (int i = 1; i < argc; ++i) {
      if (std::strcmp(argv[i], "--help") == 0 || std::strcmp(argv[i], "-h") == 0) {
        std::cout << k_usage;
        return 0;
      }
    }
    o = parse(argc, argv);
  } catch (const Usage& e) {
    std::cerr << "uav-sim battery: " << e.what() << "\n\n" << k_usage;
    return 2;
  }
  try {
    const std::string rulebase =
        o.rulebase.empty() ? default_rulebase(argv[0]) : fs::absolute(o.rulebase).string();
    uav::BatteryOptions bo;
    bo.kinds = o.kinds;
    bo.count = o.count;
    bo.seed = o.seed;
    bo.models = o.models;
    bo.avoiders = o.avoiders;
    bo.rulebase = rulebase;
    bo.threads = o.threads;
    const bool bar = !o.quiet && isatty(STDERR_FILENO) == 1;
    const auto started = std::chrono::steady_clock::now();
    const uav::BatteryReport report =
        uav::fly_battery(bo, [&](const std::string& name, std::size_t done, std::size_t total) {
          if (!bar) return;
          const int width = 40;
          const int filled = static_cast<int>(width * done / total);
          std::fprintf(stderr, "\r%-18s [%s%s] %zu/%zu", name.c_str(),
                       std::string(filled, '#').c_str(), std::string(width - filled, '.').c_str(),
                       done, total);
          if (done == total) std::fputc('\n', stderr);
        });
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    const std::vector<uav::ScenarioSpec>& specs = report.layouts;
    // Groups in a fixed order: kind, model, avoider.
    std::vector<Group> groups;
    for (const auto kind : o.kinds) {
      for (const auto model : o.models) {
        for (const std::string& avoider : o.avoiders) {
          Group g{kind, model, avoider, {}, {}};
          for (const uav::BatteryRun& r : report.runs) {
            if (r.kind != kind || r.model != model || r.avoider != avoider) continue;
            g.runs.push_back(&r);
            if (r.in_target_class) g.target.push_back(&r);
          }
          groups.push_back(std::move(g));
        }
      }
    }
    std::size_t failed = 0;
    for (const auto& r : report.runs) failed += r.passed ? 0 : 1;
    if (!o.quiet) {
      std::printf("%-11s %-8s %-17s %6s %9s %9s %9s %8s %8s %8s %7s %7s\n", "kind", "model",
                  "avoider", "runs", "collide", "clearance", "arrived", "unrejoin", "xte_rms",
                  "xte_max", "ratio", "avoid_s");
      for (const Group& g : groups) {
        const uav::BatterySummary s = uav::summarize(g.runs);
        std::printf(
            "%-11s %-8s %-17s %6zu %9s %9s %9s %8zu %8s %8s %7s %7s\n", uav::to_string(g.kind),
            uav::to_string(g.model), g.avoider.c_str(), s.runs,
            percent(s.collisions, s.runs).c_str(), percent(s.clearance_violations, s.runs).c_str(),
            percent(s.arrivals, s.runs).c_str(), s.not_rejoined,
            fixed(s.cross_track_rms_median, 1).c_str(), fixed(s.cross_track_max_median, 1).c_str(),
            fixed(s.path_ratio_median, 3).c_str(), fixed(s.time_avoiding_median, 1).c_str());
      }
      std::printf("%zu runs in %.1f s wall (%zu failed)\n", specs.size() * o.avoiders.size(),
                  seconds, failed);
    }
    if (!o.out.empty()) {
      const fs::path out(o.out);
      fs::create_directories(out / "failures");
      std::ostringstream csv;
      csv << "kind,index,model,avoider,in_target_class,collision,min_clearance,clearance_ok,"
             "arrived,arrival_time,rejoined,cross_track_rms,cross_track_max,path_length_ratio,"
             "time_avoiding,mode_switches,passed\n";
      for (std::size_t k = 0; k < report.runs.size(); ++k) {
        const uav::BatteryRun& r = report.runs[k];
        const uav::Metrics& m = r.metrics;
        csv << uav::to_string(r.kind) << ',' << r.index << ',' << uav::to_string(r.model) << ','
            << r.avoider << ',' << (r.in_target_class ? 1 : 0) << ',' << (m.collision ? 1 : 0)
            << ',' << fixed(m.min_clearance, 3) << ',' << (r.clearance_ok ? 1 : 0) << ','
            << (m.arrival_time ? 1 : 0) << ',' << (m.arrival_time ? fixed(*m.arrival_time, 2) : "")
            << ',' << (m.rejoined ? 1 : 0) << ',' << fixed(m.cross_track_rms, 3) << ','
            << fixed(m.cross_track_max, 3) << ',' << fixed(m.path_length_ratio, 4) << ','
            << fixed(m.time_avoiding, 2) << ',' << m.mode_switches << ',' << (r.passed ? 1 : 0)
            << '\n';
        if (!r.passed) {
          uav::ScenarioSpec spec = specs[k % specs.size()];
          uav::set_avoider(spec, r.avoider);
          uav::save_scenario(spec, out / "failures" / (spec.name + "-" + r.avoider + ".json"));
        }
      }
      write_text(out / "battery.csv", csv.str());
      std::ostringstream js;
      js << "{\n  \"seed\": " << o.seed << ",\n  \"count\": " << o.count
         << ",\n  \"wall_seconds\": " << fixed(seconds, 2) << ",\n  \"groups\": [\n";
      for (std::size_t k = 0; k < groups.size(); ++k) {
        const Group& g = groups[k];
        const uav::BatterySummary s = uav::summarize(g.runs);
        const uav::BatterySummary t = uav::summarize(g.target);
        js << "    {\"kind\": \"" << uav::to_string(g.kind) << "\", \"model\": \""
           << uav::to_string(g.model) << "\", \"avoider\": \"" << g.avoider
           << "\", \"runs\": " << s.runs << ", \"collisions\": " << s.collisions
           << ", \"clearance_violations\": " << s.clearance_violations
           << ", \"arrivals\": " << s.arrivals << ", \"not_rejoined\": " << s.not_rejoined
           << ", \"passed\": " << s.passed << ", \"target_class_runs\": " << t.runs
           << ", \"target_class_collisions\": " << t.collisions
           << ", \"cross_track_rms_median\": " << fixed(s.cross_track_rms_median, 3)
           << ", \"cross_track_max_median\": " << fixed(s.cross_track_max_median, 3)
           << ", \"path_ratio_median\": " << fixed(s.path_ratio_median, 4)
           << ", \"time_avoiding_median\": " << fixed(s.time_avoiding_median, 2) << "}"
           << (k + 1 < groups.size() ? ",\n" : "\n");
      }
      js << "  ]\n}\n";
      write_text(out / "battery.json", js.str());
    }
    return failed == 0 ? 0 : 3;
  } catch (const std::exception& e) {
    std::cerr << "uav-sim battery: error: " << e.what() << "\n";
    return 1;
  }
}
