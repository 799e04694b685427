// The soundness table of docs/verification.md, row by row through the command line at default
// options: on each built-in problem the correct law passes (exit status 0), and each of the five
// kinds of wrong law (`--mutant`) fails (exit status 1) naming a check that catches it. On the
// torque-limited arm, whose optimal feedback nobody has written down, the correct law is the
// optimum played back (`--law optimal-replay`); mintime's joint laws are time-optimal for
// acceleration bounds, not for torque limits, and fail there.

#include <gtest/gtest.h>

#include <cctype>
#include <string>

#include "cli_runner.hpp"

namespace {

using mintime::testing::mintime;
using mintime::testing::Outcome;

struct Row {
  const char* problem;  // the arguments that choose the problem and its law
  const char* mutant;
  const char* caught_by;  // a check that must be named failed; empty: the law must pass
};

const Row rows[] = {
    {"--no-torque-budget", "none", ""},
    {"--no-torque-budget", "bound-high", "time.closed_loop_double_integrator (joint 1)"},
    {"--no-torque-budget", "bound-low", "time.closed_loop_double_integrator (joint 1)"},
    {"--no-torque-budget", "flipped-moving-away", "coverage.closed_loop_double_integrator"},
    {"--no-torque-budget", "slow-near-target", "time.closed_loop_double_integrator (joint 1)"},
    {"--no-torque-budget", "sign-error", "closed_loop.arrives (joint 1)"},
    {"--problem double-integrator", "none", ""},
    {"--problem double-integrator", "bound-high", "gap.arrival"},
    {"--problem double-integrator", "bound-low", "gap.arrival"},
    {"--problem double-integrator", "flipped-moving-away", "coverage.closed_loop"},
    {"--problem double-integrator", "slow-near-target", "gap.arrival"},
    {"--problem double-integrator", "sign-error", "closed_loop.arrives"},
    {"--problem double-integrator --v-min -2 --v-max 1", "none", ""},
    {"--problem double-integrator --v-min -2 --v-max 1", "bound-high", "gap.arrival"},
    {"--problem double-integrator --v-min -2 --v-max 1", "bound-low", "gap.arrival"},
    {"--problem double-integrator --v-min -2 --v-max 1", "flipped-moving-away", "coverage.closed_loop"},
    {"--problem double-integrator --v-min -2 --v-max 1", "slow-near-target", "gap.arrival"},
    {"--problem double-integrator --v-min -2 --v-max 1", "sign-error", "closed_loop.arrives"},
    {"--problem arm-torque --law optimal-replay", "none", ""},
    {"--problem arm-torque --law optimal-replay", "bound-high", "closed_loop.control_bounds"},
    {"--problem arm-torque --law optimal-replay", "bound-low", "gap.arrival"},
    {"--problem arm-torque --law optimal-replay", "flipped-moving-away", "closed_loop.arrives"},
    {"--problem arm-torque --law optimal-replay", "slow-near-target", "coverage.closed_loop"},
    {"--problem arm-torque --law optimal-replay", "sign-error", "closed_loop.arrives"},
    {"--problem arm-torque", "none", "gap.arrival"},
};

class Soundness : public ::testing::TestWithParam<Row> {};

TEST_P(Soundness, TheCorrectLawPassesAndEachWrongOneFailsByItsCheck) {
  const Row& row = GetParam();
  const Outcome r = mintime(std::string("verify ") + row.problem + " --mutant " + row.mutant);
  const std::string caught_by = row.caught_by;
  if (caught_by.empty()) {
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("verdict: pass"), std::string::npos) << r.out;
    return;
  }
  EXPECT_EQ(r.status, 1) << r.err;
  const std::string::size_type failed = r.err.find("verification failed:");
  ASSERT_NE(failed, std::string::npos) << r.err;
  std::string named = r.err.substr(failed) + " ";
  for (char& c : named) c = c == '\n' ? ' ' : c;
  EXPECT_NE(named.find(" " + caught_by + " "), std::string::npos) << r.err;
}

// "problem_double_integrator_v_min_2_v_max_1_bound_high" for the row's arguments.
std::string row_name(const ::testing::TestParamInfo<Row>& info) {
  std::string name = std::string(info.param.problem) + "_" + info.param.mutant;
  std::string out;
  for (const char c : name)
    if (std::isalnum(static_cast<unsigned char>(c))) out += c;
    else if (!out.empty() && out.back() != '_') out += '_';
  return out;
}

INSTANTIATE_TEST_SUITE_P(VerifyCli, Soundness, ::testing::ValuesIn(rows), row_name);

}  // namespace
