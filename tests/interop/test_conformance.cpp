// Conformance with fuzzylite 6: every example Debian's fuzzylite package ships
// with a dataset (.fld, written by fuzzylite's FldExporter) is imported from
// FLL, evaluated on the dataset's inputs, and must match its outputs within
// 1e-6. The FIS and FCL twins of those examples must evaluate like the FLL
// ones, and every FLL example must round-trip through FLL and JSON.
//
// The golden values are fuzzylite's own outputs (the .fld files), never
// fuzzynav's.

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <fuzzy/engine.hpp>
#include <fuzzy/error.hpp>
#include <fuzzy/interop.hpp>
#include <fuzzy/json.hpp>

#include "examples.hpp"

namespace {

namespace fs = std::filesystem;
using fuzzynav_test::Dataset;

constexpr double k_tolerance = 1e-6;

fs::path examples_or_fail() {
  const fs::path dir = fuzzynav_test::examples_dir();
  if (dir.empty()) {
    ADD_FAILURE() << "fuzzylite's examples are missing: neither /usr/share/doc/fuzzylite/examples "
                     "nor the package copy under "
                  << FUZZYNAV_EXAMPLES_FALLBACK
                  << " holds .fll files (install the Debian package 'fuzzylite', or let "
                     "interop.fetch_examples unpack it)";
  }
  return dir;
}

/// The worst mismatch of an engine on a dataset, or an empty string.
struct Comparison {
  std::size_t rows = 0;
  std::size_t mismatches = 0;
  std::string first;  ///< the first mismatch, described
  double worst = 0.0;
};

/// Evaluates `engine` on every row of `data` in order, carrying the previous
/// outputs (fuzzylite's lock-previous is state: FldExporter evaluates the rows
/// one after another on the same engine).
Comparison compare(const fuzzy::Engine& engine, const Dataset& data) {
  Comparison c;
  std::vector<std::size_t> in_col(engine.input_count()), out_col(engine.output_count());
  for (std::size_t i = 0; i < engine.input_count(); ++i) {
    const auto it = std::find(data.names.begin(), data.names.end(), engine.spec().inputs[i].name);
    if (it == data.names.end()) {
      c.first = "input " + engine.spec().inputs[i].name + " not in the dataset";
      c.mismatches = 1;
      return c;
    }
    in_col[i] = static_cast<std::size_t>(it - data.names.begin());
  }
  for (std::size_t o = 0; o < engine.output_count(); ++o) {
    const auto it = std::find(data.names.begin(), data.names.end(), engine.spec().outputs[o].name);
    if (it == data.names.end()) {
      c.first = "output " + engine.spec().outputs[o].name + " not in the dataset";
      c.mismatches = 1;
      return c;
    }
    out_col[o] = static_cast<std::size_t>(it - data.names.begin());
  }
  std::vector<double> in(engine.input_count());
  std::vector<double> out(engine.output_count(), std::numeric_limits<double>::quiet_NaN());
  for (std::size_t r = 0; r < data.rows.size(); ++r) {
    const std::vector<double>& row = data.rows[r];
    if (row.size() != data.names.size()) {
      c.first = "row " + std::to_string(r + 1) + " has the wrong number of columns";
      ++c.mismatches;
      continue;
    }
    for (std::size_t i = 0; i < in.size(); ++i) in[i] = row[in_col[i]];
    engine.evaluate(in, out, out);
    ++c.rows;
    for (std::size_t o = 0; o < out.size(); ++o) {
      const double want = row[out_col[o]];
      const double got = out[o];
      const bool ok = (std::isnan(want) && std::isnan(got)) ||
                      (!std::isnan(got) && std::abs(got - want) <= k_tolerance);
      if (ok) continue;
      const double err = std::isnan(got) || std::isnan(want) ? 1e300 : std::abs(got - want);
      c.worst = std::max(c.worst, err);
      if (c.mismatches++ == 0) {
        std::string inputs;
        for (double v : in) inputs += " " + std::to_string(v);
        char buf[200];
        std::snprintf(buf, sizeof buf, "row %zu, output %s: fuzzylite %.9g, fuzzynav %.9g", r + 1,
                      engine.spec().outputs[o].name.c_str(), want, got);
        c.first = std::string(buf) + " (inputs" + inputs + ")";
      }
    }
  }
  return c;
}

TEST(Conformance, EveryFllExampleWithADatasetMatchesFuzzylite) {
  const fs::path dir = examples_or_fail();
  if (dir.empty()) return;
  std::size_t engines = 0, passing = 0;
  for (const fs::path& fll : fuzzynav_test::files_with(dir, ".fll")) {
    fs::path fld = fll;
    fld.replace_extension(".fld");
    if (!fs::exists(fld)) continue;
    ++engines;
    const std::string name = fuzzynav_test::short_name(fll, dir);
    SCOPED_TRACE(name);
    try {
      const fuzzy::Engine engine(fuzzy::load(fll));
      const Dataset data = fuzzynav_test::read_fld(fld);
      const Comparison c = compare(engine, data);
      EXPECT_GT(c.rows, 0u);
      EXPECT_EQ(c.mismatches, 0u) << c.first << "; worst error " << c.worst;
      if (c.mismatches == 0 && c.rows > 0) {
        ++passing;
        std::printf("  pass  %-45s %zu rows\n", name.c_str(), c.rows);
      } else {
        std::printf("  FAIL  %-45s %zu mismatches of %zu rows: %s\n", name.c_str(), c.mismatches,
                    c.rows, c.first.c_str());
      }
    } catch (const fuzzy::Error& e) {
      ADD_FAILURE() << e.what();
      std::printf("  FAIL  %-45s %s\n", name.c_str(), e.what());
    }
  }
  std::printf("conformance: %zu of %zu fuzzylite engines with a dataset match within %g\n", passing,
              engines, k_tolerance);
  // Debian's fuzzylite 6 ships 18 of them.
  EXPECT_GE(engines, 18u);
  EXPECT_EQ(passing, engines);
}

#ifdef FUZZYNAV_FUZZYLITE_CLI
// The writer, checked by fuzzylite itself: fuzzylite's command-line tool reads
// the FLL fuzzynav writes for each example and evaluates it on the dataset's
// inputs; its outputs must be the dataset's.
TEST(Conformance, FuzzyliteReadsTheFllFuzzynavWrites) {
  const fs::path dir = examples_or_fail();
  if (dir.empty()) return;
  const fs::path work = fs::temp_directory_path() / ("fuzzynav_fl_" + std::to_string(::getpid()));
  fs::create_directories(work);
  std::size_t engines = 0, passing = 0;
  for (const fs::path& fll : fuzzynav_test::files_with(dir, ".fll")) {
    fs::path fld = fll;
    fld.replace_extension(".fld");
    if (!fs::exists(fld)) continue;
    ++engines;
    const std::string name = fuzzynav_test::short_name(fll, dir);
    SCOPED_TRACE(name);
    const fuzzy::EngineSpec spec = fuzzy::load(fll);
    fuzzy::save(spec, work / "engine.fll");
    const Dataset data = fuzzynav_test::read_fld(fld);
    {
      std::ofstream inputs(work / "inputs.fld");
      for (std::size_t i = 0; i < spec.inputs.size(); ++i) {
        inputs << (i ? " " : "") << spec.inputs[i].name;
      }
      inputs << "\n";
      for (const auto& row : data.rows) {
        for (std::size_t i = 0; i < spec.inputs.size(); ++i) {
          char buf[40];
          std::snprintf(buf, sizeof buf, "%.17g", row[i]);
          inputs << (i ? " " : "") << buf;
        }
        inputs << "\n";
      }
    }
    const std::string command = std::string(FUZZYNAV_FUZZYLITE_CLI) + " -i '" +
                                (work / "engine.fll").string() + "' -if fll -of fld -o '" +
                                (work / "out.fld").string() + "' -d '" +
                                (work / "inputs.fld").string() + "' -decimals 12 > /dev/null 2>&1";
    fs::remove(work / "out.fld");
    ASSERT_EQ(std::system(command.c_str()), 0) << command;
    const Dataset got = fuzzynav_test::read_fld(work / "out.fld");
    ASSERT_EQ(got.names, data.names);
    ASSERT_EQ(got.rows.size(), data.rows.size());
    std::size_t bad = 0;
    for (std::size_t r = 0; r < data.rows.size(); ++r) {
      for (std::size_t c = spec.inputs.size(); c < data.names.size(); ++c) {
        const double a = got.rows[r][c], b = data.rows[r][c];
        if ((std::isnan(a) && std::isnan(b)) || std::abs(a - b) <= k_tolerance) continue;
        if (bad++ == 0) {
          ADD_FAILURE() << "row " << r + 1 << ", " << data.names[c] << ": fuzzylite on fuzzynav's "
                        << "FLL " << a << ", dataset " << b;
        }
      }
    }
    passing += bad == 0 ? 1 : 0;
  }
  fs::remove_all(work);
  std::printf("fuzzylite reads fuzzynav's FLL: %zu of %zu engines reproduce their dataset\n",
              passing, engines);
  EXPECT_EQ(passing, engines);
}
#endif

#ifdef FUZZYNAV_FUZZYLITE_CLI
/// fuzzylite's own evaluation of `engine` (any format it reads) on the inputs
/// of `data`, or nothing when fuzzylite cannot import the file.
std::optional<Dataset> fuzzylite_evaluates(const fs::path& engine, const std::string& format,
                                           const Dataset& data, std::size_t inputs,
                                           const fs::path& work) {
  {
    std::ofstream in(work / "inputs.fld");
    for (std::size_t i = 0; i < inputs; ++i) in << (i ? " " : "") << data.names[i];
    in << "\n";
    for (const auto& row : data.rows) {
      for (std::size_t i = 0; i < inputs; ++i) {
        char buf[40];
        std::snprintf(buf, sizeof buf, "%.17g", row[i]);
        in << (i ? " " : "") << buf;
      }
      in << "\n";
    }
  }
  fs::remove(work / "out.fld");
  const std::string command = std::string(FUZZYNAV_FUZZYLITE_CLI) + " -i '" + engine.string() +
                              "' -if " + format + " -of fld -o '" + (work / "out.fld").string() +
                              "' -d '" + (work / "inputs.fld").string() +
                              "' -decimals 12 > /dev/null 2>&1";
  if (std::system(command.c_str()) != 0 || !fs::exists(work / "out.fld")) return std::nullopt;
  return fuzzynav_test::read_fld(work / "out.fld");
}

/// Rows of `a` and `b` agree within the tolerance (NaN with NaN).
bool same_outputs(const Dataset& a, const Dataset& b, std::size_t inputs) {
  if (a.rows.size() != b.rows.size()) return false;
  for (std::size_t r = 0; r < a.rows.size(); ++r) {
    if (a.rows[r].size() != b.rows[r].size()) return false;
    for (std::size_t c = inputs; c < a.rows[r].size(); ++c) {
      const double x = a.rows[r][c], y = b.rows[r][c];
      if (!((std::isnan(x) && std::isnan(y)) || std::abs(x - y) <= k_tolerance)) return false;
    }
  }
  return true;
}

// The FIS and FCL twins of the FLL examples (written by fuzzylite's own
// exporters). A twin is evaluated on its example's dataset inputs and must
// give what fuzzylite gives for the same twin file. Where the twin lost
// information (fuzzylite's evaluation of the twin differs from the dataset:
// FIS cannot hold outputs in antecedents, two defuzzifiers, lock-previous...)
// fuzzynav may instead reject the file with a located error: fuzzylite then
// silently ignores the rules it could not read.
void check_twins(const std::string& extension, const std::string& format) {
  const fs::path dir = examples_or_fail();
  if (dir.empty()) return;
  const fs::path work =
      fs::temp_directory_path() / ("fuzzynav_twin_" + format + std::to_string(::getpid()));
  fs::create_directories(work);
  std::size_t twins = 0, matching = 0, faithful = 0, rejected = 0;
  for (const fs::path& fll : fuzzynav_test::files_with(dir, ".fll")) {
    fs::path fld = fll, twin = fll;
    fld.replace_extension(".fld");
    twin.replace_extension(extension);
    if (!fs::exists(fld) || !fs::exists(twin)) continue;
    ++twins;
    const std::string name = fuzzynav_test::short_name(twin, dir);
    SCOPED_TRACE(name);
    const Dataset data = fuzzynav_test::read_fld(fld);
    const std::size_t inputs = fuzzy::load(fll).inputs.size();
    const std::optional<Dataset> reference = fuzzylite_evaluates(twin, format, data, inputs, work);
    const bool lossy = !reference || !same_outputs(*reference, data, inputs);
    faithful += lossy ? 0 : 1;
    try {
      const fuzzy::Engine engine(fuzzy::load(twin));
      if (!reference) {
        ADD_FAILURE() << "fuzzylite cannot read this twin, fuzzynav can";
        continue;
      }
      Dataset mine = *reference;
      std::vector<double> in(engine.input_count());
      std::vector<double> out(engine.output_count(), std::numeric_limits<double>::quiet_NaN());
      for (auto& row : mine.rows) {
        for (std::size_t i = 0; i < in.size(); ++i) in[i] = row[i];
        engine.evaluate(in, out, out);
        for (std::size_t o = 0; o < out.size(); ++o) row[in.size() + o] = out[o];
      }
      const bool ok = same_outputs(mine, *reference, inputs);
      EXPECT_TRUE(ok) << "fuzzynav's evaluation of the twin differs from fuzzylite's";
      matching += ok ? 1 : 0;
      std::printf("  %s  %-45s %s\n", ok ? "pass" : "FAIL", name.c_str(),
                  lossy ? "(a lossy twin: fuzzylite's result differs from the dataset)" : "");
    } catch (const fuzzy::Error& e) {
      EXPECT_TRUE(lossy) << "a faithful twin rejected: " << e.what();
      rejected += lossy ? 1 : 0;
      std::printf("  %s  %-45s rejected: %s\n", lossy ? "pass" : "FAIL", name.c_str(), e.what());
    }
  }
  fs::remove_all(work);
  std::printf(
      "%s twins: %zu of %zu evaluate as fuzzylite evaluates them, %zu lossy twins "
      "rejected with a located error; %zu twins are faithful to their dataset\n",
      format.c_str(), matching, twins, rejected, faithful);
  EXPECT_GE(twins, 18u);
  EXPECT_EQ(matching + rejected, twins);
}

// What fuzzynav writes means to fuzzylite what it means to fuzzynav: every
// example is written as FIS and FCL (when the format can hold it), read back
// by fuzzylite's tool and by fuzzynav, and both evaluate it on the dataset's
// inputs to the same outputs.
TEST(Conformance, FuzzyliteReadsTheFisAndFclFuzzynavWrites) {
  const fs::path dir = examples_or_fail();
  if (dir.empty()) return;
  const fs::path work = fs::temp_directory_path() / ("fuzzynav_wr_" + std::to_string(::getpid()));
  fs::create_directories(work);
  for (const auto format : {fuzzy::Format::fis, fuzzy::Format::fcl}) {
    const std::string name_of_format(fuzzy::to_string(format));
    std::size_t written = 0, agreeing = 0, refused = 0;
    for (const fs::path& fll : fuzzynav_test::files_with(dir, ".fll")) {
      fs::path fld = fll;
      fld.replace_extension(".fld");
      if (!fs::exists(fld)) continue;
      SCOPED_TRACE(fuzzynav_test::short_name(fll, dir) + " as " + name_of_format);
      const fuzzy::EngineSpec spec = fuzzy::load(fll);
      const fs::path file = work / ("engine." + name_of_format);
      try {
        fuzzy::save(spec, file);
      } catch (const fuzzy::Error& e) {
        ++refused;  // the format cannot hold the engine: a located refusal
        continue;
      }
      ++written;
      const Dataset data = fuzzynav_test::read_fld(fld);
      const std::optional<Dataset> theirs =
          fuzzylite_evaluates(file, name_of_format, data, spec.inputs.size(), work);
      ASSERT_TRUE(theirs.has_value()) << "fuzzylite cannot read fuzzynav's file";
      const fuzzy::Engine engine(fuzzy::load(file));
      Dataset mine = *theirs;
      std::vector<double> in(engine.input_count());
      std::vector<double> out(engine.output_count(), std::numeric_limits<double>::quiet_NaN());
      for (auto& row : mine.rows) {
        for (std::size_t i = 0; i < in.size(); ++i) in[i] = row[i];
        engine.evaluate(in, out, out);
        for (std::size_t o = 0; o < out.size(); ++o) row[in.size() + o] = out[o];
      }
      const bool ok = same_outputs(mine, *theirs, spec.inputs.size());
      EXPECT_TRUE(ok);
      agreeing += ok ? 1 : 0;
    }
    std::printf(
        "%s written by fuzzynav: %zu engines, fuzzylite agrees on %zu; %zu refused "
        "(the format cannot hold them)\n",
        name_of_format.c_str(), written, agreeing, refused);
    EXPECT_EQ(agreeing, written);
    EXPECT_GE(written, 10u);
  }
  fs::remove_all(work);
}

TEST(Conformance, FisTwinsEvaluateAsFuzzyliteEvaluatesThem) { check_twins(".fis", "fis"); }
TEST(Conformance, FclTwinsEvaluateAsFuzzyliteEvaluatesThem) { check_twins(".fcl", "fcl"); }
#endif

// Every foreign example fuzzynav reads comes back unchanged through its own
// format and through JSON.
void check_round_trips(const std::string& extension, fuzzy::Format format, std::size_t at_least) {
  const fs::path dir = examples_or_fail();
  if (dir.empty()) return;
  std::size_t count = 0, rejected = 0;
  for (const fs::path& file : fuzzynav_test::files_with(dir, extension)) {
    SCOPED_TRACE(fuzzynav_test::short_name(file, dir));
    fuzzy::EngineSpec spec;
    try {
      spec = fuzzy::load(file);
    } catch (const fuzzy::Error& e) {
      ++rejected;  // the lossy twins (see the twin tests)
      continue;
    }
    try {
      EXPECT_EQ(fuzzy::parse(fuzzy::write(spec, format), format), spec);
      EXPECT_EQ(fuzzy::parse(fuzzy::write(fuzzy::from_json(fuzzy::to_json(spec)), format), format),
                spec);
      ++count;
    } catch (const fuzzy::Error& e) {
      ADD_FAILURE() << e.what();
    }
  }
  std::printf("round trip: %zu %s examples (%zu rejected on import)\n", count,
              std::string(fuzzy::to_string(format)).c_str(), rejected);
  EXPECT_GE(count, at_least);
}

TEST(Conformance, EveryFisExampleRoundTrips) { check_round_trips(".fis", fuzzy::Format::fis, 20); }
TEST(Conformance, EveryFclExampleRoundTrips) { check_round_trips(".fcl", fuzzy::Format::fcl, 18); }

TEST(Conformance, EveryFllExampleRoundTrips) {
  const fs::path dir = examples_or_fail();
  if (dir.empty()) return;
  std::size_t count = 0;
  for (const fs::path& fll : fuzzynav_test::files_with(dir, ".fll")) {
    SCOPED_TRACE(fuzzynav_test::short_name(fll, dir));
    try {
      const fuzzy::EngineSpec spec = fuzzy::load(fll);
      // FLL -> spec -> FLL -> spec.
      EXPECT_EQ(fuzzy::from_fll(fuzzy::to_fll(spec)), spec);
      // FLL -> JSON -> FLL -> spec.
      EXPECT_EQ(fuzzy::from_fll(fuzzy::to_fll(fuzzy::from_json(fuzzy::to_json(spec)))), spec);
      ++count;
    } catch (const fuzzy::Error& e) {
      ADD_FAILURE() << e.what();
    }
  }
  std::printf("round trip: %zu FLL examples\n", count);
  EXPECT_GE(count, 31u);
}

}  // namespace
