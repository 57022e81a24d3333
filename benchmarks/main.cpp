// fuzzynav_bench: Google Benchmark's flags, plus
//   --accuracy_out=FILE          write errors and allocation counts (JSON) to FILE
//   --accuracy_samples=N         inputs per engine for the errors (default 128)
//   --reference_resolution=R     samples of the reference centroid (default 1e7)
//   --accuracy_only              skip the timed benchmarks
//   --limit_pairs=N              only the engine / hand-written pairs of limit.cpp, N of each
//                                (run without random interleaving: benchmarks/limit_pairs.py)
#include <cstdlib>
#include <exception>
#include <fstream>
#include <iostream>
#include <string>
#include <string_view>
#include <vector>

#include <benchmark/benchmark.h>
#include <fl/Headers.h>

#include "bench.hpp"
#include "cases.hpp"
#include "limit.hpp"

namespace {

bool take_flag(std::string_view arg, std::string_view name, std::string& value) {
  if (arg.substr(0, name.size()) != name) return false;
  if (arg.size() == name.size()) {
    value.clear();
    return true;
  }
  if (arg[name.size()] != '=') return false;
  value = std::string(arg.substr(name.size() + 1));
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  std::string accuracy_out;
  std::size_t samples = 128;
  int reference_resolution = 10'000'000;
  bool accuracy_only = false;
  int limit_pairs = 0;
  std::vector<char*> rest;
  for (int i = 0; i < argc; ++i) {
    const std::string_view arg = argv[i];
    std::string value;
    if (i > 0 && take_flag(arg, "--accuracy_out", value)) {
      accuracy_out = value;
    } else if (i > 0 && take_flag(arg, "--accuracy_samples", value)) {
      samples = std::stoul(value);
    } else if (i > 0 && take_flag(arg, "--reference_resolution", value)) {
      reference_resolution = static_cast<int>(std::stod(value));
    } else if (i > 0 && take_flag(arg, "--accuracy_only", value)) {
      accuracy_only = true;
    } else if (i > 0 && take_flag(arg, "--limit_pairs", value)) {
      limit_pairs = std::stoi(value);
    } else {
      rest.push_back(argv[i]);
    }
  }
  int rest_argc = static_cast<int>(rest.size());
  try {
    benchmark::Initialize(&rest_argc, rest.data());
    if (benchmark::ReportUnrecognizedArguments(rest_argc, rest.data())) return 2;
    fl::fuzzylite::setLogging(false);
    bench::cases();  // load everything before any timing

    if (!accuracy_out.empty()) {
      nlohmann::json doc;
      doc["build"] = {{"compiler", FUZZYNAV_BENCH_COMPILER},
                      {"build_type", FUZZYNAV_BENCH_BUILD_TYPE},
                      {"flags", FUZZYNAV_BENCH_FLAGS},
                      {"fuzzylite", fl::fuzzylite::version()}};
      doc["engines"] = bench::accuracy_report(samples, reference_resolution);
      std::ofstream(accuracy_out) << doc.dump(2) << '\n';
    }
    if (limit_pairs > 0) {
      bench::register_limit_benchmarks(limit_pairs);
      benchmark::RunSpecifiedBenchmarks();
    } else if (!accuracy_only) {
      bench::register_inference_benchmarks();
      bench::register_uav_benchmarks();
      benchmark::RunSpecifiedBenchmarks();
    }
    benchmark::Shutdown();
  } catch (const std::exception& e) {
    std::cerr << "fuzzynav_bench: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
