// `mintime verify` as a typed request: its list options read as the command line types them, and
// the options that do not apply to the case asked for are refused by name, before anything runs,
// in the library for both front ends.

#include "mintime/verify_request.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <numbers>
#include <sstream>
#include <string>

#include "flag_names.hpp"
#include "mintime/error.hpp"
#include "mintime/merge_request.hpp"
#include "mintime/reproduce_request.hpp"
#include "mintime/solve_request.hpp"

namespace mintime {
namespace {

// The message of the InvalidInput that run_verify throws for `request`, rendered for the command
// line; "" when it throws none before running (which these tests never let it do).
std::string refusal(const VerifyRequest& request) {
  try {
    run_verify(request);
  } catch (const InvalidInput& e) {
    return rendered(e, true).what();
  }
  return "";
}

TEST(VerifyRequest, ASweepsOptionWithoutSweepIsRefusedNamingBoth) {
  for (const char* name : {"x1_points", "workers", "shard"}) {
    VerifyRequest r;
    set_verify_option(r, name, std::string(name) == "shard" ? OptionValue(std::string("1/2")) : OptionValue(3LL));
    EXPECT_EQ(refusal(r), option_flag(name) + " = given: needs --sweep");
  }
  VerifyRequest r;
  set_verify_option(r, "sweep", OptionValue(true));
  set_verify_option(r, "report", OptionValue(std::string("report.md")));
  EXPECT_EQ(refusal(r), "--report = given: excludes --sweep");
}

TEST(VerifyRequest, OptionsOfOtherProblemsAreRefusedOnEachCase) {
  VerifyRequest paper;
  set_verify_option(paper, "sample_period", OptionValue(0.01));
  EXPECT_EQ(refusal(paper), "--sample-period = given: applies only with --problem other than paper");
  VerifyRequest integrator;
  set_verify_option(integrator, "problem", OptionValue(std::string("double-integrator")));
  set_verify_option(integrator, "tau1_max", OptionValue(10.0));
  EXPECT_EQ(refusal(integrator), "--tau1-max = given: does not apply to --problem double-integrator");
  for (const char* arm_only : {"m1", "g", "theta1_start", "coriolis"}) {  // the double integrator has no arm
    VerifyRequest r;
    set_verify_option(r, "problem", OptionValue(std::string("double-integrator")));
    set_verify_option(r, arm_only,
                      std::string(arm_only) == "coriolis" ? OptionValue(std::string("paper")) : OptionValue(1.0));
    EXPECT_EQ(refusal(r), option_flag(arm_only) + " = given: does not apply to --problem double-integrator");
  }
  VerifyRequest arm;
  set_verify_option(arm, "problem", OptionValue(std::string("arm-torque")));
  set_verify_option(arm, "v_max", OptionValue(2.0));  // the arm's bounds are its torque limits
  EXPECT_EQ(refusal(arm), "--v-max = given: does not apply to --problem arm-torque");
}

TEST(VerifyRequest, ALawOfTheFrontEndsProcessCannotBeSwept) {
  VerifyRequest r;
  r.front_end_law = FrontEndLaw{"python:law", [](int, int) -> LawUnderTest { throw std::logic_error("not made"); }};
  set_verify_option(r, "sweep", OptionValue(true));
  const std::string message = refusal(r);
  EXPECT_EQ(message.rfind("--law = 'python:law': is a law of this process", 0), 0u) << message;
}

TEST(VerifyRequest, MeshesAreWholeNumbersAsTextOrAList) {
  VerifyRequest r;
  set_verify_option(r, "meshes", OptionValue(std::string("25,50")));
  EXPECT_EQ(r.paper.trapezoidal_meshes, (std::vector<int>{25, 50}));
  set_verify_option(r, "meshes", OptionValue(std::vector<double>{40.0, 80.0}));
  EXPECT_EQ(r.paper.trapezoidal_meshes, (std::vector<int>{40, 80}));
  // "1e2" is a hundred, but not digits; 50.5 is no mesh; a trailing comma is a missing item.
  for (const OptionValue& bad : {OptionValue(std::string("50,1e2")), OptionValue(std::vector<double>{50.5}),
                                 OptionValue(std::string("50,")), OptionValue(std::string(""))}) {
    try {
      set_verify_option(r, "meshes", bad);
      ADD_FAILURE() << option_value::shown(bad);
    } catch (const InvalidInput& e) {
      EXPECT_EQ(e.field(), "meshes");
      EXPECT_EQ(e.requirement(), "must be whole numbers separated by commas");
    }
  }
}

TEST(VerifyRequest, TextWithANulIsRefusedNamingTheOption) {
  // A file name or a choice would be cut at the NUL; the request is left as it was.
  VerifyRequest r;
  for (const char* name : {"report", "law", "output"}) {
    try {
      set_verify_option(r, name, OptionValue(std::string("a\0b", 3)));
      ADD_FAILURE() << name;
    } catch (const InvalidInput& e) {
      EXPECT_EQ(e.field(), name);
      EXPECT_EQ(e.value(), "'a\\0b'");
      EXPECT_EQ(e.requirement(), "must not contain a NUL character");
    }
  }
  EXPECT_TRUE(r.report.empty());
  EXPECT_EQ(r.law, "switching-curve");
  EXPECT_TRUE(r.given.empty());
}

TEST(VerifyRequest, TheSampleBoxTakesMultiplesOfPi) {
  VerifyRequest r;
  set_verify_option(r, "sample_lower", OptionValue(std::string("-pi,1")));
  EXPECT_EQ(r.sample_lower, (std::vector<double>{-std::numbers::pi, 1.0}));
  EXPECT_THROW(set_verify_option(r, "sample_upper", OptionValue(std::string("1,"))), InvalidInput);
}

TEST(VerifyRequest, ALibraryFieldIsReportedUnderItsOptionAndMentionsAsReferences) {
  // A field the requirement mentions becomes "{name}", which each front end renders its own way.
  const InvalidInput named = under_option_names(InvalidInput("x1_min", "5", "must be below x1_max"),
                                                {{"x1_min", "x1_min"}, {"x1_max", "x1_max"}});
  EXPECT_EQ(named.field(), "x1_min");
  EXPECT_EQ(std::string(rendered(named, true).what()), "--x1-min = 5: must be below --x1-max");
  EXPECT_EQ(std::string(rendered(named, false).what()), "x1_min = 5: must be below x1_max");
}

TEST(RequestOptions, TheDocsCarryEveryCommandsTable) {
  // docs/options.md is what `mintime COMMAND --list-options` prints, for every command.
  std::ifstream in(std::string(MINTIME_SOURCE_DIR) + "/docs/options.md");
  ASSERT_TRUE(in) << "docs/options.md";
  std::stringstream docs;
  docs << in.rdbuf();
  const std::pair<const char*, std::string> tables[] = {{"solve", options_markdown(solve_options())},
                                                        {"verify", options_markdown(verify_options())},
                                                        {"reproduce", options_markdown(reproduce_options())},
                                                        {"merge", options_markdown(merge_options())}};
  for (const auto& [command, table] : tables)
    EXPECT_NE(docs.str().find("## `mintime " + std::string(command) + "`\n\n" + table), std::string::npos)
        << "docs/options.md lacks the current table of " << command << ": paste `mintime " << command
        << " --list-options` into it";
}

TEST(RequestOptions, AMarkdownRowEscapesPipesAndRendersReferences) {
  EXPECT_EQ(options_markdown_row("tau1_max", OptionKind::Number, {}, "30", "|tau1| bound, with {sweep}"),
            "| `--tau1-max` (`tau1_max`) | number | `30` | \\|tau1\\| bound, with --sweep |\n");
  EXPECT_EQ(options_markdown_row("sweep", OptionKind::Flag, {}, "", "a sweep"),
            "| `--sweep` (`sweep`) | flag | off | a sweep |\n");
}

}  // namespace
}  // namespace mintime
