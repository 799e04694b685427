// Sweeps over the phase plane: the checks hold at generic states (a node on the switch keeps the
// collocation tolerances valid), states on the switching curve, shards that merge into the whole.

#include "mintime/sweep.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "mintime/error.hpp"
#include "mintime/random.hpp"
#include "mintime/sweep_table.hpp"

namespace mintime {
namespace {

TEST(Sweep, EveryCheckPassesAtRandomStatesForTheRightLaw) {
  // With a uniform mesh the switch falls inside an interval and the node-on-switch tolerances fail
  // at 26 to 30 of 30 random states; the aligned mesh must pass them all. Seed 11, printed here.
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

// A Slurm array task's slice, from the variables sbatch --array sets: --array=0-3 makes task 3
// slice 4 of 4, --array=1-7:2 makes task 5 slice 3 of 4; a missing variable, a word, a list
// (1,3,4: COUNT 3 over MIN 1 .. MAX 4) and an ID off the range are refused naming the shard.
TEST(Sweep, ASlurmArrayTaskTakesItsSliceFromItsEnvironment) {
  using Environment = std::map<std::string, std::string>;
  const auto shard = [](const Environment& e) {
    return slurm_array_shard(
        [&e](const char* name) { return e.count(name) ? e.at(name).c_str() : nullptr; }, "shard");
  };
  const Environment range = {{"SLURM_ARRAY_TASK_ID", "3"}, {"SLURM_ARRAY_TASK_MIN", "0"},
                             {"SLURM_ARRAY_TASK_MAX", "3"}, {"SLURM_ARRAY_TASK_COUNT", "4"}};
  EXPECT_EQ(shard(range).index, 4);
  EXPECT_EQ(shard(range).count, 4);
  Environment stepped = {{"SLURM_ARRAY_TASK_ID", "5"}, {"SLURM_ARRAY_TASK_MIN", "1"}, {"SLURM_ARRAY_TASK_MAX", "7"},
                         {"SLURM_ARRAY_TASK_COUNT", "4"}, {"SLURM_ARRAY_TASK_STEP", "2"}};
  EXPECT_EQ(shard(stepped).index, 3);
  EXPECT_EQ(shard(stepped).count, 4);
  Environment missing = range;
  missing.erase("SLURM_ARRAY_TASK_ID");
  Environment word = range;
  word["SLURM_ARRAY_TASK_MIN"] = "one";
  Environment list = {{"SLURM_ARRAY_TASK_ID", "3"}, {"SLURM_ARRAY_TASK_MIN", "1"}, {"SLURM_ARRAY_TASK_MAX", "4"},
                      {"SLURM_ARRAY_TASK_COUNT", "3"}};
  Environment off = stepped;
  off["SLURM_ARRAY_TASK_ID"] = "4";
  for (const auto& [e, says] : std::vector<std::pair<Environment, std::string>>{
           {missing, "needs SLURM_ARRAY_TASK_ID"},
           {word, "SLURM_ARRAY_TASK_MIN = 'one' is not a whole number"},
           {list, "needs an array of the form --array=MIN-MAX[:STEP]"},
           {off, "needs an array of the form --array=MIN-MAX[:STEP]"}}) {
    try {
      (void)shard(e);
      ADD_FAILURE() << says;
    } catch (const InvalidInput& error) {
      EXPECT_EQ(error.field(), "shard");
      EXPECT_NE(error.requirement().find(says), std::string::npos) << error.what();
    }
  }
}

TEST(Sweep, ShardsMergeIntoTheWholeSweepWhateverTheWorkers) {
  const SweepTable whole = sweep_table(run_sweep(small_sweep(paper_law(), {1, 1}, 2)));
  const SweepTable first = sweep_table(run_sweep(small_sweep(paper_law(), {1, 2}, 1)));
  const SweepTable second = sweep_table(run_sweep(small_sweep(paper_law(), {2, 2}, 2)));
  EXPECT_NE(write_sweep_csv(first), write_sweep_csv(whole));
  EXPECT_EQ(write_sweep_csv(merge_sweep_tables({second, first})), write_sweep_csv(whole));
  const SweepSummary s = summarize(whole);
  EXPECT_EQ(s.states, 6u);
  EXPECT_EQ(s.passed, 6u);
  EXPECT_EQ(s.verdict, CheckStatus::Pass);
  EXPECT_LT(s.worst_collocation_gap, 1e-6);  // Hermite–Simpson with a node on the switch

  // A shard left out, a shard given twice, or a shard of another sweep is an error.
  EXPECT_THROW(merge_sweep_tables({first}), InvalidInput);
  EXPECT_THROW(merge_sweep_tables({first, first, second}), InvalidInput);
  const SweepTable other = sweep_table(run_sweep(small_sweep(sign_error_law(), {2, 2}, 2)));
  EXPECT_THROW(merge_sweep_tables({first, other}), InvalidInput);
  EXPECT_EQ(summarize(other).verdict, CheckStatus::Fail);
  EXPECT_EQ(summarize(other).failed, 3u);  // every state of the shard: the sign error never arrives
}

// The CSV is the table's one text form: read back, it is the same table, and written again the
// same bytes -- what `mintime merge` relies on to join shards without re-running them.
TEST(Sweep, ATableReadBackFromItsCsvIsTheSameTable) {
  const SweepTable table = sweep_table(run_sweep(small_sweep(sign_error_law(), {1, 1}, 2)));
  const std::string csv = write_sweep_csv(table);
  const SweepTable back = parse_sweep_csv(csv, "input 1");
  EXPECT_EQ(write_sweep_csv(back), csv);
  ASSERT_EQ(back.rows.size(), table.rows.size());
  for (std::size_t k = 0; k < table.rows.size(); ++k) {
    const SweepTableRow &a = table.rows[k], &b = back.rows[k];
    EXPECT_EQ(a.index, b.index);
    EXPECT_EQ(a.verdict, b.verdict);
    EXPECT_EQ(a.failed_checks, b.failed_checks);
    ASSERT_EQ(a.figures.size(), b.figures.size());
    for (std::size_t f = 0; f < a.figures.size(); ++f)
      EXPECT_TRUE(a.figures[f] == b.figures[f] || (std::isnan(a.figures[f]) && std::isnan(b.figures[f])));
    ASSERT_EQ(a.checks.size(), b.checks.size());
    for (std::size_t c = 0; c < a.checks.size(); ++c) {
      ASSERT_EQ(a.checks[c].has_value(), b.checks[c].has_value());
      if (!a.checks[c]) continue;
      EXPECT_EQ(a.checks[c]->status, b.checks[c]->status);
      EXPECT_TRUE(a.checks[c]->value == b.checks[c]->value || (std::isnan(a.checks[c]->value) && std::isnan(b.checks[c]->value)));
    }
  }
  // The summary of the table and of the table read back: one verdict, whichever.
  EXPECT_EQ(summarize(back).verdict, CheckStatus::Fail);
  EXPECT_EQ(summarize(back).failed_checks, summarize(table).failed_checks);
}

TEST(Sweep, ACsvFieldThatIsNotANumberIsRefusedWithItsLine) {
  const std::string csv = write_sweep_csv(sweep_table(run_sweep(small_sweep(paper_law(), {1, 1}, 2))));
  // The closed-form time of the first row (its sixth field) as the text "nan", which no sweep writes.
  const std::size_t row = csv.find('\n', csv.find('\n') + 1) + 1;
  std::size_t field = row;
  for (int k = 0; k < 5; ++k) field = csv.find(',', field) + 1;
  std::string edited = csv;
  edited.replace(field, csv.find(',', field) - field, "nan");
  try {
    parse_sweep_csv(edited, "input 2");
    ADD_FAILURE() << "a nan was read as a number";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("input 2 line 3"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("closed_form_time"), std::string::npos) << e.what();
  }
}

TEST(Sweep, TheVerdictOverStatesTreatsNothingVerifiedAsUnverified) {
  EXPECT_EQ(sweep_verdict(5, 0, 0), CheckStatus::Pass);
  EXPECT_EQ(sweep_verdict(5, 1, 2), CheckStatus::Fail);
  EXPECT_EQ(sweep_verdict(5, 0, 1), CheckStatus::Unverified);
  EXPECT_EQ(sweep_verdict(0, 0, 0), CheckStatus::Unverified);  // no state, or only the target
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
