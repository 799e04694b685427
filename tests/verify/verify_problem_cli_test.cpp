// `mintime verify --problem NAME`: the general verifier from the command line, on the double
// integrator (the paper's law passes, a wrong one fails) and on the torque-limited arm (the
// paper's feedback-linearized law, fitted to the torque limits, fails its gap against a certified
// optimum); a law compiled from C on each; bad input by name.

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_runner.hpp"

namespace {

using mintime::testing::mintime;
using mintime::testing::Outcome;

std::string status_of(const nlohmann::json& report, const std::string& name) {
  for (const auto& c : report["checks"])
    if (c["name"] == name) return c["status"];
  return "missing";
}

std::string law(const std::string& name) { return std::string("--law-library '") + MINTIME_TEST_LAWS + "/" + name + ".so'"; }

TEST(VerifyProblemCli, DoubleIntegratorPaperLawPasses) {
  const Outcome r = mintime("verify --problem double-integrator --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["verdict"], "pass");
  EXPECT_EQ(j["problem"], "double-integrator");
  // The paper's joint 1 by default, e0 = −5π/6: T* = 2√(5π/6), to the refinement's 1e-10.
  EXPECT_NEAR(j["optimum_time"].get<double>(), 2.0 * std::sqrt(5.0 * M_PI / 6.0), 1e-10);
  for (const char* name : {"gap.arrival", "optimum.refined", "optimum.trapezoidal_agrees", "coverage.closed_loop",
                           "pontryagin.minimum_condition"})
    EXPECT_EQ(status_of(j, name), "pass") << name;
}

TEST(VerifyProblemCli, TheMarkdownReportTablesEveryCoverageStateFailingFirst) {
  // The law flipped where the state moves away from the target fails at coverage states only.
  const std::string path = (mintime::testing::scratch_dir() / "coverage-report.md").string();
  const Outcome r =
      mintime("verify --problem double-integrator --mutant flipped-moving-away --report '" + path + "'");
  ASSERT_EQ(r.status, 1) << r.err;
  const std::string text = mintime::testing::read_file(path);
  const auto table = text.find("\n| status | x0 | law arrives, s");
  ASSERT_NE(table, std::string::npos) << text;
  EXPECT_NE(text.find("## Coverage\n\n64 seeded states over the box (-4, -3) to (4, 3)."), std::string::npos);
  // 64 rows after the header and its rule, failures first.
  std::size_t rows = 0, at = text.find("|---|", table);
  bool passed_seen = false;
  while ((at = text.find("\n| ", at)) != std::string::npos) {
    const std::string status = text.substr(at + 3, text.find(' ', at + 3) - at - 3);
    EXPECT_FALSE(passed_seen && status == "fail") << "a failing state after a passing one";
    passed_seen = passed_seen || status == "pass";
    ++rows;
    ++at;
  }
  EXPECT_EQ(rows, 64u);
  EXPECT_NE(text.find("| fail | "), std::string::npos);
}

TEST(VerifyProblemCli, DoubleIntegratorWrongLawExitsOne) {
  const Outcome r = mintime("verify --problem double-integrator --law scaled-curve --x1 1 --x2 1");
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.err.find("gap.arrival"), std::string::npos) << r.err;
}

TEST(VerifyProblemCli, TorqueLimitedArmStatesBothTimesAndFailsTheGap) {
  const Outcome r = mintime("verify --problem arm-torque --coverage-samples 0 --json");
  EXPECT_EQ(r.status, 1) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["verdict"], "fail");
  EXPECT_EQ(status_of(j, "gap.arrival"), "fail");
  for (const char* name : {"optimum.refined", "pontryagin.hamiltonian_zero", "pontryagin.minimum_condition",
                           "pontryagin.switch_zero", "closed_loop.control_bounds"})
    EXPECT_EQ(status_of(j, name), "pass") << name;
  EXPECT_GT(j["law_arrival"].get<double>(), 2.0 * j["optimum_time"].get<double>());
  EXPECT_NE(j["law_note"].get<std::string>().find("keeps |tau| <= 0.99 tau_max"), std::string::npos);
}

TEST(VerifyProblemCli, CompiledLawsOnTheGeneralPath) {
  // The paper's law in C, with its claimed time-to-go: passes, the HJB checks included.
  Outcome r = mintime("verify --problem double-integrator --json " + law("switching_curve_law"));
  ASSERT_EQ(r.status, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(status_of(j, "hjb.law_attains_claimed_minimum"), "pass");
  EXPECT_EQ(status_of(j, "hjb.claimed_value_is_time_to_go"), "pass");
  // A PD torque law with gravity compensation on the arm (n = 4, m = 2): arrives, but late.
  r = mintime("verify --problem arm-torque --coverage-samples 0 --json " + law("arm_pd_law"));
  EXPECT_EQ(r.status, 1) << r.err;
  j = nlohmann::json::parse(r.out);
  EXPECT_EQ(status_of(j, "closed_loop.arrives"), "pass");
  EXPECT_EQ(status_of(j, "gap.arrival"), "fail");
  // The joint law (n = 2) does not fit the arm's four states.
  r = mintime("verify --problem arm-torque " + law("switching_curve_law"));
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("law"), std::string::npos) << r.err;
}

TEST(VerifyProblemCli, SweepShardsMergeToTheWholeSweep) {
  using mintime::testing::read_file;
  using mintime::testing::scratch_dir;
  const std::string d = scratch_dir().string();
  const std::string sweep = "verify --problem double-integrator --sweep --sweep-points 3 --no-plot";
  Outcome r = mintime(sweep + " --output '" + d + "/whole'");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("9 states: 8 pass, 0 fail, 0 unverified, 1 skipped"), std::string::npos) << r.out;
  ASSERT_EQ(mintime(sweep + " --shard 1/2 --output '" + d + "/s1'").status, 0);
  ASSERT_EQ(mintime(sweep + " --shard 2/2 --output '" + d + "/s2'").status, 0);
  r = mintime("merge --no-plot --output '" + d + "/merged' '" + d + "/s1/sweep.csv' '" + d + "/s2/sweep.csv'");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(read_file(d + "/merged/sweep.csv"), read_file(d + "/whole/sweep.csv"));
  // One shard alone is not the sweep.
  EXPECT_EQ(mintime("merge --no-plot --output '" + d + "/part' '" + d + "/s1/sweep.csv'").status, 2);
  // A wrong law fails somewhere; the arm's fitted law fails from seeded states of its box.
  r = mintime("verify --problem double-integrator --law scaled-curve --sweep --sweep-points 2 --no-plot --output '" +
              d + "/wrong'");
  EXPECT_EQ(r.status, 1) << r.err;
  r = mintime("verify --problem arm-torque --sweep --sweep-samples 2 --no-plot --json --output '" + d + "/arm'");
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["failed_checks"], nlohmann::json::array({"gap.arrival"}));
}

TEST(VerifyProblemCli, BadInputExitsTwoNamingTheOption) {
  mintime::testing::expect_bad_input(
      "verify", {{"--problem arm-torque --hjb-grid 5", "--hjb-grid"},
                 {"--problem double-integrator --sweep-points 5", "--sweep-points"},
                 {"--problem double-integrator --sweep --x1-min -1", "--x1-min"},
                 {"--problem arm-torque --x1 1", "--x1"},
                 {"--problem double-integrator --tau1-max 3", "--tau1-max"},
                 {"--sample-period 0.01", "--sample-period"},
                 {"--sweep --sweep-samples 3", "--sweep-samples"},
                 {"--problem double-integrator --sample-lower 1", "--sample-lower"},
                 {"--problem double-integrator --sample-lower 1,2 --sample-upper 0,3", "--sample-lower"},
                 {"--problem double-integrator --sample-period 0", "--sample-period"},
                 {"--problem double-integrator --gap-tolerance -1", "--gap-tolerance"},
                 {"--problem double-integrator --x1 0 --x2 0", "--x1"},
                 {"--problem double-integrator --meshes 100", "--meshes = 100: needs at least two meshes"},
                 // The library's rule under the flag's name, with the component it concerns.
                 {"--problem double-integrator --meshes 50,101",
                  "--meshes = 101: must be twice the mesh before it (component 2)"},
                 {"--problem double-integrator --sample-lower 0,1 --sample-upper 1,0",
                  "--sample-lower = 1: must be below --sample-upper (component 2)"},
                 {"--problem double-integrator --substeps 0", "--substeps = 0"},
                 {"--problem double-integrator --sweep --sweep-samples 2000000", "--sweep-samples = 2000000"},
                 {"--problem arm-torque --tau1-max 0", "--tau1-max"},
                 {"--problem arm-torque --tau1-max 5", "--tau1-max, --tau2-max"},
                 {"--problem nonsense", "--problem"}});
}

}  // namespace
