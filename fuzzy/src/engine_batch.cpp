// Engine::evaluate_batch: the rows of a matrix through detail::run, shared out among
// threads in blocks from a counter (docs/engine.md).

#include <fuzzy/engine.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstddef>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

#include <fuzzy/error.hpp>

#include "engine_impl.hpp"

namespace fuzzy {
namespace {

/// One thread's buffers for evaluate_batch: the scratch (on its stack when it
/// fits, as evaluate() does) and a row of inputs and outputs. Not movable: the
/// scratch points into it.
struct BatchRows {
  explicit BatchRows(const Engine::Impl& im)
      : ni(im.inputs.size()),
        no(im.outputs.size()),
        in_big(ni > k_row ? ni : 0),
        out_big(no > k_row ? no : 0),
        in(ni > k_row ? in_big.data() : in_small),
        out(no > k_row ? out_big.data() : out_small),
        scratch(im.carve(im.scratch_bytes <= detail::k_stack_scratch
                             ? stack
                             : detail::thread_scratch(im.scratch_bytes))) {}
  BatchRows(const BatchRows&) = delete;
  BatchRows& operator=(const BatchRows&) = delete;

  static constexpr std::size_t k_row = 64;
  std::size_t ni, no;
  std::vector<double> in_big, out_big;
  double in_small[k_row], out_small[k_row];
  double* in;
  double* out;
  alignas(64) std::byte stack[detail::k_stack_scratch];
  detail::Scratch scratch;
};

}  // namespace

void Engine::evaluate_batch(const Eigen::Ref<const Eigen::MatrixXd>& inputs,
                            Eigen::Ref<Eigen::MatrixXd> outputs, unsigned threads) const {
  const auto n = static_cast<std::size_t>(inputs.rows());
  if (static_cast<std::size_t>(inputs.cols()) != input_count()) {
    throw Error("evaluate_batch: inputs have " + std::to_string(inputs.cols()) +
                " columns, the engine has " + std::to_string(input_count()) + " inputs");
  }
  if (static_cast<std::size_t>(outputs.rows()) != n ||
      static_cast<std::size_t>(outputs.cols()) != output_count()) {
    throw Error("evaluate_batch: outputs must be " + std::to_string(n) + " x " +
                std::to_string(output_count()) + ", got " + std::to_string(outputs.rows()) + " x " +
                std::to_string(outputs.cols()));
  }
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  if (n == 0) return;
  const Impl& im = *impl_;

  // Rows are handed out in blocks from a shared counter: a thread that is
  // preempted holds up at most one block, not a fixed share of the call.
  std::atomic<std::size_t> next{0};
  const std::size_t block = std::clamp<std::size_t>(n / (8 * std::size_t{threads}), 16, 1024);
  auto rows = [&](BatchRows& w, std::size_t lo, std::size_t hi) {
    for (std::size_t r = lo; r < hi; ++r) {
      const auto row = static_cast<Eigen::Index>(r);
      for (std::size_t c = 0; c < w.ni; ++c) w.in[c] = inputs(row, static_cast<Eigen::Index>(c));
      detail::run(im, w.in, w.out, w.scratch);
      for (std::size_t c = 0; c < w.no; ++c) outputs(row, static_cast<Eigen::Index>(c)) = w.out[c];
    }
  };
  auto drain = [&](BatchRows& w) {
    for (;;) {
      const std::size_t lo = next.fetch_add(block, std::memory_order_relaxed);
      if (lo >= n) return;
      rows(w, lo, std::min(n, lo + block));
    }
  };

  BatchRows mine(im);
  constexpr std::size_t k_max_threads = 256;
  std::size_t extra = std::min<std::size_t>({threads, n, k_max_threads}) - 1;
  if (extra != 0) {
    // Starting a thread costs tens of microseconds: the caller times a first
    // block itself and starts one helper per k_min_thread_work of the
    // estimated remaining work, so a short call stays on the calling thread.
    constexpr auto k_min_thread_work = std::chrono::microseconds(250);
    const std::size_t probe = std::min(n, block);
    next.store(probe, std::memory_order_relaxed);
    const auto t0 = std::chrono::steady_clock::now();
    rows(mine, 0, probe);
    const auto per_row = (std::chrono::steady_clock::now() - t0) / static_cast<double>(probe);
    const double helpers = per_row * static_cast<double>(n - probe) / k_min_thread_work;
    extra = std::min(extra, static_cast<std::size_t>(std::max(helpers, 0.0)));
  }
  std::vector<std::thread> pool;
  if (extra != 0) {
    pool.reserve(extra);
    try {
      for (std::size_t t = 0; t < extra; ++t) {
        pool.emplace_back([&] {
          BatchRows w(im);
          drain(w);
        });
      }
    } catch (const std::system_error&) {
      // The system refused a thread: the threads already started and this one share the rows.
    }
  }
  drain(mine);
  for (std::thread& th : pool) th.join();
}

Eigen::MatrixXd Engine::evaluate_batch(const Eigen::Ref<const Eigen::MatrixXd>& inputs,
                                       unsigned threads) const {
  Eigen::MatrixXd out(inputs.rows(), static_cast<Eigen::Index>(output_count()));
  evaluate_batch(inputs, out, threads);
  return out;
}

}  // namespace fuzzy
