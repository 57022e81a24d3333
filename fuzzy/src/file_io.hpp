#pragma once

// Reading and atomically writing rulebase files. Internal to the library.

#include <filesystem>
#include <string>

namespace fuzzy::detail {

/// The whole file. @throws Error "path: cannot open: reason".
std::string read_file(const std::filesystem::path& path);
/// Writes `text` to a new temporary file next to `path`, flushes it, and
/// renames it over `path`: a reader sees the old file or the new one, never a
/// part. @throws Error "path: ..." (the temporary file is removed).
void write_file_atomically(const std::filesystem::path& path, const std::string& text);

}  // namespace fuzzy::detail
