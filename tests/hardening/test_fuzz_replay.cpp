// Replays every seed (fuzz/corpus/<harness>/) and every input a fuzzer found
// (tests/hardening/regressions/<harness>/) through the harness bodies of
// fuzz/targets.cpp: the same properties libFuzzer checks, here built by the
// project's compiler and, in the asan run, under ASan + UBSan.

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <fuzzy/interop.hpp>
#include <fuzzy/json.hpp>
#include <fuzzy/rule.hpp>
#include <fuzzy/term.hpp>
#include <uav/scenario.hpp>

#include "targets.hpp"

namespace {

namespace fs = std::filesystem;

struct Input {
  std::string harness;
  fs::path path;
  bool regression = false;
};

std::vector<fs::path> files_in(const fs::path& dir) {
  std::vector<fs::path> out;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return out;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.is_regular_file() && entry.path().filename().string().front() != '.') {
      out.push_back(entry.path());
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<Input> inputs(bool regressions) {
  std::vector<Input> out;
  const fs::path root = regressions ? FUZZYNAV_FUZZ_REGRESSIONS : FUZZYNAV_FUZZ_SEEDS;
  for (const fuzz::Harness& h : fuzz::harnesses()) {
    for (const fs::path& p : files_in(root / std::string(h.name))) {
      out.push_back({std::string(h.name), p, regressions});
    }
  }
  return out;
}

std::string read_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

class Replay : public ::testing::TestWithParam<Input> {};

TEST_P(Replay, KeepsEveryProperty) {
  const Input& input = GetParam();
  const auto& all = fuzz::harnesses();
  const auto it = std::find_if(all.begin(), all.end(),
                               [&](const fuzz::Harness& h) { return h.name == input.harness; });
  ASSERT_NE(it, all.end());
  const std::string bytes = read_bytes(input.path);
  ASSERT_FALSE(bytes.empty() && fs::file_size(input.path) != 0) << input.path;
  fuzz::set_throw_on_violation(true);
  try {
    it->run(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
  } catch (const fuzz::Violation& v) {
    ADD_FAILURE() << input.path.string() << ":\n" << v.message;
  }
  fuzz::set_throw_on_violation(false);
}

std::string test_name(const ::testing::TestParamInfo<Input>& info) {
  std::string name = info.param.harness + "_" + info.param.path.filename().string();
  for (char& c : name) {
    if (!((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9'))) c = '_';
  }
  return name + "_" + std::to_string(info.index);
}

INSTANTIATE_TEST_SUITE_P(Seeds, Replay, ::testing::ValuesIn(inputs(false)), test_name);
INSTANTIATE_TEST_SUITE_P(Regressions, Replay, ::testing::ValuesIn(inputs(true)), test_name);

// Every harness has seeds, and they load: a seed that fails to parse would
// only exercise the error path.
TEST(Seeds, EveryHarnessHasSomeThatLoad) {
  const fs::path root = FUZZYNAV_FUZZ_SEEDS;
  const std::vector<std::string> names = {"a", "b"};
  for (const fuzz::Harness& h : fuzz::harnesses()) {
    const std::vector<fs::path> seeds = files_in(root / std::string(h.name));
    EXPECT_GE(seeds.size(), 3U) << h.name;
    for (const fs::path& p : seeds) {
      const std::string text = read_bytes(p);
      const std::string name(h.name);
      try {
        if (name == "json_rulebase") {
          (void)fuzzy::from_json(text);
        } else if (name == "rule_parser") {
          (void)fuzzy::parse_rule(text);
        } else if (name == "function") {
          EXPECT_EQ(fuzzy::check_expression(text, names), std::nullopt) << p;
        } else if (name == "scenario") {
          (void)uav::scenario_from_json(text, {}, p.string());
        } else {
          (void)fuzzy::parse(text, *fuzzy::format_from_string(name), p.string());
        }
      } catch (const std::exception& e) {
        ADD_FAILURE() << p << ": " << e.what();
      }
    }
  }
}

}  // namespace
