// Sparse rule evaluation (issue #15, docs/engine.md "Sparse rule evaluation"): the
// sparse path of detail::run must give the dense path's results bit for bit — the
// outputs and every output's activations (degree, term, implication, in order) — on
// every rulebase in rules/, on fuzzylite's examples, and on random rulebases and
// inputs (breakpoints, out of range, +-0, +-inf, NaN), with lock_previous chained.
// Engine::evaluate (sparse) and explain() (dense) are compared with both.

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <fuzzy/engine.hpp>
#include <fuzzy/error.hpp>
#include <fuzzy/interop.hpp>
#include <fuzzy/json.hpp>

#include "common/seed.hpp"
#include "engine_impl.hpp"
#include "interop/examples.hpp"

namespace {

using fuzzy::detail::Path;

constexpr double k_nan = std::numeric_limits<double>::quiet_NaN();
constexpr double k_inf = std::numeric_limits<double>::infinity();

std::uint64_t bits(double x) { return std::bit_cast<std::uint64_t>(x); }

/// An engine compiled by hand (the internal form), evaluated on either path.
class Compiled {
 public:
  explicit Compiled(fuzzy::EngineSpec spec) : im_(std::make_unique<fuzzy::Engine::Impl>()) {
    im_->spec = std::move(spec);
    fuzzy::detail::compile(*im_);
    for (auto& b : buffer_) b.resize(im_->scratch_bytes + 64);
  }
  const fuzzy::Engine::Impl& impl() const { return *im_; }

  /// Runs `in` on both paths with the same `previous`; fails the test (naming `where`)
  /// unless outputs and activations are identical bit for bit. Returns the outputs.
  std::vector<double> compare(const std::vector<double>& in, const std::vector<double>* previous,
                              const std::string& where) {
    const fuzzy::Engine::Impl& im = *im_;
    std::vector<double> out[2];
    fuzzy::detail::Scratch s[2];
    for (int p = 0; p < 2; ++p) {
      out[p].assign(im.outputs.size(), 0.0);
      s[p] = im.carve(buffer_[p].data());
      fuzzy::detail::run(im, in.data(), out[p].data(), s[p], previous ? previous->data() : nullptr,
                         p == 0 ? Path::dense : Path::sparse);
    }
    for (std::size_t o = 0; o < im.outputs.size(); ++o) {
      EXPECT_EQ(bits(out[0][o]), bits(out[1][o]))
          << where << ": output " << o << " dense " << out[0][o] << " sparse " << out[1][o];
      const auto& co = im.outputs[o];
      EXPECT_EQ(s[0].counts[o], s[1].counts[o]) << where << ": activations of output " << o;
      if (s[0].counts[o] != s[1].counts[o]) continue;
      for (std::uint32_t k = 0; k < s[0].counts[o]; ++k) {
        const auto& a = s[0].activated[co.act_offset + k];
        const auto& b = s[1].activated[co.act_offset + k];
        EXPECT_EQ(bits(a.degree), bits(b.degree)) << where << ": output " << o << " act " << k;
        EXPECT_EQ(a.term, b.term) << where << ": output " << o << " act " << k;
        EXPECT_EQ(a.implication, b.implication) << where << ": output " << o << " act " << k;
      }
    }
    return out[0];
  }

 private:
  std::unique_ptr<fuzzy::Engine::Impl> im_;
  std::vector<std::byte> buffer_[2];
};

/// Inputs that probe an engine: each input at every term parameter (breakpoints), its
/// range ends, +-0, just outside, far outside, +-inf and NaN, the others random; and
/// random points.
std::vector<std::vector<double>> probe_inputs(const fuzzy::EngineSpec& spec, std::mt19937_64& rng,
                                              std::size_t random_points) {
  const std::size_t n = spec.inputs.size();
  auto random_row = [&] {
    std::vector<double> x(n);
    for (std::size_t i = 0; i < n; ++i) {
      const auto& in = spec.inputs[i];
      const double lo = in.min, hi = in.max, w = hi - lo;
      std::uniform_real_distribution<double> u(lo - 0.1 * w, hi + 0.1 * w);
      x[i] = u(rng);
    }
    return x;
  };
  std::vector<std::vector<double>> rows;
  for (std::size_t i = 0; i < n; ++i) {
    const auto& in = spec.inputs[i];
    std::vector<double> special = {in.min, in.max, 0.0,    -0.0,  in.min - 1.0, in.max + 1.0,
                                   -1e300, 1e300,  -k_inf, k_inf, k_nan};
    for (const auto& t : in.terms) {
      for (double p : t.params) special.push_back(p);
    }
    for (double v : special) {
      auto x = random_row();
      x[i] = v;
      rows.push_back(x);
      // Every input at a breakpoint at once, too.
      if (n > 1) {
        for (std::size_t j = 0; j < n; ++j) {
          const auto& tj = spec.inputs[j].terms;
          if (j == i || tj.empty()) continue;
          std::uniform_int_distribution<std::size_t> pick(0, tj.size() - 1);
          const auto& params = tj[pick(rng)].params;
          if (!params.empty()) {
            std::uniform_int_distribution<std::size_t> pp(0, params.size() - 1);
            x[j] = params[pp(rng)];
          }
        }
        rows.push_back(x);
      }
    }
  }
  for (std::size_t k = 0; k < random_points; ++k) rows.push_back(random_row());
  return rows;
}

std::string describe(const std::vector<double>& x) {
  std::ostringstream os;
  os.precision(17);
  os << "inputs [";
  for (std::size_t i = 0; i < x.size(); ++i) os << (i ? ", " : "") << x[i];
  os << "]";
  return os.str();
}

/// Both paths on every probe, chaining lock_previous; Engine::evaluate and explain()
/// agree with them too.
void check_engine(const fuzzy::EngineSpec& spec, const std::string& name, std::mt19937_64& rng,
                  std::size_t random_points) {
  Compiled c(spec);
  const fuzzy::Engine engine(spec);
  std::vector<double> previous(spec.outputs.size(), k_nan);
  std::vector<double> got(spec.outputs.size()), got_prev(spec.outputs.size());
  for (const auto& x : probe_inputs(spec, rng, random_points)) {
    const std::string where = name + ", " + describe(x);
    const std::vector<double> dense = c.compare(x, &previous, where);
    engine.evaluate(x, previous, got_prev);
    for (std::size_t o = 0; o < dense.size(); ++o) {
      EXPECT_EQ(bits(dense[o]), bits(got_prev[o])) << where << ": Engine::evaluate(previous)";
    }
    const std::vector<double> fresh = c.compare(x, nullptr, where + " (no previous)");
    engine.evaluate(x, got);
    const fuzzy::Explanation ex = engine.explain(x, 0);
    for (std::size_t o = 0; o < fresh.size(); ++o) {
      EXPECT_EQ(bits(fresh[o]), bits(got[o])) << where << ": Engine::evaluate";
      EXPECT_EQ(bits(fresh[o]), bits(ex.outputs[o])) << where << ": explain";
    }
    if (::testing::Test::HasFailure()) return;  // one located failure is enough
    previous = dense;
  }
}

TEST(Sparse, RulebasesInRulesDirAreBitIdentical) {
  std::mt19937_64 rng(fuzzynav_test::seed(15));
  std::size_t n = 0;
  for (const auto& entry : std::filesystem::directory_iterator(FUZZYNAV_RULES_DIR)) {
    const auto& path = entry.path();
    if (path.extension() != ".json" || path.filename() == "rulebase.schema.json") continue;
    check_engine(fuzzy::load_json(path), path.filename().string(), rng, 2000);
    ++n;
  }
  EXPECT_GE(n, 7u);
}

TEST(Sparse, FuzzyliteExamplesAreBitIdentical) {
  const auto dir = fuzzynav_test::examples_dir();
  ASSERT_FALSE(dir.empty()) << "fuzzylite's examples not found";
  std::mt19937_64 rng(fuzzynav_test::seed(16));
  std::size_t n = 0;
  for (const auto& path : fuzzynav_test::files_with(dir, ".fll")) {
    fuzzy::EngineSpec spec;
    try {
      spec = fuzzy::load(path);
    } catch (const fuzzy::Error&) {
      continue;  // the interop tests say which examples are read and why
    }
    check_engine(spec, path.filename().string(), rng, 300);
    // ... and the same engine with fuzzynav's exact conventions.
    spec.compatibility = fuzzy::Compatibility::exact;
    try {
      const fuzzy::Engine probe(spec);
    } catch (const fuzzy::Error&) {
      continue;
    }
    check_engine(spec, path.filename().string() + " (exact)", rng, 300);
    ++n;
  }
  EXPECT_GE(n, 20u);
}

// The UAV tables are what the sparse path is for: one group of 48 rules (both tables
// read d then alpha), nothing left over, and at most 8 rules visited per evaluation.
TEST(Sparse, UavTablesAreOneGroup) {
  for (const char* file : {"uav_avoidance.json", "uav_avoidance_mamdani.json"}) {
    Compiled c(fuzzy::load_json(std::filesystem::path(FUZZYNAV_RULES_DIR) / file));
    const auto& im = c.impl();
    ASSERT_EQ(im.blocks.size(), 1u) << file;
    EXPECT_EQ(im.blocks[0].group_end - im.blocks[0].group_begin, 1u) << file;
    EXPECT_EQ(im.blocks[0].other_end - im.blocks[0].other_begin, 0u) << file;
    EXPECT_EQ(im.sparse_rules.size(), 48u) << file;
    // d = 75 (Alert, Medium), alpha = 0.3 (PH, PF): 2 x 2 cells, two rules each.
    std::vector<std::byte> buffer(im.scratch_bytes + 64);
    fuzzy::detail::Scratch s = im.carve(buffer.data());
    double out[2];
    const double in[2] = {75.0, 0.3};
    fuzzy::detail::run(im, in, out, s);
    EXPECT_EQ(s.nonzero_count[0], 2u);
    EXPECT_EQ(s.nonzero_count[1], 2u);
    if (im.spec.outputs[0].aggregation.has_value()) {
      // Mamdani: the 4 cells' activations of one term merge (maximum).
      EXPECT_GE(s.counts[0], 1u) << file;
      EXPECT_LE(s.counts[0], 4u) << file;
    } else {
      // Eq. 9: every one of the 4 cells of each table counts on its own.
      EXPECT_EQ(s.counts[0], 4u) << file;
      EXPECT_EQ(s.counts[1], 4u) << file;
    }
  }
}

// Random rulebases: Ruspini partitions (zeros everywhere) and arbitrary shapes, tables and
// written rules with hedges (not, somewhat, any, ...), disjunctions, weights, every t-norm
// for `and`, every activation method, both compatibility modes, integral and weighted
// outputs, lock_previous.
class RandomSpec {
 public:
  explicit RandomSpec(std::mt19937_64& rng) : rng_(rng) {}

  nlohmann::json make() {
    nlohmann::json j;
    j["name"] = "random";
    j["compatibility"] = coin(0.3) ? "fuzzylite" : "exact";
    const int n_in = uniform(1, 3);
    for (int i = 0; i < n_in; ++i) j["inputs"].push_back(input(i));
    const int n_out = uniform(1, 2);
    for (int o = 0; o < n_out; ++o) j["outputs"].push_back(output(o));
    const int n_blocks = uniform(1, 2);
    for (int b = 0; b < n_blocks; ++b) j["rule_blocks"].push_back(block(j, b));
    return j;
  }

 private:
  bool coin(double p) { return std::bernoulli_distribution(p)(rng_); }
  int uniform(int a, int b) { return std::uniform_int_distribution<int>(a, b)(rng_); }
  double real(double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng_); }
  template <class T>
  const T& pick(const std::vector<T>& v) {
    return v[static_cast<std::size_t>(uniform(0, static_cast<int>(v.size()) - 1))];
  }
  double height() { return coin(0.7) ? 1.0 : pick(std::vector<double>{0.5, 0.8, 0.25}); }

  nlohmann::json input(int i) {
    nlohmann::json in;
    in["name"] = "x" + std::to_string(i);
    in["range"] = {0.0, 10.0};
    in["lock_range"] = coin(0.5);
    const int n = uniform(2, 5);
    const bool ruspini = coin(0.6);
    for (int t = 0; t < n; ++t) {
      nlohmann::json term;
      term["name"] = "t" + std::to_string(t);
      term["height"] = height();
      if (ruspini) {
        const double step = 10.0 / (n - 1), c = t * step;
        term["shape"] = "triangle";
        term["params"] = {t == 0 ? c : c - step, c, t == n - 1 ? c : c + step};
      } else {
        random_shape(term, 0.0, 10.0);
      }
      in["terms"].push_back(term);
    }
    return in;
  }

  void random_shape(nlohmann::json& term, double lo, double hi) {
    std::vector<double> p(4);
    for (double& v : p) v = std::round(real(lo, hi) * 4.0) / 4.0;  // ties and equal params
    std::sort(p.begin(), p.end());
    const std::string shape = pick(std::vector<std::string>{
        "triangle", "trapezoid", "rectangle", "ramp", "gaussian", "bell", "discrete", "sigmoid",
        "s-shape", "z-shape", "spike", "cosine", "binary", "pi-shape", "concave"});
    term["shape"] = shape;
    if (shape == "triangle") {
      term["params"] = {p[0], p[1], p[2]};
    } else if (shape == "trapezoid" || shape == "pi-shape") {
      term["params"] = {p[0], p[1], p[2], p[3]};
    } else if (shape == "rectangle" || shape == "s-shape" || shape == "z-shape") {
      term["params"] = {p[0], p[3]};
    } else if (shape == "ramp") {
      term["params"] =
          coin(0.5) ? std::vector<double>{p[0], p[3]} : std::vector<double>{p[3], p[0]};
    } else if (shape == "gaussian" || shape == "spike") {
      term["params"] = {p[1], 0.5 + p[0] / 4};
    } else if (shape == "bell") {
      term["params"] = {p[1], 1.0 + p[0] / 4, 2.0};
    } else if (shape == "sigmoid") {
      term["params"] = {p[1], coin(0.5) ? 3.0 : -3.0};
    } else if (shape == "cosine") {
      term["params"] = {p[1], 1.0 + p[2] - p[1]};
    } else if (shape == "binary") {
      term["params"] = {p[1], coin(0.5) ? hi : lo};
    } else if (shape == "concave") {
      term["params"] = {p[1], p[2] + 0.5};
    } else {  // discrete
      term["params"] = {p[0], 0.0, p[1], 1.0, p[2], 0.5, p[3], 0.0};
    }
  }

  nlohmann::json output(int o) {
    nlohmann::json out;
    out["name"] = "y" + std::to_string(o);
    out["range"] = {0.0, 10.0};
    out["lock_range"] = coin(0.3);
    out["lock_previous"] = coin(0.3);
    out["default"] = coin(0.5) ? nlohmann::json(nullptr) : nlohmann::json(1.5);
    const int n = uniform(2, 4);
    const bool weighted = coin(0.4);
    if (weighted) {
      out["defuzzifier"] = coin(0.7) ? "weighted-average" : "weighted-sum";
      out["aggregation"] = coin(0.5) ? nlohmann::json(nullptr) : nlohmann::json("maximum");
    } else {
      out["defuzzifier"] =
          pick(std::vector<std::string>{"centroid", "centroid", "bisector", "mean-of-maximum",
                                        "smallest-of-maximum", "largest-of-maximum"});
      out["aggregation"] = pick(std::vector<std::string>{"maximum", "maximum", "algebraic-sum",
                                                         "bounded-sum", "unbounded-sum"});
      if (coin(0.2)) out["resolution"] = 40;
    }
    for (int t = 0; t < n; ++t) {
      nlohmann::json term;
      term["name"] = "c" + std::to_string(t);
      if (weighted) {
        term["shape"] = "constant";
        term["params"] = {real(0.0, 10.0)};
      } else {
        const double step = 10.0 / (n - 1), c = t * step;
        term["shape"] = coin(0.8) ? "triangle" : "trapezoid";
        term["params"] =
            term["shape"] == "triangle"
                ? std::vector<double>{std::max(0.0, c - step), c, std::min(10.0, c + step)}
                : std::vector<double>{std::max(0.0, c - step), c, std::min(10.0, c + 0.25 * step),
                                      std::min(10.0, c + step)};
        term["height"] = height();
      }
      out["terms"].push_back(term);
    }
    return out;
  }

  std::string proposition(const nlohmann::json& spec, bool plain) {
    const auto& in =
        spec["inputs"]
            [static_cast<std::size_t>(uniform(0, static_cast<int>(spec["inputs"].size()) - 1))];
    const auto& terms = in["terms"];
    std::string term =
        terms[static_cast<std::size_t>(uniform(0, static_cast<int>(terms.size()) - 1))]["name"];
    std::string hedge;
    if (!plain && coin(0.3)) {
      hedge = pick(std::vector<std::string>{"not ", "somewhat ", "very ", "extremely ", "seldom ",
                                            "not very "});
    }
    if (!plain && coin(0.05)) return in["name"].get<std::string>() + " is any";
    return in["name"].get<std::string>() + " is " + hedge + term;
  }

  std::string consequent(const nlohmann::json& spec) {
    const auto& out =
        spec["outputs"]
            [static_cast<std::size_t>(uniform(0, static_cast<int>(spec["outputs"].size()) - 1))];
    const auto& terms = out["terms"];
    std::string s =
        out["name"].get<std::string>() + " is " + (coin(0.1) ? "very " : "") +
        terms[static_cast<std::size_t>(uniform(0, static_cast<int>(terms.size()) - 1))]["name"]
            .get<std::string>();
    return s;
  }

  nlohmann::json block(const nlohmann::json& spec, int b) {
    nlohmann::json blk;
    blk["name"] = "b" + std::to_string(b);
    blk["and"] = pick(std::vector<std::string>{
        "minimum", "minimum", "algebraic-product", "bounded-difference", "drastic-product",
        "einstein-product", "hamacher-product", "nilpotent-minimum"});
    blk["or"] = pick(std::vector<std::string>{"maximum", "algebraic-sum", "bounded-sum",
                                              "unbounded-sum", "drastic-sum", "einstein-sum"});
    blk["implication"] = coin(0.7) ? "minimum" : "algebraic-product";
    const std::string method =
        pick(std::vector<std::string>{"general", "general", "general", "first", "last", "highest",
                                      "lowest", "proportional", "threshold"});
    if (method == "first" || method == "last") {
      blk["activation"] = {{"method", method}, {"count", uniform(1, 3)}, {"threshold", 0.1}};
    } else if (method == "highest" || method == "lowest") {
      blk["activation"] = {{"method", method}, {"count", uniform(1, 3)}};
    } else if (method == "threshold") {
      blk["activation"] = {
          {"method", method},
          {"comparison", pick(std::vector<std::string>{"<", "<=", ">=", ">", "!=", "=="})},
          {"threshold", pick(std::vector<double>{0.0, 0.25, 0.5})}};
    } else {
      blk["activation"] = method;
    }
    blk["rules"] = nlohmann::json::array();
    const auto& inputs = spec["inputs"];
    if (inputs.size() >= 2 && coin(0.7)) {
      // A table over two inputs (either order), every cell.
      const std::size_t r = coin(0.5) ? 0 : 1, c = 1 - r;
      nlohmann::json table;
      table["rows"] = inputs[r]["name"];
      table["columns"] = inputs[c]["name"];
      const auto& out = spec["outputs"][0];
      table["output"] = out["name"];
      for (const auto& t : inputs[c]["terms"]) table["column_terms"].push_back(t["name"]);
      for (const auto& t : inputs[r]["terms"]) {
        nlohmann::json row = nlohmann::json::array();
        for (std::size_t k = 0; k < inputs[c]["terms"].size(); ++k) {
          row.push_back(out["terms"][static_cast<std::size_t>(
              uniform(0, static_cast<int>(out["terms"].size()) - 1))]["name"]);
        }
        table["cells"][t["name"].get<std::string>()] = row;
      }
      table["weight"] = coin(0.8) ? 1.0 : 0.5;
      blk["tables"].push_back(table);
    }
    const int n_rules = uniform(1, 12);
    for (int k = 0; k < n_rules; ++k) {
      const bool plain = coin(0.6);
      std::string text = "if " + proposition(spec, plain);
      const int more = uniform(0, 2);
      for (int m = 0; m < more; ++m) {
        text += (plain || coin(0.7) ? " and " : " or ") + proposition(spec, plain);
      }
      text += " then " + consequent(spec);
      if (coin(0.2)) text += " and " + consequent(spec);
      if (coin(0.3)) text += " with " + std::string(coin(0.5) ? "0.5" : "0");
      blk["rules"].push_back(text);
    }
    return blk;
  }

  std::mt19937_64& rng_;
};

TEST(Sparse, RandomRulebasesAreBitIdentical) {
  std::mt19937_64 rng(fuzzynav_test::seed(17));
  RandomSpec gen(rng);
  std::size_t checked = 0, grouped = 0, by_support = 0;
  for (int k = 0; k < 400 && !::testing::Test::HasFailure(); ++k) {
    const nlohmann::json j = gen.make();
    fuzzy::EngineSpec spec;
    try {
      spec = fuzzy::from_json(j.dump());
      const fuzzy::Engine probe(spec);
    } catch (const fuzzy::Error& e) {
      ADD_FAILURE() << "the generator made an invalid rulebase: " << e.what() << "\n" << j.dump();
      continue;
    }
    const Compiled c(spec);
    if (!c.impl().sparse_groups.empty()) ++grouped;
    for (const auto& in : c.impl().inputs) by_support += in.by_support ? 1 : 0;
    check_engine(spec, "random rulebase " + std::to_string(k) + " " + j.dump(), rng, 60);
    ++checked;
  }
  EXPECT_EQ(checked, 400u);
  // The sparse path was taken, not only the dense fallback, and non-zero terms were
  // found from supports for some inputs.
  EXPECT_GE(grouped, 300u);
  EXPECT_GE(by_support, 40u);
  std::printf("%zu of %zu random rulebases grouped, %zu inputs by support\n", grouped, checked,
              by_support);
}

}  // namespace
