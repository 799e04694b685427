// A full disk, for real: a 64 KiB tmpfs mounted for the test (root only; where it cannot be
// mounted the test says why and is reported skipped, never passed). A sweep with heat maps and
// `reproduce --plot` exit 4 naming the file that did not fit, and leave nothing behind: no
// partial output, no temporary, no directory they created.

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "cli_runner.hpp"

namespace {

using mintime::testing::mintime;
using mintime::testing::Outcome;

// A 64 KiB tmpfs at a fresh folder, unmounted at the end of the test.
class FullDisk : public ::testing::Test {
 protected:
  void SetUp() override {
    const char* test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    dir_ = mintime::testing::scratch_dir() / ("tiny-" + std::string(test));
    std::filesystem::create_directories(dir_);
    const std::string mount = "mount -t tmpfs -o size=64k tmpfs '" + dir_.string() + "' 2>/dev/null";
    if (std::system(mount.c_str()) != 0)
      GTEST_SKIP() << "cannot mount a tmpfs here (mount needs root and the privilege)";
    mounted_ = true;
  }
  void TearDown() override {
    if (mounted_) (void)std::system(("umount '" + dir_.string() + "'").c_str());
  }
  // Whether the tmpfs holds nothing at all.
  [[nodiscard]] bool empty() const { return std::filesystem::is_empty(dir_); }
  std::filesystem::path dir_;
  bool mounted_ = false;
};

TEST_F(FullDisk, ASweepsHeatMapsThatDoNotFitAreExitFourAndLeaveNothing) {
  const std::string output = (dir_ / "a" / "sweep").string();
  const Outcome r = mintime("verify --sweep --json --x1-points 5 --x2-points 5 --output '" + output + "'");
  EXPECT_EQ(r.status, 4) << r.err;
  EXPECT_NE(r.err.find("'" + output + "/"), std::string::npos) << r.err;  // the target
  EXPECT_EQ(r.err.find(".tmp-"), std::string::npos) << r.err;                                     // not a temporary
  EXPECT_NE(r.out.find("\"class\":\"output\""), std::string::npos) << r.out;
  EXPECT_TRUE(empty());
}

TEST_F(FullDisk, ReproducesFiguresThatDoNotFitAreExitFourAndLeaveNothing) {
  const Outcome r = mintime("reproduce --plot '" + (dir_ / "figures").string() + "'");
  EXPECT_EQ(r.status, 4) << r.err;
  EXPECT_NE(r.err.find("'" + (dir_ / "figures").string() + "/"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("No space left on device"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find(".tmp-"), std::string::npos) << r.err;
  EXPECT_TRUE(empty());
}

}  // namespace
