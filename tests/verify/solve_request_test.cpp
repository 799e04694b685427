// `mintime solve` as a typed request: one table of options that both front ends are generated
// from, values converted and validated once under the options' names, and the solve it runs.

#include "mintime/solve_request.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <set>
#include <string>

#include "mintime/error.hpp"

namespace mintime {
namespace {

// The InvalidInput `call` throws, rendered with names (not flags); fails the test if none.
template <class Call>
InvalidInput error_of(Call&& call) {
  try {
    call();
  } catch (const InvalidInput& e) {
    return rendered(e, false);
  }
  ADD_FAILURE() << "no InvalidInput";
  return InvalidInput("", "", "");
}

TEST(SolveRequest, EveryOptionHasOneSnakeCaseNameAndADoc) {
  std::set<std::string> names;
  for (const RequestOption<SolveRequest>& o : solve_options()) {
    EXPECT_TRUE(names.insert(o.name).second) << o.name;
    EXPECT_EQ(o.name.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789_"), std::string::npos) << o.name;
    EXPECT_FALSE(o.doc.empty()) << o.name;
    EXPECT_TRUE(o.set) << o.name;
    if (o.kind == OptionKind::Choice) {
      EXPECT_FALSE(o.choices.empty()) << o.name;
    }
  }
  EXPECT_EQ(option_flag("tf_guess"), "--tf-guess");
  EXPECT_EQ(option_flag("theta1_start"), "--theta1-start");
}

TEST(SolveRequest, ValuesAreConvertedByKindAndRefusedByName) {
  SolveRequest r;
  set_solve_option(r, "intervals", OptionValue(std::string("40")));
  set_solve_option(r, "x1", OptionValue(std::string("-pi/3")));
  set_solve_option(r, "tf_guess", OptionValue(std::string("1,0.5")));
  set_solve_option(r, "method", OptionValue(std::string("hermite-simpson")));
  set_solve_option(r, "refine", OptionValue(true));
  EXPECT_EQ(r.intervals, 40);
  EXPECT_DOUBLE_EQ(r.x1, -std::numbers::pi / 3.0);
  EXPECT_EQ(r.tf_guess, (std::vector<double>{1.0, 0.5}));
  EXPECT_EQ(r.method, CollocationMethod::HermiteSimpson);
  EXPECT_TRUE(r.refine);
  EXPECT_EQ(r.given, (std::vector<std::string>{"intervals", "x1", "tf_guess", "method", "refine"}));

  EXPECT_EQ(error_of([&] { set_solve_option(r, "intervals", OptionValue(1.5)); }).field(), "intervals");
  EXPECT_EQ(error_of([&] { set_solve_option(r, "x2", OptionValue(std::nan(""))); }).requirement(), "must be finite");
  EXPECT_EQ(error_of([&] { set_solve_option(r, "refine", OptionValue(std::string("yes"))); }).field(), "refine");
  EXPECT_EQ(error_of([&] { set_solve_option(r, "method", OptionValue(std::string("euler"))); }).field(), "method");
  EXPECT_EQ(error_of([&] { set_solve_option(r, "no_such_option", OptionValue(1LL)); }).field(), "no_such_option");
  EXPECT_EQ(error_of([&] { set_solve_option(r, "max_iterations", OptionValue(1LL << 40)); }).field(),
            "max_iterations");  // beyond an int: refused, not wrapped
}

TEST(SolveRequest, AnOptionOfAnotherProblemIsRefusedNamingBoth) {
  SolveRequest r;
  set_solve_option(r, "tau1_max", OptionValue(20.0));  // an arm-torque option, on the double integrator
  const InvalidInput e = error_of([&] { run_solve(r); });
  EXPECT_EQ(e.field(), "tau1_max");
  EXPECT_EQ(e.requirement(), "does not apply to problem double-integrator");
  // The command line's spelling of the same error.
  try {
    run_solve(r);
  } catch (const InvalidInput& raw) {
    EXPECT_EQ(std::string(rendered(raw, true).what()), "--tau1-max = given: does not apply to --problem double-integrator");
  }
}

TEST(SolveRequest, ALibraryFieldIsReportedUnderItsOption) {
  SolveRequest r;
  set_solve_option(r, "tf_guess", OptionValue(std::vector<double>{1.0, -1.0}));
  EXPECT_EQ(error_of([&] { run_solve(r); }).field(), "tf_guess");
  SolveRequest s;
  set_solve_option(s, "v_min", OptionValue(1.0));  // the double integrator's bounds.lower
  EXPECT_EQ(error_of([&] { run_solve(s); }).field(), "v_min");
}

// From (π, 0) with |u| ≤ 1 the optimum is tf = 2√π, switching once at √π; the trapezoidal
// transcription at N intervals overestimates tf by about T/N², so 2T/N² bounds its error.
TEST(SolveRequest, TheDefaultSolveIsTheDoubleIntegratorsKnownOptimum) {
  SolveRequest r;
  set_solve_option(r, "intervals", OptionValue(100LL));
  const SolveReport report = run_solve(r);
  ASSERT_GE(report.run.best, 0);
  const double exact = 2.0 * std::sqrt(std::numbers::pi);
  EXPECT_NEAR(report.run.result().final_time, exact, 2.0 * exact / (100.0 * 100.0));
  EXPECT_EQ(final_time_guesses(r), (std::vector<double>{1.0}));
  SolveRequest arm;
  set_solve_option(arm, "problem", OptionValue(std::string("arm-torque")));
  EXPECT_EQ(final_time_guesses(arm), (std::vector<double>{1.0, 0.5, 0.25, 2.0}));  // local optima: several starts
}

}  // namespace
}  // namespace mintime
