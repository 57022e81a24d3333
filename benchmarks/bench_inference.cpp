// Inference benchmarks: fuzzynav (exact and at fuzzylite's resolution) and
// fuzzylite 6 on the same engines and the same inputs; batch throughput;
// accuracy and allocation counts.
#include <algorithm>
#include <cmath>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "alloc_counter.hpp"
#include "bench.hpp"
#include "cases.hpp"
#include "reference.hpp"

namespace bench {
namespace {

constexpr std::size_t k_mask = k_samples - 1;
static_assert((k_samples & k_mask) == 0, "k_samples must be a power of two");
/// Rows per batch call: the samples tiled, enough that a call lasts milliseconds
/// (the fastest engines take 40 ns a row: 65536 rows are 2.6 ms) so that starting
/// the second thread is a small share, few enough that a large engine's call stays short.
Eigen::Index batch_rows(const Case& c) {
  const auto base = static_cast<Eigen::Index>(k_samples);
  return c.rules < 100 ? 64 * base : 2 * base;
}

std::span<const double> row(const Case& c, std::size_t r) {
  const std::size_t k = c.exact.inputs.size();
  return {c.inputs_rowmajor.data() + r * k, k};
}

void bm_fuzzynav(benchmark::State& state, const Case* c, const fuzzy::Engine* engine) {
  std::vector<double> out(engine->output_count());
  std::size_t r = 0;
  for (auto _ : state) {
    engine->evaluate(row(*c, r), out);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
    r = (r + 1) & k_mask;
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}

void bm_fuzzylite(benchmark::State& state, const Case* c) {
  std::vector<double> out(c->exact.outputs.size());
  std::size_t r = 0;
  for (auto _ : state) {
    c->fuzzylite->evaluate(row(*c, r), out);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
    r = (r + 1) & k_mask;
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}

void bm_batch(benchmark::State& state, const Case* c, unsigned threads) {
  const Eigen::Index k = c->inputs.cols();
  const Eigen::Index rows = batch_rows(*c);
  Eigen::MatrixXd in(rows, k);
  for (Eigen::Index r = 0; r < rows; ++r) {
    in.row(r) = c->inputs.row(r % c->inputs.rows());
  }
  Eigen::MatrixXd out(rows, static_cast<Eigen::Index>(c->exact_engine->output_count()));
  const auto before = allocations();
  for (auto _ : state) {
    c->exact_engine->evaluate_batch(in, out, threads);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  const auto allocated = allocations() - before;
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * rows);
  state.counters["rows"] = static_cast<double>(rows);
  // Thread start-up (std::thread) per call, and each new thread's scratch buffer.
  state.counters["allocs_per_call"] =
      static_cast<double>(allocated) / static_cast<double>(state.iterations());
}

/// Max |a - b| over the outputs where both are numbers; `nan_mismatches`
/// counts outputs where exactly one is NaN.
struct ErrorStat {
  double max_abs = 0.0;
  std::size_t nan_mismatches = 0;
  void add(double a, double b) {
    if (std::isnan(a) || std::isnan(b)) {
      if (std::isnan(a) != std::isnan(b)) ++nan_mismatches;
      return;
    }
    max_abs = std::max(max_abs, std::abs(a - b));
  }
  nlohmann::json to_json() const {
    return {{"max_abs", max_abs}, {"nan_mismatches", nan_mismatches}};
  }
};

template <class Eval>
double allocations_per_eval(const Case& c, Eval&& eval) {
  std::vector<double> out(c.exact.outputs.size());
  for (std::size_t r = 0; r < 16; ++r) eval(row(c, r), std::span<double>(out));  // warm-up
  const auto before = allocations();
  for (std::size_t r = 0; r < k_samples; ++r) eval(row(c, r), std::span<double>(out));
  return static_cast<double>(allocations() - before) / static_cast<double>(k_samples);
}

}  // namespace

void register_inference_benchmarks() {
  for (const Case& c : cases()) {
    const std::string base = c.name + "/";
    benchmark::RegisterBenchmark((base + "fuzzynav_exact").c_str(), bm_fuzzynav, &c,
                                 c.exact_engine.get());
    benchmark::RegisterBenchmark((base + "fuzzynav_flres").c_str(), bm_fuzzynav, &c,
                                 c.fl_engine.get());
    benchmark::RegisterBenchmark((base + "fuzzylite").c_str(), bm_fuzzylite, &c);
    for (unsigned threads : {1u, 2u}) {
      benchmark::RegisterBenchmark((base + "batch_threads:" + std::to_string(threads)).c_str(),
                                   bm_batch, &c, threads)
          ->UseRealTime()
          ->Unit(benchmark::kMicrosecond);
    }
  }
}

nlohmann::json accuracy_report(std::size_t samples, int reference_resolution) {
  samples = std::min(samples, k_samples);
  nlohmann::json report = nlohmann::json::array();
  for (const Case& c : cases()) {
    const std::size_t m = c.exact.outputs.size();
    // The references: independent closed forms where reference_output has
    // one, else fuzzynav's midpoint sampling at reference_resolution.
    const auto rows = static_cast<Eigen::Index>(samples);
    Eigen::MatrixXd want_exact(rows, static_cast<Eigen::Index>(m));
    Eigen::MatrixXd want_fl(rows, static_cast<Eigen::Index>(m));
    std::vector<bool> sampled(m, false);
    for (std::size_t r = 0; r < samples; ++r) {
      const auto e_exact = c.exact_engine->explain(row(c, r), 2);
      const auto e_fl = c.fl_engine->explain(row(c, r), 2);
      for (std::size_t o = 0; o < m; ++o) {
        const auto a = reference_output(*c.exact_engine, e_exact, o);
        const auto b = reference_output(*c.fl_engine, e_fl, o);
        if (!a || !b) sampled[o] = true;
        want_exact(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(o)) = a ? *a : 0.0;
        want_fl(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(o)) = b ? *b : 0.0;
      }
    }
    if (std::find(sampled.begin(), sampled.end(), true) != sampled.end()) {
      const fuzzy::Engine ref_exact(with_resolution(c.exact, reference_resolution));
      const fuzzy::Engine ref_fl(with_resolution(c.fl, reference_resolution));
      const Eigen::MatrixXd in = c.inputs.topRows(rows);
      // Slow (reference_resolution samples per output): use every core.
      const Eigen::MatrixXd se = ref_exact.evaluate_batch(in, 0);
      const Eigen::MatrixXd sf = ref_fl.evaluate_batch(in, 0);
      for (std::size_t o = 0; o < m; ++o) {
        if (!sampled[o]) continue;
        want_exact.col(static_cast<Eigen::Index>(o)) = se.col(static_cast<Eigen::Index>(o));
        want_fl.col(static_cast<Eigen::Index>(o)) = sf.col(static_cast<Eigen::Index>(o));
      }
    }

    ErrorStat err_exact, err_flres, err_fuzzylite, flres_vs_fuzzylite, exact_vs_fuzzylite;
    std::vector<double> y_exact(m), y_flres(m), y_fl(m);
    for (std::size_t r = 0; r < samples; ++r) {
      c.exact_engine->evaluate(row(c, r), y_exact);
      c.fl_engine->evaluate(row(c, r), y_flres);
      c.fuzzylite->evaluate(row(c, r), y_fl);
      for (std::size_t o = 0; o < m; ++o) {
        const auto ri = static_cast<Eigen::Index>(r);
        const auto oi = static_cast<Eigen::Index>(o);
        err_exact.add(y_exact[o], want_exact(ri, oi));
        err_flres.add(y_flres[o], want_fl(ri, oi));
        err_fuzzylite.add(y_fl[o], want_fl(ri, oi));
        flres_vs_fuzzylite.add(y_flres[o], y_fl[o]);
        exact_vs_fuzzylite.add(y_exact[o], y_fl[o]);
      }
    }

    nlohmann::json outputs = nlohmann::json::array();
    for (std::size_t o = 0; o < m; ++o) {
      const auto& v = c.fl.outputs[o];
      outputs.push_back({{"name", v.name},
                         {"range", {v.min, v.max}},
                         {"defuzzifier", std::string(fuzzy::to_string(v.defuzzifier))},
                         {"fuzzylite_resolution", v.resolution ? *v.resolution : 0},
                         {"reference", sampled[o] ? "sampled" : "closed form"}});
    }
    report.push_back({
        {"name", c.name},
        {"kind", c.kind},
        {"source", c.source},
        {"inputs", c.exact.inputs.size()},
        {"rules", c.rules},
        {"outputs", outputs},
        {"samples", samples},
        {"reference_resolution", reference_resolution},
        {"error_fuzzynav_exact", err_exact.to_json()},
        {"error_fuzzynav_flres", err_flres.to_json()},
        {"error_fuzzylite", err_fuzzylite.to_json()},
        {"diff_flres_vs_fuzzylite", flres_vs_fuzzylite.to_json()},
        {"diff_exact_vs_fuzzylite", exact_vs_fuzzylite.to_json()},
        {"allocations_per_eval",
         {{"fuzzynav_exact",
           allocations_per_eval(c, [&](std::span<const double> x,
                                       std::span<double> y) { c.exact_engine->evaluate(x, y); })},
          {"fuzzynav_flres",
           allocations_per_eval(c, [&](std::span<const double> x,
                                       std::span<double> y) { c.fl_engine->evaluate(x, y); })},
          {"fuzzylite",
           allocations_per_eval(c, [&](std::span<const double> x,
                                       std::span<double> y) { c.fuzzylite->evaluate(x, y); })}}},
    });
  }
  return report;
}

}  // namespace bench
