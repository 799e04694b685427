// `mintime verify --sweep` and `mintime merge` end to end: the required behaviour (shards 1/2 and
// 2/2 merged equal the unsharded sweep), the files written, bad input.

#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_runner.hpp"

namespace {

using mintime::testing::expect_bad_input;
using mintime::testing::mintime;
using mintime::testing::Outcome;
using mintime::testing::read_file;
using mintime::testing::scratch_dir;

const std::string grid =
    " --x1-min -3 --x1-max 3 --x1-points 3 --x2-min -1.5 --x2-max 1.5 --x2-points 2";

TEST(SweepCli, ShardsMergedEqualTheUnshardedSweep) {
  const auto dir = scratch_dir() / "sweep-cli";
  std::filesystem::remove_all(dir);
  const std::string whole = (dir / "whole").string(), a = (dir / "a").string(),
                    b = (dir / "b").string(), merged = (dir / "merged").string();
  const Outcome r = mintime("verify --sweep" + grid + " --output '" + whole + "'");
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("6 states: 6 pass"), std::string::npos) << r.out;
  for (const char* file : {"sweep.csv", "collocation_gap.png", "collocation_gap.svg",
                           "closed_loop_gap.png", "closed_loop_gap.svg"})
    EXPECT_TRUE(std::filesystem::exists(dir / "whole" / file)) << file;

  ASSERT_EQ(
      mintime("verify --sweep" + grid + " --shard 1/2 --workers 1 --output '" + a + "'").status, 0);
  ASSERT_EQ(mintime("verify --sweep" + grid + " --shard 2/2 --output '" + b + "'").status, 0);
  EXPECT_FALSE(
      std::filesystem::exists(dir / "a" / "collocation_gap.png"));  // a shard draws nothing
  const Outcome m =
      mintime("merge '" + b + "/sweep.csv' '" + a + "/sweep.csv' --output '" + merged + "' --json");
  ASSERT_EQ(m.status, 0) << m.err;
  const auto summary = nlohmann::json::parse(m.out);
  EXPECT_EQ(summary["verdict"], "pass");
  EXPECT_EQ(summary["states"], 6);
  const std::string expected = read_file(dir / "whole" / "sweep.csv");
  ASSERT_FALSE(expected.empty());
  EXPECT_EQ(read_file(dir / "merged" / "sweep.csv"), expected);
  EXPECT_TRUE(std::filesystem::exists(dir / "merged" / "collocation_gap.svg"));

  const Outcome missing = mintime("merge '" + a + "/sweep.csv' --output '" + merged + "-2'");
  EXPECT_EQ(missing.status, 2);
  EXPECT_NE(missing.err.find("inputs"), std::string::npos) << missing.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "merged-2" / "sweep.csv"));
}

// --shard slurm in array task 1 of --array=0-1 writes what --shard 2/2 writes, byte for byte;
// outside an array task it is bad input naming --shard and the variable it lacks.
TEST(SweepCli, ASlurmArrayTaskSweepsTheSliceItsEnvironmentGives) {
  const auto dir = scratch_dir() / "sweep-slurm";
  std::filesystem::remove_all(dir);
  const std::string task = (dir / "task").string(), shard = (dir / "shard").string();
  const std::string array = "SLURM_ARRAY_TASK_ID=1 SLURM_ARRAY_TASK_MIN=0 SLURM_ARRAY_TASK_MAX=1 SLURM_ARRAY_TASK_COUNT=2";
  ASSERT_EQ(mintime("verify --sweep --no-plot" + grid + " --shard slurm --output '" + task + "'", array).status, 0);
  ASSERT_EQ(mintime("verify --sweep --no-plot" + grid + " --shard 2/2 --output '" + shard + "'").status, 0);
  const std::string expected = read_file(dir / "shard" / "sweep.csv");
  ASSERT_FALSE(expected.empty());
  EXPECT_EQ(read_file(dir / "task" / "sweep.csv"), expected);
  const Outcome outside = mintime("verify --sweep --no-plot" + grid + " --shard slurm --output '" + task + "-2'",
                                  "env -u SLURM_ARRAY_TASK_ID");
  EXPECT_EQ(outside.status, 2) << outside.err;
  EXPECT_NE(outside.err.find("--shard = 'slurm': needs SLURM_ARRAY_TASK_ID"), std::string::npos) << outside.err;
}

TEST(SweepCli, AWrongLawFailsTheSweepNamingTheCheck) {
  const auto dir = scratch_dir() / "sweep-wrong";
  const Outcome r = mintime("verify --sweep --law saturated-pd --no-plot" + grid + " --output '" +
                            dir.string() + "'");
  EXPECT_EQ(r.status, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("time.closed_loop_double_integrator"), std::string::npos) << r.out;
}

TEST(SweepCli, BadSweepOptionsExitTwoNamingTheField) {
  expect_bad_input("verify", {{"--sweep --shard 3/2", "--shard"},
                              {"--sweep --shard x", "--shard"},
                              {"--x1-points 5", "--sweep"},
                              {"--sweep --x1-points 1", "--x1-points"},
                              {"--sweep --x2-min 2 --x2-max 1", "--x2-min"},
                              {"--sweep --x1-max nan", "--x1-max"},
                              // The library's rules under the flags' names (sweep.hpp's fields).
                              {"--sweep --x1-min 3 --x1-max 2", "--x1-min = 3: must be below --x1-max"},
                              {"--sweep --x2-points 1002", "--x2-points = 1002: must be between 2 and 1001"},
                              {"--sweep --state-timeout -1", "--state-timeout = -1"}});
}

}  // namespace
