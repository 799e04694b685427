// `mintime reproduce --noise`: the seed in the report, the figures, Monte Carlo, and bad input.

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

TEST(ReproduceNoiseCli, ReportsTheSeedAndTheObserverAndRepeatsForTheSameSeed) {
  const Outcome a = mintime("reproduce --noise --seed 42 --json");
  ASSERT_EQ(a.status, 0) << a.err;
  const auto report = nlohmann::json::parse(a.out);
  const auto& estimation = report["parameters"]["estimation"];
  EXPECT_TRUE(estimation["enabled"].get<bool>());
  EXPECT_EQ(estimation["noise"]["seed"], 42);
  EXPECT_EQ(estimation["noise"]["distribution"], "uniform");
  EXPECT_NEAR(estimation["noise"]["variance"].get<double>(), 0.03 * 0.03 / 3, 1e-15);
  EXPECT_EQ(estimation["observer"]["kind"], "kalman");
  EXPECT_EQ(report["parameters"]["arrival_tolerance"]["position"], 0.01);
  EXPECT_EQ(a.out, mintime("reproduce --noise --seed 42 --json").out);
  EXPECT_NE(a.out, mintime("reproduce --noise --seed 43 --json").out);
  const Outcome table = mintime("reproduce --noise --seed 42");
  EXPECT_NE(table.out.find("seed 42"), std::string::npos) << table.out;
}

TEST(ReproduceNoiseCli, PlotWritesTheFiguresAsPngAndSvgWithTheirCsv) {
  const auto dir = scratch_dir() / "figures";
  std::filesystem::remove_all(dir);
  const Outcome r = mintime("reproduce --noise --seed 3 --plot '" + dir.string() + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* name :
       {"fig2_end_effector", "fig3_joint1", "fig4_joint2", "fig5_angle_errors", "fig6_torques"}) {
    const std::string png = read_file(dir / (std::string(name) + ".png"));
    ASSERT_GT(png.size(), 1000u) << name;
    EXPECT_EQ(png.substr(1, 3), "PNG") << name;
    const std::string svg = read_file(dir / (std::string(name) + ".svg"));
    EXPECT_NE(svg.find("<svg"), std::string::npos) << name;
    EXPECT_NE(svg.find("seed 3"), std::string::npos) << name;  // the title names the seed
  }
  EXPECT_NE(read_file(dir / "fig3_joint1.svg").find("estimated theta1"), std::string::npos);
  EXPECT_NE(read_file(dir / "fig6_torques.svg").find("torque (N m)"), std::string::npos);
  EXPECT_NE(read_file(dir / "trajectory.csv").find("measured_theta1"), std::string::npos);
  std::size_t files = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 11u);  // no temporary file left behind
}

TEST(ReproduceNoiseCli, RunsPrintStatisticsForTheLawAndTheRemedy) {
  const Outcome r = mintime("reproduce --noise --runs 4 --seed 10 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto report = nlohmann::json::parse(r.out);
  EXPECT_EQ(report["runs"], 4);
  EXPECT_EQ(report["base_seed"], 10);
  EXPECT_EQ(report["seeds"]["last"], 13);
  ASSERT_EQ(report["laws"].size(), 2u);
  EXPECT_EQ(report["laws"][0]["law"], "switching-curve");
  EXPECT_EQ(report["laws"][1]["law"], "ptos");
  for (const auto& law : report["laws"])
    for (const auto& joint : law["joints"])
      for (const char* figure :
           {"arrival_time", "switches_before_arrival", "rms_error_after_arrival"})
        for (const char* field : {"mean", "standard_deviation", "min", "max", "p95"})
          EXPECT_TRUE(joint[figure][field].is_number()) << figure << "." << field;
  const Outcome table = mintime("reproduce --noise --runs 4 --seed 10");
  EXPECT_NE(table.out.find("seeds 10..13"), std::string::npos) << table.out;
  EXPECT_NE(table.out.find("ptos"), std::string::npos);
}

TEST(ReproduceNoiseCli, BadNoiseOptionsExitTwoNamingTheField) {
  expect_bad_input("reproduce",
                   {{"--seed 3", "--noise"}, {"--runs 5", "--noise"},
                    {"--noise --noise-bound -0.03", "--noise-bound"},
                    {"--noise --noise-sigma nan", "--noise-sigma"},
                    {"--noise --noise-distribution none", "--noise-distribution"},
                    {"--noise --noise-distribution cauchy", "--noise-distribution"},
                    {"--noise --observer magic", "--observer"},
                    {"--noise --acceleration-intensity 0", "--acceleration-intensity"},
                    {"--noise --runs 0", "--runs"}, {"--law ptos --ptos-alpha 1.5", "--ptos-alpha"},
                    {"--noise --runs 2 --plot /tmp/x", "--plot"}},
                   /*nothing_on_stdout=*/true);
}

}  // namespace
