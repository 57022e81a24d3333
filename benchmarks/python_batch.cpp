// The C++ side of the Python batch benchmark (benchmarks/python_vs_cpp.py): evaluates the
// same rows as the Python side, times the best of `repeats` evaluate_batch calls on one
// thread, and prints "seconds checksum" so that both sides can be checked to agree.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>

#include <Eigen/Core>

#include <fuzzy/engine.hpp>
#include <fuzzy/json.hpp>

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: fuzzynav_bench_python_batch RULEBASE ROWS REPEATS\n");
    return 2;
  }
  try {
    const fuzzy::Engine engine(fuzzy::load_json(argv[1]));
    const long rows = std::atol(argv[2]);
    const int repeats = std::atoi(argv[3]);
    // Row i: input j = min_j + (max_j - min_j) * frac(i * phi_j), the same on the Python side.
    Eigen::MatrixXd in(rows, static_cast<Eigen::Index>(engine.input_count()));
    for (Eigen::Index j = 0; j < in.cols(); ++j) {
      const auto& v = engine.spec().inputs[static_cast<std::size_t>(j)];
      const double step = 0.6180339887498949 / static_cast<double>(j + 1);
      for (Eigen::Index i = 0; i < rows; ++i) {
        const double f = static_cast<double>(i) * step;
        in(i, j) = v.min + (v.max - v.min) * (f - static_cast<double>(static_cast<long>(f)));
      }
    }
    Eigen::MatrixXd out(rows, static_cast<Eigen::Index>(engine.output_count()));
    double best = 1e300;
    for (int r = 0; r < repeats; ++r) {
      const auto t0 = std::chrono::steady_clock::now();
      engine.evaluate_batch(in, out, 1);
      const std::chrono::duration<double> dt = std::chrono::steady_clock::now() - t0;
      best = std::min(best, dt.count());
    }
    std::printf("%.9f %.17g\n", best, out.sum());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzzynav_bench_python_batch: %s\n", e.what());
    return 1;
  }
}
