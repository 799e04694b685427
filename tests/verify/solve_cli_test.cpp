// `mintime solve` end to end: JSON fields, the issue's figures, solver failure and bad input.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>

#include "cli_runner.hpp"

namespace {

using mintime::testing::expect_bad_input;
using mintime::testing::mintime;
using mintime::testing::Outcome;
using mintime::testing::read_file;
using mintime::testing::scratch_dir;

const double t2_closed = 2.0 * std::sqrt(std::numbers::pi);

TEST(SolveCli, DoubleIntegratorJsonHasTheIssueFields) {
  // From (π, 0): tf = 2√π; trapezoidal at N = 100 within 2T/N², one switch near √π.
  const Outcome r = mintime("solve --problem double-integrator --x1 pi --method trapezoidal --intervals 100 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* field : {"status", "final_time", "iterations", "solve_seconds", "max_violation", "switch_times"})
    EXPECT_TRUE(j.contains(field)) << field;
  EXPECT_EQ(j["status"], "converged");
  EXPECT_NEAR(j["final_time"].get<double>(), t2_closed, 2 * t2_closed / 1e4);
  ASSERT_EQ(j["switch_times"]["u"].size(), 1u);
  EXPECT_NEAR(j["switch_times"]["u"][0].get<double>(), t2_closed / 2, t2_closed / 100);
}

TEST(SolveCli, HermiteSimpsonAtFiftyIntervalsIsWithin1e5) {
  const Outcome r = mintime("solve --x1 pi --method hermite-simpson --intervals 50 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NEAR(nlohmann::json::parse(r.out)["final_time"].get<double>(), t2_closed, 1e-5);
}

TEST(SolveCli, ArmAccelerationJointTwo) {
  const Outcome r = mintime("solve --problem arm-acceleration --joints 2 --method hermite-simpson --intervals 50 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["final_time"].get<double>(), t2_closed, 1e-5);
  EXPECT_EQ(j["switch_times"]["theta2_ddot"].size(), 1u);
}

TEST(SolveCli, InfeasibleExitsThreeNamingIpoptsStatus) {
  // The minimum is 3.545 s; no trajectory reaches the origin by tf_max = 2.
  const Outcome r = mintime("solve --x1 pi --tf-max 2 --json");
  EXPECT_EQ(r.status, 3) << r.err;
  EXPECT_NE(r.err.find("Infeasible_Problem_Detected"), std::string::npos) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["status"], "infeasible");
  EXPECT_EQ(j["solver_status"], "Infeasible_Problem_Detected");
}

TEST(SolveCli, CsvOnlyWhenConverged) {
  const auto good = scratch_dir() / "good.csv", bad = scratch_dir() / "bad.csv";
  ASSERT_EQ(mintime("solve --intervals 20 --csv '" + good.string() + "'").status, 0);
  const std::string text = read_file(good);
  EXPECT_EQ(text.substr(0, text.find('\n')), "kind,t,x1,x2,u,lambda_x1,lambda_x2");
  EXPECT_NE(text.find("\ncostate,"), std::string::npos);
  EXPECT_EQ(mintime("solve --tf-max 2 --csv '" + bad.string() + "'").status, 3);
  EXPECT_FALSE(std::filesystem::exists(bad));
}

TEST(SolveCli, BadInputExitsTwoNamingTheOption) {
  expect_bad_input("solve",
                   {{"--intervals 0", "--intervals"}, {"--tf-guess -1", "--tf-guess"},
                    {"--tf-guess 1,abc", "--tf-guess"}, {"--problem bogus", "--problem"},
                    {"--x1 nan", "--x1"}, {"--v-max 0", "--v-max"},
                    {"--problem arm-torque --tau1-max -5", "--tau1-max"},
                    {"--problem arm-torque --m2 0", "--m2"}, {"--tf-guess 200", "--tf-guess"},
                    {"--mu-oracle fastest", "--mu-oracle"}, {"--linear-solver ma57", "--linear-solver"},
                    {"--ipopt-options /nonexistent/ipopt.opt", "--ipopt-options"}});
}

TEST(SolveCli, IpoptOptionsFileReachesIpopt) {
  // max_iter 0 from the file: the solve stops at its guess and exits 3 (not converged).
  const auto file = scratch_dir() / "ipopt-options.txt";
  std::ofstream(file) << "max_iter 0\n";
  EXPECT_EQ(mintime("solve --intervals 20 --start direct --ipopt-options '" + file.string() + "'").status, 3);
  EXPECT_EQ(mintime("solve --intervals 20 --mu-oracle quality-function").status, 0);
}

TEST(SolveCli, EitherLinearSolverGivesTheSameFinalTime) {
  // The double integrator from (π, 0) at N = 20: the same optimum through MUMPS as through the
  // default multifrontal solver, to the 7 digits the table prints.
  const Outcome ours = mintime("solve --intervals 20");
  const Outcome theirs = mintime("solve --intervals 20 --linear-solver mumps");
  ASSERT_EQ(ours.status, 0) << ours.err;
  ASSERT_EQ(theirs.status, 0) << theirs.err;
  const auto final_time_line = [](const std::string& out) {
    const std::size_t at = out.find("final time");
    return at == std::string::npos ? std::string() : out.substr(at, out.find('\n', at) - at);
  };
  EXPECT_FALSE(final_time_line(ours.out).empty()) << ours.out;
  EXPECT_EQ(final_time_line(ours.out), final_time_line(theirs.out));
}

}  // namespace
