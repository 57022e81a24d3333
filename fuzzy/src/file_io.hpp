#pragma once

// Reading and atomically writing rulebase files. Internal to the library.

#include <cstddef>
#include <filesystem>
#include <string>

namespace fuzzy::detail {

/// The largest rulebase file read (docs/limits.md): a bound on the memory a
/// file can make the loaders use, and on reading a device such as /dev/zero.
inline constexpr std::size_t k_max_file_size = std::size_t{64} << 20U;  // 64 MiB

/// The whole file. @throws Error "path: cannot open: reason", or "path: file
/// larger than 64 MiB" beyond `k_max_file_size`.
std::string read_file(const std::filesystem::path& path);
/// Writes `text` to a new temporary file next to `path`, flushes it, and
/// renames it over `path`: a reader sees the old file or the new one, never a
/// part. @throws Error "path: ..." (the temporary file is removed).
void write_file_atomically(const std::filesystem::path& path, const std::string& text);

}  // namespace fuzzy::detail
