// Sweeps over the phase plane: the checks hold at generic states (a node on the switch keeps the
// collocation tolerances valid), states on the switching curve, shards that merge into the whole.

#include "mintime/sweep.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "mintime/error.hpp"
#include "mintime/random.hpp"

namespace mintime {
namespace {

TEST(Sweep, EveryCheckPassesAtRandomStatesForTheRightLaw) {
  // The blocker of the first session: with a uniform mesh the switch falls inside an interval and
  // the node-on-switch tolerances failed at 26 to 30 of 30 random states. Seed 11, printed here.
  RandomEngine engine(11);
  const VerificationOptions o;
  for (int k = 0; k < 12; ++k) {
    const Eigen::Vector2d x0{uniform(engine, -4.0, 4.0), uniform(engine, -2.0, 2.0)};
    for (const Check& c : verify_state(x0, o))
      EXPECT_EQ(c.status, CheckStatus::Pass)
          << "seed 11, state " << k << " x0 = " << x0.transpose() << ": " << c.name << " "
          << c.value << " tol " << c.tolerance << " " << c.detail;
  }
}

TEST(Sweep, AStateOnTheSwitchingCurveHasOneArcAndPasses) {
  // (−2, 2) with |u| ≤ 1: x1 = −x2|x2|/2, so u = −1 brings it to rest at the origin in T = 2 s.
  const VerificationOptions o;
  const std::vector<Check> checks = verify_state(Eigen::Vector2d(-2.0, 2.0), o);
  for (const Check& c : checks) EXPECT_EQ(c.status, CheckStatus::Pass) << c.name << " " << c.detail;
  bool collocation = false;
  for (const Check& c : checks)
    if (c.name == "switch.collocation") {
      collocation = true;
      EXPECT_EQ(c.value, 0.0);  // no switch of u
    }
  EXPECT_TRUE(collocation);
  EXPECT_THROW(verify_state(Eigen::Vector2d::Zero(), o), InvalidInput);
}

TEST(Sweep, ShardsParseAndCoverTheGridOnce) {
  EXPECT_EQ(parse_shard("2/5").index, 2);
  EXPECT_EQ(parse_shard("2/5").count, 5);
  for (const char* bad : {"0/2", "3/2", "1/0", "1", "a/b", "1/2/3", "-1/2", "1/2x"}) {
    try {
      parse_shard(bad);
      FAIL() << bad;
    } catch (const InvalidInput& e) {
      EXPECT_EQ(e.field(), "--shard") << bad;
    }
  }
  const SweepGrid g{-1.0, 1.0, 3, 0.0, 2.0, 5};
  const std::vector<Eigen::Vector2d> states = sweep_states(g);
  ASSERT_EQ(states.size(), 15u);
  EXPECT_EQ(states.front(), Eigen::Vector2d(-1.0, 0.0));
  EXPECT_EQ(states[1], Eigen::Vector2d(0.0, 0.0));  // x1 fastest
  EXPECT_EQ(states.back(), Eigen::Vector2d(1.0, 2.0));
}

LawUnderTest paper_law() { return joint_law_under_test("switching-curve", make_switching_curve_law({})); }
LawUnderTest sign_error_law() { return joint_law_under_test("sign-error", make_sign_error_law({})); }

SweepOptions small_sweep(const LawUnderTest& law, Shard shard, unsigned workers) {
  SweepOptions s;
  s.verification.law = law;
  s.grid = {-3.0, 3.0, 3, -1.5, 1.5, 2};  // six states, none the origin
  s.shard = shard;
  s.workers = workers;
  return s;
}

TEST(Sweep, ShardsMergeIntoTheWholeSweepWhateverTheWorkers) {
  const std::string whole = sweep_csv(run_sweep(small_sweep(paper_law(), {1, 1}, 2)));
  const std::string first = sweep_csv(run_sweep(small_sweep(paper_law(), {1, 2}, 1)));
  const std::string second = sweep_csv(run_sweep(small_sweep(paper_law(), {2, 2}, 2)));
  EXPECT_NE(first, whole);
  EXPECT_EQ(merge_sweep_csv({second, first}), whole);
  const SweepSummary s = summarize_sweep_csv(whole);
  EXPECT_EQ(s.states, 6u);
  EXPECT_EQ(s.passed, 6u);
  EXPECT_EQ(s.verdict, CheckStatus::Pass);
  EXPECT_LT(s.worst_collocation_gap, 1e-6);  // Hermite–Simpson with a node on the switch

  // A shard left out, a shard given twice, or a shard of another sweep is an error.
  EXPECT_THROW(merge_sweep_csv({first}), InvalidInput);
  EXPECT_THROW(merge_sweep_csv({first, first, second}), InvalidInput);
  const std::string other = sweep_csv(run_sweep(small_sweep(sign_error_law(), {2, 2}, 2)));
  EXPECT_THROW(merge_sweep_csv({first, other}), InvalidInput);
  EXPECT_EQ(summarize_sweep_csv(other).verdict, CheckStatus::Fail);
}

TEST(Sweep, BadOptionsNameTheField) {
  SweepOptions s = small_sweep(paper_law(), {1, 1}, 1);
  s.grid.x1_min = std::nan("");
  EXPECT_THROW(run_sweep(s), InvalidInput);
  s = small_sweep(paper_law(), {3, 2}, 1);
  EXPECT_THROW(run_sweep(s), InvalidInput);
  s = small_sweep(LawUnderTest{"no-factory", {}, {}}, {1, 1}, 1);
  EXPECT_THROW(run_sweep(s), InvalidInput);
  // A law for another problem: 3 states.
  s = small_sweep(LawUnderTest{"three-states", [] {
                    struct Three final : ControlLaw {
                      int state_count() const override { return 3; }
                      int control_count() const override { return 1; }
                      void evaluate(double, Eigen::Ref<const Eigen::VectorXd>, Eigen::Ref<Eigen::VectorXd> u) override { u(0) = 0.0; }
                    };
                    return std::unique_ptr<ControlLaw>(std::make_unique<Three>());
                  }, {}},
                  {1, 1}, 1);
  try {
    run_sweep(s);
    FAIL() << "accepted a law with 3 states";
  } catch (const InvalidInput& e) {
    EXPECT_EQ(e.field(), "law");
  }
  s = small_sweep(paper_law(), {1, 1}, 1);
  s.grid.x2_points = 1;
  try {
    run_sweep(s);
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_EQ(e.field(), "x2_points");
  }
}

}  // namespace
}  // namespace mintime
