// `mintime verify --law-library FILE.so`: laws compiled from C against mintime/law_abi.h
// (tests/verify/laws/), loaded and verified as the built-in laws are.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "cli_runner.hpp"

namespace {

using mintime::testing::mintime;
using mintime::testing::Outcome;

std::string law(const std::string& name) { return std::string("--law-library '") + MINTIME_TEST_LAWS + "/" + name + ".so'"; }

TEST(LawLibraryCli, ThePapersLawInCPassesAsTheBuiltInOneDoes) {
  const Outcome r = mintime("verify --json " + law("switching_curve_law"));
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["verdict"], "pass");
  EXPECT_EQ(j["law"].get<std::string>().rfind("library:", 0), 0u) << j["law"];
  // The built-in law (22)'s checks with the same values, and the four of the time-to-go it claims.
  const auto builtin = nlohmann::json::parse(mintime("verify --json").out);
  std::size_t k = 0, claimed = 0;
  for (const auto& c : j["checks"]) {
    if (c["name"].get<std::string>().rfind("hjb.claimed_value", 0) == 0 || c["name"] == "hjb.law_attains_claimed_minimum") {
      EXPECT_EQ(c["status"], "pass") << c["name"];
      ++claimed;
      continue;
    }
    ASSERT_LT(k, builtin["checks"].size());
    EXPECT_EQ(c["name"], builtin["checks"][k]["name"]);
    EXPECT_EQ(c["value"], builtin["checks"][k]["value"]) << c["name"];
    ++k;
  }
  EXPECT_EQ(k, builtin["checks"].size());
  EXPECT_EQ(claimed, 4u);
}

TEST(LawLibraryCli, AWrongLawInCFailsByNamedChecks) {
  const Outcome r = mintime("verify " + law("sign_error_law"));
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.err.find("time.closed_loop_double_integrator"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("hjb.law_attains_minimum"), std::string::npos) << r.err;
}

TEST(LawLibraryCli, ALawWithStateGetsAFreshOnePerRunAndJoint) {
  // remembering_law returns an error if one state ever served two runs or both joints.
  const Outcome r = mintime("verify " + law("remembering_law"));
  EXPECT_EQ(r.status, 0) << r.err << r.out;
}

TEST(LawLibraryCli, ANanDuringARunFailsItsChecksNamingIt) {
  const Outcome r = mintime("verify --json --no-torque-budget " + law("nan_law"));
  EXPECT_EQ(r.status, 1) << r.err;
  bool named = false;
  const auto j = nlohmann::json::parse(r.out);
  for (const auto& c : j["checks"])
    if (c["name"] == "time.closed_loop_double_integrator") {
      EXPECT_EQ(c["status"], "fail");
      named = named || c["detail"].get<std::string>().find("nan") != std::string::npos;
    }
  EXPECT_TRUE(named);
}

TEST(LawLibraryCli, ALibraryWithoutTheLawOrNoLibraryAtAllIsBadInput) {
  Outcome r = mintime("verify " + law("no_law_symbol"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--law-library"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("mintime_law"), std::string::npos) << r.err;
  r = mintime("verify --law-library /nonexistent/law.so");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--law-library"), std::string::npos) << r.err;
  r = mintime("verify --law sign-error " + law("switching_curve_law"));  // one law at a time
  EXPECT_EQ(r.status, 2) << r.err;
  // With the arm's joints as two double integrators the law has n = 2, m = 1: a law refusing
  // those sizes at creation is bad input naming mintime_law_create (not exercised by these laws).
}

// A worker stopped mid-sweep (here by the law itself, at the state (4, 2)): the watchdog kills it
// after --state-timeout, reports that state unverified with the reason, and the sweep verifies
// every other state. Before, the parent waited for ever. The budget, 10 s, is far above a state's
// time (tens of ms here; 1 s timed a second state out under the sanitizers on a loaded machine):
// the stopped state costs the test this long for each worker count.
TEST(LawLibraryCli, ASweepWorkerStoppedAtOneStateCostsThatStateOnly) {
  const std::string dir = (mintime::testing::scratch_dir() / "stopped-worker").string();
  for (const char* workers : {"1", "2"}) {
    const Outcome r = mintime("verify --sweep --x1-points 3 --x2-points 3 --no-plot --state-timeout 10 --workers " +
                              std::string(workers) + " --output '" + dir + "' " + law("stopping_law"));
    EXPECT_EQ(r.status, 3) << r.err;  // unverified: a state has no result
    EXPECT_NE(r.out.find("9 states: 7 pass, 0 fail, 1 unverified, 1 skipped"), std::string::npos) << r.out;
    const std::string csv = mintime::testing::read_file(dir + "/sweep.csv");
    const std::size_t row = csv.find("\n8,2,2,4,2,");
    ASSERT_NE(row, std::string::npos) << csv;
    const std::string line = csv.substr(row + 1, csv.find('\n', row + 1) - row - 1);
    EXPECT_NE(line.find(",unverified,"), std::string::npos) << line;
  }
}

}  // namespace
