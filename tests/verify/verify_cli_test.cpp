// `mintime verify` end to end: exit statuses, JSON, wrong laws named in the failure.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli_runner.hpp"

namespace {

using mintime::testing::mintime;
using mintime::testing::Outcome;
using mintime::testing::read_file;
using mintime::testing::scratch_dir;

TEST(VerifyCli, PaperCasePassesAndJsonListsEveryCheck) {
  const Outcome r = mintime("verify --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["verdict"], "pass");
  ASSERT_GE(j["checks"].size(), 16u);
  for (const auto& c : j["checks"]) {
    for (const char* field : {"name", "status", "value", "tolerance"}) EXPECT_TRUE(c.contains(field)) << field;
    EXPECT_EQ(c["status"], "pass") << c["name"];
  }
  EXPECT_TRUE(j.contains("seed"));
  EXPECT_TRUE(j["software"].contains("mintime"));
}

TEST(VerifyCli, WrongLawsExitOneNamingTheFailedCheck) {
  for (const char* law : {"scaled-curve", "sign-error", "saturated-pd"}) {
    const Outcome r = mintime(std::string("verify --no-torque-budget --law ") + law);
    EXPECT_EQ(r.status, 1) << law;
    EXPECT_NE(r.err.find("time.closed_loop_double_integrator"), std::string::npos) << law << ": " << r.err;
    EXPECT_NE(r.out.find("verdict: fail"), std::string::npos) << law;
  }
}

TEST(VerifyCli, MarkdownReport) {
  const auto path = std::filesystem::temp_directory_path() / ("mintime-verify-report-" + std::to_string(::getpid()) + ".md");
  const Outcome r = mintime("verify --report '" + path.string() + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string text = read_file(path);
  EXPECT_EQ(text.rfind("# mintime verify: pass", 0), 0u);
  EXPECT_NE(text.find("`pontryagin.collocation_hamiltonian_zero` | pass"), std::string::npos);
  std::filesystem::remove(path);
}

TEST(VerifyCli, BadInputExitsTwo) {
  for (const char* arguments : {"--law nope", "--meshes 50,75", "--m1 -2", "--closed-loop-step 0", "--v-max nan"}) {
    const Outcome r = mintime(std::string("verify ") + arguments);
    EXPECT_EQ(r.status, 2) << arguments << "\n" << r.err;
  }
}

}  // namespace
