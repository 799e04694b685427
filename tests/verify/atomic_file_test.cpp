#include "atomic_file.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fstream>
#include <sstream>
#include <thread>

#include "mintime/error.hpp"

namespace mintime {
namespace {

std::filesystem::path scratch_dir(const char* name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("mintime-atomic-" + std::string(name) + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

TEST(AtomicFile, ReplacesContentAndLeavesNoTemporary) {
  const auto dir = scratch_dir("replace");
  const auto path = dir / "out.csv";
  write_file_atomically(path, "old\n");
  write_file_atomically(path, "new\n");
  std::ifstream in(path);
  std::stringstream content;
  content << in.rdbuf();
  EXPECT_EQ(content.str(), "new\n");
  int files = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 1);
  std::filesystem::remove_all(dir);
}

TEST(AtomicFile, MissingFolderIsAnErrorNamingThePath) {
  const auto dir = scratch_dir("missing");
  const auto path = dir / "no-such-folder" / "out.csv";
  try {
    write_file_atomically(path, "x");
    FAIL() << "wrote into a missing folder";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no-such-folder"), std::string::npos);
  }
  EXPECT_FALSE(std::filesystem::exists(path));
  std::filesystem::remove_all(dir);
}

std::string content_of(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream content;
  content << in.rdbuf();
  return content.str();
}

// An output replaces a file's content, not what the path is: each of these used to become a
// regular 0644 file.
TEST(AtomicFile, AReplacedFileKeepsItsPermissions) {
  const auto dir = scratch_dir("mode");
  const auto path = dir / "secret.csv";
  write_file_atomically(path, "old\n");
  std::filesystem::permissions(path, std::filesystem::perms::owner_read | std::filesystem::perms::owner_write);
  write_file_atomically(path, "new\n");
  EXPECT_EQ(content_of(path), "new\n");
  EXPECT_EQ(std::filesystem::status(path).permissions(),
            std::filesystem::perms::owner_read | std::filesystem::perms::owner_write);
  std::filesystem::remove_all(dir);
}

TEST(AtomicFile, ALinkIsFollowedAndStaysALink) {
  const auto dir = scratch_dir("link");
  write_file_atomically(dir / "target.csv", "old\n");
  std::filesystem::create_symlink(dir / "target.csv", dir / "link.csv");
  write_file_atomically(dir / "link.csv", "new\n");
  EXPECT_TRUE(std::filesystem::is_symlink(std::filesystem::symlink_status(dir / "link.csv")));
  EXPECT_EQ(content_of(dir / "target.csv"), "new\n");
  std::filesystem::remove_all(dir);
}

TEST(AtomicFile, AFifoIsWrittenThroughNotReplaced) {
  const auto dir = scratch_dir("fifo");
  const auto fifo = dir / "pipe";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::string read;
  std::thread reader([&] { read = content_of(fifo); });
  write_file_atomically(fifo, "through\n");
  reader.join();
  EXPECT_EQ(read, "through\n");
  EXPECT_TRUE(std::filesystem::is_fifo(std::filesystem::status(fifo)));
  // /dev/null, a character device, stays one.
  write_file_atomically("/dev/null", "nothing\n");
  EXPECT_TRUE(std::filesystem::is_character_file(std::filesystem::status("/dev/null")));
  std::filesystem::remove_all(dir);
}

TEST(AtomicFile, ADirectoryIsAnError) {
  const auto dir = scratch_dir("directory");
  EXPECT_THROW(write_file_atomically(dir, "x"), OutputError);
  EXPECT_TRUE(std::filesystem::is_directory(dir));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace mintime
