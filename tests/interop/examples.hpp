#pragma once

// Finds fuzzylite's examples (Debian's fuzzylite package) and reads its FLD
// datasets, for the conformance tests.

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <fuzzy/interop.hpp>

namespace fuzzynav_test {

/// /usr/share/doc/fuzzylite/examples, or the copy `fetch_examples.cmake`
/// unpacked from the package into the build tree (FUZZYNAV_EXAMPLES_FALLBACK);
/// empty when neither holds an .fll file.
inline std::filesystem::path examples_dir() {
  const auto has_fll = [](const std::filesystem::path& dir) {
    std::error_code ec;
    if (!std::filesystem::is_directory(dir, ec)) return false;
    for (auto it = std::filesystem::recursive_directory_iterator(dir, ec);
         it != std::filesystem::recursive_directory_iterator(); it.increment(ec)) {
      if (ec) return false;
      if (it->path().extension() == ".fll") return true;
    }
    return false;
  };
  const std::filesystem::path primary = "/usr/share/doc/fuzzylite/examples";
  if (has_fll(primary)) return primary;
  const std::filesystem::path fallback = FUZZYNAV_EXAMPLES_FALLBACK;
  if (has_fll(fallback)) return fallback;
  return {};
}

/// Every file with `extension` under `dir`, sorted.
inline std::vector<std::filesystem::path> files_with(const std::filesystem::path& dir,
                                                     const std::string& extension) {
  std::vector<std::filesystem::path> out;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(dir)) {
    if (entry.is_regular_file() && entry.path().extension() == extension) {
      out.push_back(entry.path());
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

/// An FLD dataset: a header of variable names, then rows of numbers.
struct Dataset {
  std::vector<std::string> names;
  std::vector<std::vector<double>> rows;
};

inline Dataset read_fld(const std::filesystem::path& path) {
  std::ifstream in(path);
  Dataset d;
  std::string line;
  bool header = true;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream words(line);
    std::string w;
    if (header) {
      while (words >> w) d.names.push_back(w);
      header = false;
      continue;
    }
    std::vector<double> row;
    while (words >> w) row.push_back(std::strtod(w.c_str(), nullptr));  // "nan" too
    d.rows.push_back(std::move(row));
  }
  return d;
}

/// Path relative to the examples directory, for messages.
inline std::string short_name(const std::filesystem::path& p, const std::filesystem::path& dir) {
  return std::filesystem::relative(p, dir).string();
}

}  // namespace fuzzynav_test
