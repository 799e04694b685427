// The general verifier's sweep: every state of an n-dimensional grid or seeded sample checked
// from x0 alone, the same CSV for any number of workers, the target skipped, and a wrong law
// failing where it is wrong.

#include "mintime/problem_sweep.hpp"

#include <gtest/gtest.h>
#include <signal.h>

#include <cmath>

#include "mintime/check_catalog.hpp"
#include "mintime/double_integrator_problem.hpp"
#include "mintime/error.hpp"
#include "mintime/joint_laws.hpp"
#include "mintime/sweep_table.hpp"

namespace mintime {
namespace {

Problem double_integrator() {
  DoubleIntegratorProblemOptions o;
  o.final_time_guess = 3.0;  // each state's multi-start scales this
  return double_integrator_problem(o);
}

ProblemSweepOptions grid(int points) {
  ProblemSweepOptions o;
  o.verification.sample_lower = Eigen::Vector2d(-4.0, -3.0);
  o.verification.sample_upper = Eigen::Vector2d(4.0, 3.0);
  o.points = points;
  return o;
}

TEST(ProblemSweep, GridStatesInIndexOrderWithX1Fastest) {
  const std::vector<Eigen::VectorXd> s = problem_sweep_states(grid(3), 2);
  ASSERT_EQ(s.size(), 9u);
  EXPECT_EQ(s[0], Eigen::Vector2d(-4.0, -3.0));
  EXPECT_EQ(s[1], Eigen::Vector2d(0.0, -3.0));
  EXPECT_EQ(s[4], Eigen::Vector2d(0.0, 0.0));
  EXPECT_EQ(s[8], Eigen::Vector2d(4.0, 3.0));
  ProblemSweepOptions seeded = grid(3);
  seeded.samples = 5;
  const auto a = problem_sweep_states(seeded, 2), b = problem_sweep_states(seeded, 2);
  ASSERT_EQ(a.size(), 5u);
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k], b[k]);  // seeded: the same draw every time
    EXPECT_TRUE((a[k].array() >= seeded.verification.sample_lower.array()).all() &&
                (a[k].array() <= seeded.verification.sample_upper.array()).all());
  }
}

// The paper's law passes from every state of a 3 x 3 grid but the target, which is skipped; the
// CSV is the same from one worker or two.
TEST(ProblemSweep, PapersLawPassesEverywhereAndWorkersDoNotChangeTheCsv) {
  const LawUnderTest law = joint_law_under_test("switching-curve", make_switching_curve_law({}));
  ProblemSweepOptions o = grid(3);
  o.workers = 1;
  const ProblemSweepReport one = run_problem_sweep(double_integrator(), law, o);
  o.workers = 2;
  const ProblemSweepReport two = run_problem_sweep(double_integrator(), law, o);
  EXPECT_EQ(one.verdict, CheckStatus::Pass);
  ASSERT_EQ(one.rows.size(), 9u);
  EXPECT_TRUE(one.rows[4].skipped);
  for (const ProblemSweepRow& r : one.rows) {
    if (r.skipped) continue;
    EXPECT_EQ(r.verdict, CheckStatus::Pass) << r.index;
    // Against the closed form the refined optimum is exact to its 1e-10.
    EXPECT_NEAR(r.optimum_time, time_to_go(Eigen::Vector2d(r.x0), ControlBounds{}), 1e-10) << r.index;
  }
  EXPECT_EQ(write_sweep_csv(sweep_table(one)), write_sweep_csv(sweep_table(two)));
}

TEST(ProblemSweep, AWrongLawFailsAndNothingVerifiedIsNotAPass) {
  const LawUnderTest wrong = joint_law_under_test("curve-3%-early", make_scaled_curve_law({}, 1.03));
  const ProblemSweepReport r = run_problem_sweep(double_integrator(), wrong, grid(2));
  EXPECT_EQ(r.verdict, CheckStatus::Fail);
  // A shard of the 2 x 2 grid with no state of its own: unverified, not pass.
  ProblemSweepOptions empty = grid(2);
  empty.shard = {5, 5};
  EXPECT_EQ(run_problem_sweep(double_integrator(), wrong, empty).verdict, CheckStatus::Unverified);
}

// A state whose worker stops (here the law stops its own process from (4, 3)): the watchdog
// reports it unverified, with every sweep check and the reason, and the others are verified.
TEST(ProblemSweep, AStateWhoseWorkerStopsIsUnverifiedAndTheOthersPass) {
  const JointLaw curve = make_switching_curve_law({});
  const LawUnderTest stopping = joint_law_under_test("stops at (4, 3)", [curve](const Eigen::Vector2d& x) {
    if (x == Eigen::Vector2d(4.0, 3.0)) ::raise(SIGSTOP);
    return curve(x);
  });
  ProblemSweepOptions o = grid(2);
  o.workers = 2;
  // Far above a state's time (about 0.3 s here, 10 times that under the sanitizers, where 1 s
  // timed every state out): the stopped state costs the test this long.
  o.state_seconds = 15.0;
  const ProblemSweepReport r = run_problem_sweep(double_integrator(), stopping, o);
  EXPECT_EQ(r.verdict, CheckStatus::Unverified);
  ASSERT_EQ(r.rows.size(), 4u);
  for (const ProblemSweepRow& row : r.rows) {
    if (row.x0 != Eigen::Vector2d(4.0, 3.0)) {
      EXPECT_EQ(row.verdict, CheckStatus::Pass) << row.index;
      continue;
    }
    EXPECT_EQ(row.verdict, CheckStatus::Unverified);
    ASSERT_EQ(row.checks.size(), sweep_check_names(Verifier::General).size());
    EXPECT_NE(row.checks[0].detail.find("no result within 15 s"), std::string::npos) << row.checks[0].detail;
  }
  EXPECT_NE(write_sweep_csv(sweep_table(r)).find("unverified"), std::string::npos);
}

TEST(ProblemSweep, RefusesBadOptionsByName) {
  const LawUnderTest law = joint_law_under_test("switching-curve", make_switching_curve_law({}));
  const auto field_of = [&](const ProblemSweepOptions& o) {
    try {
      (void)run_problem_sweep(double_integrator(), law, o);
    } catch (const InvalidInput& e) {
      return e.field();
    }
    return std::string("none");
  };
  ProblemSweepOptions o;
  EXPECT_EQ(field_of(o), "sample_lower");  // a sweep needs its box
  o = grid(1);
  EXPECT_EQ(field_of(o), "points");
  o = grid(3);
  o.shard = {3, 2};
  EXPECT_EQ(field_of(o), "shard");
}

}  // namespace
}  // namespace mintime
