#include <support/file.hpp>

#include <array>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <random>
#include <system_error>
#include <utility>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace fuzzynav::support {
namespace {

namespace fs = std::filesystem;
using Kind = FileError::Kind;

std::string reason(int error) { return std::generic_category().message(error); }

[[noreturn]] void fail_write(const fs::path& path, const std::string& why) {
  throw FileError(Kind::cannot_write, path.string() + ": cannot write: " + why);
}

/// Closes a descriptor on scope exit unless released.
class Descriptor {
 public:
  explicit Descriptor(int fd) noexcept : fd_(fd) {}
  Descriptor(const Descriptor&) = delete;
  Descriptor& operator=(const Descriptor&) = delete;
  ~Descriptor() {
    if (fd_ >= 0) ::close(fd_);
  }
  int get() const noexcept { return fd_; }
  /// Closes now; the error of close(2), or 0.
  int close() noexcept {
    const int fd = std::exchange(fd_, -1);
    return fd >= 0 && ::close(fd) != 0 ? errno : 0;
  }

 private:
  int fd_;
};

/// Writes all of `text` to `fd`; 0 or the errno of the failed write.
int write_all(int fd, std::string_view text) noexcept {
  while (!text.empty()) {
    const ssize_t n = ::write(fd, text.data(), text.size());
    if (n < 0) {
      if (errno == EINTR) continue;
      return errno;
    }
    if (n == 0) return EIO;
    text.remove_prefix(static_cast<std::size_t>(n));
  }
  return 0;
}

std::string random_hex() {
  std::random_device device;
  std::uniform_int_distribution<std::uint32_t> digits;
  std::array<char, 9> hex{};
  std::snprintf(hex.data(), hex.size(), "%08x", static_cast<unsigned>(digits(device)));
  return hex.data();
}

/// A hidden sibling of `target`: DIR/.NAME.tmp-XXXXXXXX.
fs::path temporary_sibling(const fs::path& target) {
  return target.parent_path() / ("." + target.filename().string() + ".tmp-" + random_hex());
}

/// fsync of a directory, so that a rename in it survives a crash. Filesystems that cannot
/// sync a directory (EINVAL) are not an error.
int sync_directory(const fs::path& dir) noexcept {
  const int fd = ::open(dir.empty() ? "." : dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return errno;
  const int error = ::fsync(fd) != 0 && errno != EINVAL ? errno : 0;
  ::close(fd);
  return error;
}

/// Follows symbolic links from `path` to the final target (which may not exist yet).
fs::path resolve_links(const fs::path& path) {
  fs::path current = path;
  for (int hops = 0; hops < 40; ++hops) {
    struct stat st {};
    if (::lstat(current.c_str(), &st) != 0 || !S_ISLNK(st.st_mode)) return current;
    std::error_code ec;
    const fs::path link = fs::read_symlink(current, ec);
    if (ec)
      fail_write(path, "cannot read the symbolic link '" + current.string() + "': " + ec.message());
    current = link.is_absolute() ? link : current.parent_path() / link;
  }
  fail_write(path, reason(ELOOP));
}

void write_stdout(std::string_view text) {
  std::fflush(stdout);
  const bool ok = std::fwrite(text.data(), 1, text.size(), stdout) == text.size() &&
                  std::fflush(stdout) == 0 && std::ferror(stdout) == 0;
  if (!ok) {
    const int error = errno;
    throw FileError(Kind::cannot_write, "standard output: cannot write: " +
                                            (error != 0 ? reason(error) : "write failed"));
  }
}

/// A device, FIFO or socket: written in place, never created or replaced.
void write_straight(const fs::path& path, const fs::path& target, std::string_view text) {
  Descriptor fd(::open(target.c_str(), O_WRONLY | O_NOCTTY | O_CLOEXEC));
  if (fd.get() < 0) fail_write(path, reason(errno));
  if (const int error = write_all(fd.get(), text); error != 0) fail_write(path, reason(error));
  if (const int error = fd.close(); error != 0) fail_write(path, reason(error));
}

/// A regular file (`existing`: its stat) or a new one: a temporary file, fsync, rename.
void write_atomically(const fs::path& path, const fs::path& target, std::string_view text,
                      const struct stat* existing) {
  fs::path temporary;
  int fd = -1;
  for (int attempt = 0; attempt < 8 && fd < 0; ++attempt) {
    temporary = temporary_sibling(target);
    fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd < 0 && errno != EEXIST) break;
  }
  if (fd < 0) {
    fail_write(path, "cannot create a temporary file in '" +
                         (target.parent_path().empty() ? std::string(".")
                                                       : target.parent_path().string()) +
                         "': " + reason(errno));
  }
  Descriptor file(fd);
  auto give_up = [&](int error) {
    file.close();
    ::unlink(temporary.c_str());
    fail_write(path, reason(error));
  };
  if (existing != nullptr) {
    // The old file's owner where allowed (root replacing a user's file), then its mode.
    if (::fchown(file.get(), existing->st_uid, existing->st_gid) != 0 && errno != EPERM) {
      give_up(errno);
    }
    if (::fchmod(file.get(), existing->st_mode & 07777) != 0) give_up(errno);
  }
  if (const int error = write_all(file.get(), text); error != 0) give_up(error);
  if (::fsync(file.get()) != 0) give_up(errno);
  if (const int error = file.close(); error != 0) give_up(error);
  if (::rename(temporary.c_str(), target.c_str()) != 0) {
    const int error = errno;
    ::unlink(temporary.c_str());
    fail_write(path, reason(error));
  }
  if (const int error = sync_directory(target.parent_path()); error != 0) {
    fail_write(path, "written, but the directory cannot be synced: " + reason(error));
  }
}

}  // namespace

std::string read_file(const fs::path& path, std::string_view kind) {
  const std::string name = path.string();
  Descriptor fd(::open(path.c_str(), O_RDONLY | O_CLOEXEC));
  if (fd.get() < 0) throw FileError(Kind::cannot_open, name + ": cannot open: " + reason(errno));
  struct stat st {};
  if (::fstat(fd.get(), &st) == 0 && S_ISDIR(st.st_mode)) {
    throw FileError(Kind::is_directory, name + ": cannot read: is a directory");
  }
  // Read in chunks, never past the limit: the size a device reports means nothing.
  std::string text;
  std::array<char, std::size_t{1} << 16U> chunk{};
  while (true) {
    const ssize_t n = ::read(fd.get(), chunk.data(), chunk.size());
    if (n < 0) {
      if (errno == EINTR) continue;
      if (errno == EISDIR)
        throw FileError(Kind::is_directory, name + ": cannot read: is a directory");
      throw FileError(Kind::cannot_read, name + ": cannot read: " + reason(errno));
    }
    if (n == 0) break;
    text.append(chunk.data(), static_cast<std::size_t>(n));
    if (text.size() > k_max_file_size) {
      throw FileError(Kind::too_large, name + ": file larger than " +
                                           std::to_string(k_max_file_size >> 20U) +
                                           " MiB (the limit of a " + std::string(kind) + ")");
    }
  }
  return text;
}

bool looks_like_file_path(std::string_view text, std::span<const std::string_view> extensions) {
  if (text.empty() || text.size() > 4096 || text.find('\n') != std::string_view::npos) {
    return false;
  }
  const std::size_t first = text.find_first_not_of(" \t\r");
  const char c = first == std::string_view::npos ? ' ' : text[first];
  if (c == '{' || c == '[' || c == '"') return false;
  for (const std::string_view ext : extensions) {
    if (text.ends_with(ext)) return true;
  }
  std::error_code ec;
  return text.find('/') != std::string_view::npos || fs::exists(fs::path(text), ec);
}

bool is_stdout(const fs::path& path) noexcept { return path.native() == "-"; }

void write_file(const fs::path& path, std::string_view text) {
  if (is_stdout(path)) {
    write_stdout(text);
    return;
  }
  if (path.empty() || !path.has_filename()) fail_write(path, "is a directory");
  const fs::path target = resolve_links(path);
  struct stat st {};
  if (::stat(target.c_str(), &st) != 0) {
    if (errno != ENOENT) fail_write(path, reason(errno));
    write_atomically(path, target, text, nullptr);
  } else if (S_ISREG(st.st_mode)) {
    write_atomically(path, target, text, &st);
  } else if (S_ISDIR(st.st_mode)) {
    fail_write(path, "is a directory");
  } else {
    write_straight(path, target, text);
  }
}

// ---------------------------------------------------------------------------
// StagedDirectory

StagedDirectory::StagedDirectory(fs::path target) : target_(std::move(target)) {
  for (int attempt = 0; attempt < 8; ++attempt) {
    path_ = temporary_sibling(target_);
    if (::mkdir(path_.c_str(), 0777) == 0) return;
    if (errno != EEXIST) break;
  }
  const int error = errno;
  path_.clear();
  fail_write(target_, "cannot create a temporary folder: " + reason(error));
}

StagedDirectory::StagedDirectory(StagedDirectory&& other) noexcept
    : target_(std::move(other.target_)),
      path_(std::exchange(other.path_, {})),
      previous_(std::exchange(other.previous_, {})),
      committed_(std::exchange(other.committed_, true)) {}

StagedDirectory::~StagedDirectory() {
  // Uncommitted: the new content goes. Committed: the previous content, if still there,
  // stays where remove_previous() said it is.
  if (!committed_ && !path_.empty()) {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
}

void StagedDirectory::commit() {
  struct stat st {};
  const bool exists = ::lstat(target_.c_str(), &st) == 0;
  if (exists && !S_ISDIR(st.st_mode)) fail_write(target_, "not a directory");
  if (!exists) {
    if (::rename(path_.c_str(), target_.c_str()) != 0) fail_write(target_, reason(errno));
  } else if (::renameat2(AT_FDCWD, path_.c_str(), AT_FDCWD, target_.c_str(), RENAME_EXCHANGE) ==
             0) {
    previous_ = path_;
  } else if (errno == EINVAL || errno == ENOSYS) {
    // No atomic exchange on this filesystem: the previous folder is renamed aside first.
    const fs::path aside = temporary_sibling(target_);
    if (::rename(target_.c_str(), aside.c_str()) != 0) fail_write(target_, reason(errno));
    if (::rename(path_.c_str(), target_.c_str()) != 0) {
      const int error = errno;
      ::rename(aside.c_str(), target_.c_str());
      fail_write(target_, reason(error));
    }
    previous_ = aside;
  } else {
    fail_write(target_, reason(errno));
  }
  committed_ = true;
  if (const int error = sync_directory(target_.parent_path()); error != 0) {
    roll_back();
    fail_write(target_, "cannot sync the parent folder: " + reason(error));
  }
}

bool StagedDirectory::roll_back() noexcept {
  if (!committed_) return true;
  bool ok = false;
  if (previous_.empty()) {
    ok = ::rename(target_.c_str(), path_.c_str()) == 0;
  } else if (previous_ == path_) {
    ok = ::renameat2(AT_FDCWD, path_.c_str(), AT_FDCWD, target_.c_str(), RENAME_EXCHANGE) == 0;
  } else {
    ok = ::rename(target_.c_str(), path_.c_str()) == 0 &&
         ::rename(previous_.c_str(), target_.c_str()) == 0;
  }
  if (ok) {
    committed_ = false;
    previous_.clear();
  }
  return ok;
}

void StagedDirectory::remove_previous() {
  if (!committed_ || previous_.empty()) return;
  std::error_code ec;
  fs::remove_all(previous_, ec);
  if (ec) {
    throw FileError(Kind::cannot_write, target_.string() +
                                            ": written, but its previous content could not be "
                                            "removed (left in '" +
                                            previous_.string() + "'): " + ec.message());
  }
  previous_.clear();
}

}  // namespace fuzzynav::support
