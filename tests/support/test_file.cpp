#include <support/file.hpp>

#include <array>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <string_view>
#include <vector>

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <gtest/gtest.h>

namespace {

namespace fs = std::filesystem;
namespace sp = fuzzynav::support;
using Kind = sp::FileError::Kind;

/// A fresh directory per test, removed afterwards.
class SupportFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("fuzzynav-support-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  static std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  }
  static void put(const fs::path& p, const std::string& text) {
    std::ofstream(p, std::ios::binary) << text;
  }
  std::vector<std::string> entries() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir_)) names.push_back(e.path().filename());
    std::sort(names.begin(), names.end());
    return names;
  }
  static Kind kind_of(const auto& f) {
    try {
      f();
    } catch (const sp::FileError& e) {
      return e.kind();
    }
    ADD_FAILURE() << "no FileError";
    return Kind::cannot_read;
  }
  static std::string message_of(const auto& f) {
    try {
      f();
    } catch (const sp::FileError& e) {
      return e.what();
    }
    ADD_FAILURE() << "no FileError";
    return {};
  }

  fs::path dir_;
};

TEST_F(SupportFile, ReadsAWholeFile) {
  std::string text(200000, 'x');
  text[0] = '\0';  // bytes as they are
  put(dir_ / "a", text);
  EXPECT_EQ(sp::read_file(dir_ / "a", "test file"), text);
  put(dir_ / "empty", "");
  EXPECT_EQ(sp::read_file(dir_ / "empty", "test file"), "");
}

TEST_F(SupportFile, ReadErrorsNameThePathAndTheReason) {
  const fs::path missing = dir_ / "missing.json";
  EXPECT_EQ(kind_of([&] { sp::read_file(missing, "x"); }), Kind::cannot_open);
  EXPECT_EQ(message_of([&] { sp::read_file(missing, "x"); }),
            missing.string() + ": cannot open: No such file or directory");
  EXPECT_EQ(kind_of([&] { sp::read_file(dir_, "x"); }), Kind::is_directory);
  EXPECT_EQ(message_of([&] { sp::read_file(dir_, "x"); }),
            dir_.string() + ": cannot read: is a directory");
}

TEST_F(SupportFile, ReadStopsAtTheLimit) {
  const fs::path big = dir_ / "big";
  put(big, "{}");
  fs::resize_file(big, sp::k_max_file_size + 1);
  EXPECT_EQ(message_of([&] { sp::read_file(big, "test file"); }),
            big.string() + ": file larger than 64 MiB (the limit of a test file)");
  fs::resize_file(big, sp::k_max_file_size);
  EXPECT_EQ(sp::read_file(big, "test file").size(), sp::k_max_file_size);
  EXPECT_EQ(kind_of([] { sp::read_file("/dev/zero", "test file"); }), Kind::too_large);
}

TEST_F(SupportFile, WritesANewFileAndReplacesARegularOne) {
  const fs::path p = dir_ / "out.txt";
  sp::write_file(p, "first\n");
  EXPECT_EQ(slurp(p), "first\n");
  ASSERT_EQ(::chmod(p.c_str(), 0640), 0);
  struct stat before {};
  ASSERT_EQ(::stat(p.c_str(), &before), 0);
  sp::write_file(p, "second\n");
  EXPECT_EQ(slurp(p), "second\n");
  struct stat after {};
  ASSERT_EQ(::stat(p.c_str(), &after), 0);
  EXPECT_NE(after.st_ino, before.st_ino) << "replaced by a rename, not rewritten in place";
  EXPECT_EQ(after.st_mode & 07777, 0640U) << "the old file's permissions are kept";
  EXPECT_EQ(entries(), std::vector<std::string>{"out.txt"}) << "no temporary file left";
}

TEST_F(SupportFile, AFailedWriteLeavesTheOldFileAndNoTemporary) {
  EXPECT_EQ(kind_of([&] { sp::write_file(dir_ / "no" / "such" / "dir.txt", "x"); }),
            Kind::cannot_write);
  EXPECT_EQ(message_of([&] { sp::write_file(dir_, "x"); }),
            dir_.string() + ": cannot write: is a directory");
  EXPECT_TRUE(entries().empty());
}

TEST_F(SupportFile, FollowsSymbolicLinksAndKeepsThem) {
  fs::create_directories(dir_ / "real");
  put(dir_ / "real" / "target.txt", "old");
  fs::create_symlink("target.txt", dir_ / "real" / "hop");  // relative to its own folder
  fs::create_symlink(dir_ / "real" / "hop", dir_ / "link");
  sp::write_file(dir_ / "link", "new");
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(dir_ / "link")));
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(dir_ / "real" / "hop")));
  EXPECT_EQ(slurp(dir_ / "real" / "target.txt"), "new");
  // A dangling link: its target is created.
  fs::create_symlink("created.txt", dir_ / "dangling");
  sp::write_file(dir_ / "dangling", "made");
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(dir_ / "dangling")));
  EXPECT_EQ(slurp(dir_ / "created.txt"), "made");
  // A loop is an error, not a hang.
  fs::create_symlink("loop_b", dir_ / "loop_a");
  fs::create_symlink("loop_a", dir_ / "loop_b");
  EXPECT_EQ(kind_of([&] { sp::write_file(dir_ / "loop_a", "x"); }), Kind::cannot_write);
}

TEST_F(SupportFile, ADeviceIsWrittenStraightAndAFullOneIsAnError) {
  // Through a link to /dev/full: the device itself is never at risk of being replaced.
  fs::create_symlink("/dev/full", dir_ / "full");
  EXPECT_EQ(message_of([&] { sp::write_file(dir_ / "full", "x"); }),
            (dir_ / "full").string() + ": cannot write: No space left on device");
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(dir_ / "full")));
  EXPECT_TRUE(fs::is_character_file(fs::status("/dev/full")));
  // A private /dev/null node where mknod is allowed (root), else a link to /dev/null.
  const fs::path null = dir_ / "null";
  if (::mknod(null.c_str(), S_IFCHR | 0666, makedev(1, 3)) != 0) {
    fs::create_symlink("/dev/null", null);
  }
  sp::write_file(null, "discarded");
  EXPECT_TRUE(fs::is_character_file(fs::status(null)));
}

TEST_F(SupportFile, AFifoIsWrittenStraight) {
  const fs::path fifo = dir_ / "fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const int reader = ::open(fifo.c_str(), O_RDONLY | O_NONBLOCK);
  ASSERT_GE(reader, 0);
  sp::write_file(fifo, "through the pipe");
  char buf[64] = {};
  const ssize_t n = ::read(reader, buf, sizeof buf);
  ::close(reader);
  EXPECT_EQ(std::string(buf, n > 0 ? static_cast<std::size_t>(n) : 0), "through the pipe");
  EXPECT_TRUE(fs::is_fifo(fs::symlink_status(fifo)));
}

TEST_F(SupportFile, DashIsStandardOutput) {
  EXPECT_TRUE(sp::is_stdout("-"));
  EXPECT_FALSE(sp::is_stdout("./-"));
  EXPECT_FALSE(sp::is_stdout("--"));
}

TEST_F(SupportFile, StagedDirectoryCreatesOrReplacesAWholeFolder) {
  const fs::path target = dir_ / "run";
  {
    sp::StagedDirectory staged(target);
    EXPECT_EQ(staged.path().parent_path(), dir_);
    EXPECT_TRUE(staged.path().filename().string().starts_with(".run.tmp-"));
    put(staged.path() / "a.txt", "1");
    staged.commit();
    staged.remove_previous();
  }
  EXPECT_EQ(slurp(target / "a.txt"), "1");
  EXPECT_EQ(entries(), std::vector<std::string>{"run"});
  put(target / "old_only.txt", "x");
  {
    sp::StagedDirectory staged(target);
    put(staged.path() / "a.txt", "2");
    staged.commit();
    EXPECT_EQ(slurp(target / "a.txt"), "2");
    EXPECT_FALSE(fs::exists(target / "old_only.txt"));
    EXPECT_EQ(slurp(staged.path() / "old_only.txt"), "x") << "the previous content, aside";
    staged.remove_previous();
  }
  EXPECT_EQ(entries(), std::vector<std::string>{"run"});
}

TEST_F(SupportFile, StagedDirectoryUncommittedOrRolledBackChangesNothing) {
  const fs::path target = dir_ / "run";
  fs::create_directories(target);
  put(target / "a.txt", "old");
  {
    sp::StagedDirectory staged(target);
    put(staged.path() / "a.txt", "new");
  }  // not committed
  EXPECT_EQ(slurp(target / "a.txt"), "old");
  EXPECT_EQ(entries(), std::vector<std::string>{"run"});
  {
    sp::StagedDirectory staged(target);
    put(staged.path() / "a.txt", "new");
    staged.commit();
    EXPECT_EQ(slurp(target / "a.txt"), "new");
    EXPECT_TRUE(staged.roll_back());
    EXPECT_EQ(slurp(target / "a.txt"), "old");
  }
  EXPECT_EQ(slurp(target / "a.txt"), "old");
  EXPECT_EQ(entries(), std::vector<std::string>{"run"});
  // A file where the folder should go: commit fails, nothing changes.
  put(dir_ / "file", "keep");
  {
    sp::StagedDirectory staged(dir_ / "file");
    EXPECT_EQ(kind_of([&] { staged.commit(); }), Kind::cannot_write);
  }
  EXPECT_EQ(slurp(dir_ / "file"), "keep");
  EXPECT_EQ(entries(), (std::vector<std::string>{"file", "run"}));
}

TEST_F(SupportFile, LooksLikeAFilePath) {
  const std::array<std::string_view, 2> ext = {".json", ".fll"};
  EXPECT_TRUE(sp::looks_like_file_path("rules/tipper.json", ext));
  EXPECT_TRUE(sp::looks_like_file_path("tipper.fll", ext));            // an extension
  EXPECT_TRUE(sp::looks_like_file_path("some/dir/file", ext));         // a slash
  EXPECT_FALSE(sp::looks_like_file_path("tipper.fis", ext));           // neither, and no such file
  EXPECT_FALSE(sp::looks_like_file_path("{\"a\": \"b.json\"}", ext));  // JSON text
  EXPECT_FALSE(sp::looks_like_file_path("  [1, \"x/y\"]", ext));
  EXPECT_FALSE(sp::looks_like_file_path("\"a/b.json\"", ext));
  EXPECT_FALSE(sp::looks_like_file_path("", ext));
  EXPECT_FALSE(sp::looks_like_file_path("a.json\nb.json", ext));  // several lines
  EXPECT_FALSE(sp::looks_like_file_path(std::string(4097, 'a') + ".json", ext));
  EXPECT_TRUE(sp::looks_like_file_path(std::string(4091, 'a') + ".json", ext));
  // An existing file without extension or slash, relative to the working directory.
  const fs::path here = fs::current_path();
  fs::current_path(dir_);
  { std::ofstream(dir_ / "plainname") << "x"; }
  EXPECT_TRUE(sp::looks_like_file_path("plainname", ext));
  EXPECT_FALSE(sp::looks_like_file_path("othername", ext));
  fs::current_path(here);
}

}  // namespace
