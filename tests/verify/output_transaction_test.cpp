// The outputs of one command appear together at its end or not at all (output_transaction.hpp),
// and a figure gnuplot cannot draw leaves every earlier output of the command as it was.

#include "mintime/output_transaction.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "cli_runner.hpp"
#include "mintime/error.hpp"

namespace mintime {
namespace {

using testing::read_file;

std::filesystem::path fresh_dir(const std::string& name) {
  const auto dir = testing::scratch_dir() / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

void write(const std::filesystem::path& path, const std::string& content) { std::ofstream(path) << content; }

// Files whose name carries a temporary's suffix.
int temporaries_in(const std::filesystem::path& dir) {
  int n = 0;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir))
    if (e.path().filename().string().find(".tmp-") != std::string::npos) ++n;
  return n;
}

TEST(OutputTransaction, NothingAppearsBeforeCommitAndEverythingAfter) {
  const auto dir = fresh_dir("transaction-commit");
  write(dir / "a.csv", "old a");
  OutputTransaction t;
  const auto staged = t.stage(dir / "a.csv", "new a");
  t.stage(dir / "b.csv", "new b");
  EXPECT_EQ(read_file(dir / "a.csv"), "old a");
  EXPECT_FALSE(std::filesystem::exists(dir / "b.csv"));
  EXPECT_EQ(read_file(staged), "new a");  // readable where it is staged, e.g. by gnuplot
  t.commit();
  EXPECT_EQ(read_file(dir / "a.csv"), "new a");
  EXPECT_EQ(read_file(dir / "b.csv"), "new b");
  EXPECT_EQ(temporaries_in(dir), 0);
}

TEST(OutputTransaction, UncommittedItLeavesEarlierOutputsAndNoTemporaries) {
  const auto dir = fresh_dir("transaction-discard");
  write(dir / "a.csv", "old a");
  {
    OutputTransaction t;
    t.stage(dir / "a.csv", "new a");
    t.stage(dir / "b.csv", "new b");
    write(t.reserve(dir / "c.png"), "half a figure");
  }
  EXPECT_EQ(read_file(dir / "a.csv"), "old a");
  EXPECT_FALSE(std::filesystem::exists(dir / "b.csv"));
  EXPECT_FALSE(std::filesystem::exists(dir / "c.png"));
  EXPECT_EQ(temporaries_in(dir), 0);
}

TEST(OutputTransaction, AReservedFileNobodyWroteIsAnErrorAtCommit) {
  const auto dir = fresh_dir("transaction-unwritten");
  OutputTransaction t;
  t.stage(dir / "a.csv", "a");
  t.reserve(dir / "b.png");
  EXPECT_THROW(t.commit(), OutputError);
  EXPECT_EQ(temporaries_in(dir), 0);
}

// A figure cut short (a full disk) is refused before anything is put in place: a PNG must end
// with its IEND chunk and an SVG with </svg>; whole ones pass.
TEST(OutputTransaction, AFigureNotWrittenWholeIsRefusedAndNothingIsPutInPlace) {
  const auto dir = fresh_dir("transaction-whole");
  const std::string png_start = "\x89PNG\r\n\x1a\n", png_end = std::string("\0\0\0\0IEND\xae\x42\x60\x82", 12);
  const std::pair<FileFormat, std::string> cut[] = {{FileFormat::Png, png_start + "IHDR…"},
                                                    {FileFormat::Png, ""},
                                                    {FileFormat::Svg, "<?xml?>\n<svg width='1'>\n<g>"},
                                                    {FileFormat::Svg, "</svg>"}};
  for (const auto& [format, bytes] : cut) {
    OutputTransaction t;
    t.stage(dir / "a.csv", "new a");
    write(t.reserve(dir / "figure", format), bytes);
    try {
      t.commit();
      ADD_FAILURE() << "a figure of " << bytes.size() << " bytes was put in place";
    } catch (const OutputError& e) {
      EXPECT_NE(std::string(e.what()).find("'" + (dir / "figure").string() + "' was not written whole"),
                std::string::npos)
          << e.what();
    }
    EXPECT_FALSE(std::filesystem::exists(dir / "a.csv"));  // nothing partial
    EXPECT_EQ(temporaries_in(dir), 0);
  }
  OutputTransaction t;
  std::ofstream(t.reserve(dir / "whole.png", FileFormat::Png), std::ios::binary) << png_start << "IHDR" << png_end;
  write(t.reserve(dir / "whole.svg", FileFormat::Svg), "<?xml?>\n<svg>\n</svg>\n\n");
  EXPECT_NO_THROW(t.commit());
  EXPECT_TRUE(std::filesystem::exists(dir / "whole.png") && std::filesystem::exists(dir / "whole.svg"));
}

// The directories a transaction creates go with it when it is discarded; those that were there
// stay, and a committed transaction keeps its own.
TEST(OutputTransaction, TheDirectoriesItCreatedGoWhenItIsDiscarded) {
  const auto dir = fresh_dir("transaction-directories");
  {
    OutputTransaction t;
    t.create_directories(dir / "a" / "b");
    t.stage(dir / "a" / "b" / "x.csv", "x");
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "a"));
  EXPECT_TRUE(std::filesystem::exists(dir));
  OutputTransaction t;
  t.create_directories(dir / "a" / "b");
  t.stage(dir / "a" / "b" / "x.csv", "x");
  t.commit();
  EXPECT_EQ(read_file(dir / "a" / "b" / "x.csv"), "x");
}

// A write that fails names the target, never the temporary, with the system's reason: /dev/full,
// a device, is written through at commit and refuses the first write (ENOSPC); where this user
// may not create the temporary beside it in /dev, that open fails, and names the target too.
TEST(OutputTransaction, AWriteThatFailsNamesTheTargetAndTheReason) {
  try {
    OutputTransaction device;
    device.stage("/dev/full", "x");
    device.commit();
    ADD_FAILURE() << "a write to /dev/full succeeded";
  } catch (const OutputError& e) {
    const std::string what = e.what();
    EXPECT_TRUE(what == "cannot write '/dev/full': No space left on device" ||
                what.rfind("cannot open for writing '/dev/full': ", 0) == 0)
        << what;
  }
}

TEST(OutputTransaction, ADirectoryTargetIsRefusedWhenStaged) {
  const auto dir = fresh_dir("transaction-directory");
  std::filesystem::create_directories(dir / "taken");
  OutputTransaction t;
  EXPECT_THROW(t.stage(dir / "taken", "x"), OutputError);
  EXPECT_THROW(t.reserve(dir / "taken"), OutputError);
}

TEST(OutputTransaction, ModesLinksAndFifosAsForOneFile) {
  const auto dir = fresh_dir("transaction-kinds");
  write(dir / "private.csv", "old");
  std::filesystem::permissions(dir / "private.csv", std::filesystem::perms::owner_read | std::filesystem::perms::owner_write);
  write(dir / "real.csv", "old");
  std::filesystem::create_symlink(dir / "real.csv", dir / "link.csv");
  OutputTransaction t;
  t.stage(dir / "private.csv", "new");
  t.stage(dir / "link.csv", "through the link");
  t.commit();
  EXPECT_EQ(std::filesystem::status(dir / "private.csv").permissions() & std::filesystem::perms::all,
            std::filesystem::perms::owner_read | std::filesystem::perms::owner_write);
  EXPECT_TRUE(std::filesystem::is_symlink(dir / "link.csv"));
  EXPECT_EQ(read_file(dir / "real.csv"), "through the link");
}

// A gnuplot that draws its first two figures and fails on the third, as a full disk or a bad
// figure would; the real one does the drawing (./setup installs it).
std::string path_with_failing_gnuplot(const std::filesystem::path& dir, int fail_from) {
  const auto bin = dir / "bin";
  std::filesystem::create_directories(bin);
  std::ofstream(bin / "gnuplot") << "#!/bin/sh\n"
                                    "n=$(cat \"$0.count\" 2>/dev/null || echo 0); n=$((n + 1)); echo $n > \"$0.count\"\n"
                                    "[ $n -ge " << fail_from << " ] && exit 1\n"
                                    "exec /usr/bin/gnuplot \"$@\"\n";
  ::chmod((bin / "gnuplot").c_str(), 0755);
  return "PATH='" + bin.string() + ":" + std::string(std::getenv("PATH")) + "'";
}

TEST(OutputTransactionCli, AFigureThatFailsLeavesTheCsvAndTheEarlierFiguresAsTheyWere) {
  // Before: keep.csv was replaced, and new fig2-3 sat beside an earlier run's fig4-6.
  const auto dir = fresh_dir("transaction-reproduce");
  write(dir / "keep.csv", "an earlier run");
  std::filesystem::create_directories(dir / "figures");
  write(dir / "figures" / "fig2_end_effector.png", "an earlier figure");
  const testing::Outcome r = testing::mintime(
      "reproduce --csv '" + (dir / "keep.csv").string() + "' --plot '" + (dir / "figures").string() + "'",
      path_with_failing_gnuplot(dir, 3));
  EXPECT_EQ(r.status, 4) << r.err;
  EXPECT_NE(r.err.find("gnuplot failed"), std::string::npos) << r.err;
  EXPECT_EQ(read_file(dir / "keep.csv"), "an earlier run");
  EXPECT_EQ(read_file(dir / "figures" / "fig2_end_effector.png"), "an earlier figure");
  EXPECT_FALSE(std::filesystem::exists(dir / "figures" / "fig3_joint1.png"));
  EXPECT_EQ(temporaries_in(dir), 0);
}

TEST(OutputTransactionCli, ASweepWhoseHeatMapsFailLeavesTheEarlierSweepCsv) {
  const auto dir = fresh_dir("transaction-sweep");
  write(dir / "sweep.csv", "an earlier sweep");
  const testing::Outcome r =
      testing::mintime("verify --sweep --x1-points 2 --x2-points 2 --output '" + dir.string() + "'",
                       path_with_failing_gnuplot(dir, 1));
  EXPECT_EQ(r.status, 4) << r.err;
  EXPECT_EQ(read_file(dir / "sweep.csv"), "an earlier sweep");
  EXPECT_EQ(temporaries_in(dir), 0);
}

}  // namespace
}  // namespace mintime
