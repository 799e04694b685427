// `mintime reproduce` end to end: the closed-form switch and arrival figures, bad input, and the CSV.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>
#include <string>

#include "cli_runner.hpp"

namespace {

using mintime::testing::expect_bad_input;
using mintime::testing::mintime;
using mintime::testing::Outcome;
using mintime::testing::read_file;
using mintime::testing::scratch_dir;

TEST(ReproduceCli, JsonReportsThePaperTimes) {
  // The closed form: 2√(5π/6) = 3.23604 s and 2√π = 3.54491 s, switching at half of each.
  // 0.003 s is three sample periods (see ArmSimulation.PaperCaseArrivesAtTheClosedFormTimes).
  const Outcome r = mintime("reproduce --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto report = nlohmann::json::parse(r.out);
  // (√(5π/6) = 1.618022; the 1.61803 written below is within the same 0.003 s.)
  const double arrival[] = {3.23604, 3.54491}, switching[] = {1.61803, 1.77245};
  const double distance[] = {5 * std::numbers::pi / 6, std::numbers::pi};
  ASSERT_EQ(report["joints"].size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    const auto& joint = report["joints"][i];
    EXPECT_NEAR(joint["arrival_time"].get<double>(), arrival[i], 0.003);
    ASSERT_EQ(joint["switch_times"].size(), 1u);
    EXPECT_NEAR(joint["switch_times"][0].get<double>(), switching[i], 0.003);
    EXPECT_NEAR(joint["closed_form_arrival_time"].get<double>(), 2 * std::sqrt(distance[i]), 1e-12);
    EXPECT_NEAR(joint["closed_form_switch_time"].get<double>(), std::sqrt(distance[i]), 1e-12);
    EXPECT_TRUE(joint["paper_arrival_time"].is_number());
  }
  EXPECT_EQ(report["parameters"]["law"], "switching-curve");
  EXPECT_EQ(report["parameters"]["plant"]["coriolis"], "euler-lagrange");
  EXPECT_TRUE(report["software"]["mintime"].is_string());
}

TEST(ReproduceCli, TableIsTheDefault) {
  const Outcome r = mintime("reproduce");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("theta1"), std::string::npos);
  EXPECT_NE(r.out.find("theta2"), std::string::npos);
  EXPECT_NE(r.out.find("3.23604"), std::string::npos);
}

TEST(ReproduceCli, BadParametersExitTwoNamingTheField) {
  expect_bad_input("reproduce",
                   {{"--m1 -1", "--m1"}, {"--m1=-1", "--m1"}, {"--l2 0", "--l2"},
                    {"--theta1-start nan", "--theta1-start"},
                    {"--theta2-target inf", "--theta2-target"},
                    {"--theta1-start abc", "--theta1-start"},
                    {"--sample-period 0", "--sample-period"}, {"--g nan", "--g"},
                    {"--controller-m2 -3", "--controller-m2"},
                    {"--v-min 1", "--v-min"}, {"--law bogus", "--law"},
                    {"--plant-coriolis wrong", "--plant-coriolis"},
                    {"--bogus-option 1", "--bogus-option"},
                    {"--duration 1e9", "duration"}},
                   /*nothing_on_stdout=*/true);
}

TEST(ReproduceCli, BadInputLeavesNoCsv) {
  const auto csv = scratch_dir() / "bad.csv";
  std::filesystem::remove(csv);
  const Outcome r = mintime("reproduce --m2 -1 --csv '" + csv.string() + "'");
  EXPECT_EQ(r.status, 2);
  EXPECT_FALSE(std::filesystem::exists(csv));
}

TEST(ReproduceCli, UnwritableCsvIsAnErrorAndLeavesNothing) {
  const auto csv = scratch_dir() / "missing-folder" / "out.csv";
  const Outcome r = mintime("reproduce --csv '" + csv.string() + "'");
  EXPECT_EQ(r.status, 4) << r.err;
  EXPECT_NE(r.err.find("missing-folder"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(csv.parent_path()));
}

TEST(ReproduceCli, CsvHasEverySample) {
  const auto csv = scratch_dir() / "trajectory.csv";
  const Outcome r = mintime("reproduce --json --csv '" + csv.string() + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto report = nlohmann::json::parse(r.out);
  std::ifstream in(csv);
  std::string header, line, last;
  std::getline(in, header);
  EXPECT_EQ(header,
            "t,theta1,theta2,theta1_dot,theta2_dot,v1,v2,tau1,tau2,x,y,measured_theta1,"
            "measured_theta2,estimated_theta1,estimated_theta2,estimated_theta1_dot,"
            "estimated_theta2_dot,estimated_x,estimated_y,measured_x,measured_y");
  std::size_t rows = 0;
  while (std::getline(in, line)) {
    ++rows;
    last = line;
  }
  // One row per sample: t = 0, Ts, …, duration.
  const double duration = report["parameters"]["duration"].get<double>();
  const double ts = report["parameters"]["sample_period"].get<double>();
  EXPECT_EQ(rows, static_cast<std::size_t>(std::ceil(duration / ts - 1e-9)) + 1);
  // The last row is at the target: θ = (π/2, −π/2), so the end effector is at (1, 1).
  std::stringstream fields(last);
  std::vector<double> values;
  for (std::string cell; std::getline(fields, cell, ',');) values.push_back(std::stod(cell));
  ASSERT_EQ(values.size(), 21u);
  // Without --noise the controller sees the true state: measured and estimated equal it.
  EXPECT_EQ(values[11], values[1]);
  EXPECT_EQ(values[13], values[1]);
  EXPECT_EQ(values[16], values[4]);
  EXPECT_NEAR(values[1], std::numbers::pi / 2, 1e-4);
  EXPECT_NEAR(values[2], -std::numbers::pi / 2, 1e-4);
  EXPECT_NEAR(values[9], 1.0, 2e-4);
  EXPECT_NEAR(values[10], 1.0, 2e-4);
}

TEST(ReproduceCli, HelpAndNoSubcommand) {
  const Outcome help = mintime("reproduce --help");
  EXPECT_EQ(help.status, 0);
  EXPECT_NE(help.out.find("--theta1-start"), std::string::npos);
  const Outcome top = mintime("--help");
  EXPECT_EQ(top.status, 0);
  EXPECT_NE(top.out.find("reproduce"), std::string::npos);
  const Outcome none = mintime("");
  EXPECT_EQ(none.status, 2);
}

TEST(ReproduceCli, UserCaseHasNoPaperValue) {
  const Outcome r = mintime("reproduce --json --theta1-target 0 --theta2-start 0.5");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto report = nlohmann::json::parse(r.out);
  EXPECT_FALSE(report["paper_case"].get<bool>());
  EXPECT_TRUE(report["joints"][0]["paper_arrival_time"].is_null());
  // Joint 1 from −π/3 to 0: T = 2√(π/3).
  EXPECT_NEAR(report["joints"][0]["arrival_time"].get<double>(), 2 * std::sqrt(std::numbers::pi / 3), 0.003);
}

}  // namespace
