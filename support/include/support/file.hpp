#pragma once

// Reading and writing whole files: the bounded read of every loader and the one writer of
// every tool (rulebases, figures, run folders). Internal to fuzzynav (not installed).

#include <cstddef>
#include <filesystem>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>

namespace fuzzynav::support {

/// A file that cannot be read or written. The message starts with the path
/// ("x.json: cannot open: No such file or directory").
class FileError : public std::runtime_error {
 public:
  /// What went wrong, for callers that word the message their own way.
  enum class Kind { cannot_open, is_directory, too_large, cannot_read, cannot_write };
  FileError(Kind kind, const std::string& message) : std::runtime_error(message), kind_(kind) {}
  Kind kind() const noexcept { return kind_; }

 private:
  Kind kind_;
};

/// The largest file the loaders read (docs/limits.md): a bound on the memory a file can
/// make them use, and on reading a device such as /dev/zero.
inline constexpr std::size_t k_max_file_size = std::size_t{64} << 20U;  // 64 MiB

/// The whole file, read in chunks and never past `k_max_file_size` (the size a device
/// reports means nothing). `kind` names the file in the size message ("rulebase file").
/// @throws FileError "path: cannot read: is a directory", "path: cannot open: reason",
///   "path: file larger than 64 MiB (the limit of a KIND)", "path: cannot read: reason".
std::string read_file(const std::filesystem::path& path, std::string_view kind);

/// Whether `text`, given where a document's text was expected, reads as a file path instead
/// (for a hint toward the loader): one line of at most 4096 bytes that does not start (after
/// blanks) with `{`, `[` or `"`, and either ends with one of `extensions` (".json"), holds a
/// `/`, or names an existing file.
bool looks_like_file_path(std::string_view text, std::span<const std::string_view> extensions);

/// True for the path "-", which `write_file` takes for the standard output.
bool is_stdout(const std::filesystem::path& path) noexcept;

/// Writes `text` to `path`, replacing what is there in the way its kind allows:
/// - a regular file, or a path that does not exist yet: atomically, through a temporary
///   file in the same directory (flushed with fsync, given the old file's permissions and,
///   where allowed, its owner) renamed over `path`, then an fsync of the directory. A
///   reader sees the old content or the new one, never a part; on failure the old file is
///   untouched and no temporary file is left.
/// - a symbolic link: followed (a chain too); its final target is replaced as above, the
///   link itself is kept.
/// - "-": the standard output (stdio's `stdout`, flushed).
/// - anything else (a character or block device, a FIFO, a socket): written straight to
///   it, never replaced or created; a short write (ENOSPC on /dev/full) is an error.
/// @throws FileError "path: cannot write: reason" (a directory: "is a directory").
void write_file(const std::filesystem::path& path, std::string_view text);

/// A folder written under a hidden temporary name next to `target` and then put in its
/// place as a whole (uav-sim's run folders): build it in `path()`, then `commit()`.
/// Destroyed uncommitted, the temporary folder is removed and `target` is untouched.
class StagedDirectory {
 public:
  /// Creates the temporary folder `.NAME.tmp-XXXXXXXX` beside `target` (the parent must exist).
  /// @throws FileError "target: cannot write: reason".
  explicit StagedDirectory(std::filesystem::path target);
  StagedDirectory(const StagedDirectory&) = delete;
  StagedDirectory& operator=(const StagedDirectory&) = delete;
  StagedDirectory(StagedDirectory&& other) noexcept;
  StagedDirectory& operator=(StagedDirectory&&) = delete;
  ~StagedDirectory();

  /// The temporary folder, where the new content is written.
  const std::filesystem::path& path() const noexcept { return path_; }
  const std::filesystem::path& target() const noexcept { return target_; }

  /// Puts the folder at `target` in one step: an atomic exchange (renameat2) when `target`
  /// exists, its previous content then under the temporary name (where the filesystem
  /// cannot exchange: two renames); a rename otherwise. The parent is fsynced.
  /// @throws FileError "target: cannot write: reason" (nothing changed).
  void commit();
  /// Undoes `commit()` (the previous content back at `target`); false if that failed.
  bool roll_back() noexcept;
  /// After `commit()`: removes the previous content. @throws FileError naming where
  /// the previous content was left.
  void remove_previous();

 private:
  std::filesystem::path target_;
  std::filesystem::path path_;
  std::filesystem::path previous_;  ///< after commit(): where target's previous content is
  bool committed_ = false;
};

}  // namespace fuzzynav::support
