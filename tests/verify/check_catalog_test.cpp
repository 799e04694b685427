// The check catalog against what the verifiers report and what the docs say: every check a
// report carries is defined, in the catalog's order, with the catalog's tolerance rule, and
// docs/verification.md carries the catalog's table as `mintime verify --list-checks` prints it.

#include "mintime/check_catalog.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "mintime/double_integrator_problem.hpp"
#include "mintime/joint_laws.hpp"
#include "mintime/problem_verification.hpp"
#include "mintime/verification.hpp"

namespace mintime {
namespace {

// Each name's first appearance, in report order.
std::vector<std::string> first_appearances(const std::vector<Check>& checks) {
  std::vector<std::string> names;
  std::set<std::string> seen;
  for (const Check& c : checks)
    if (seen.insert(c.name).second) names.push_back(c.name);
  return names;
}

// Each check states its catalog row's tolerance rule as its tolerance_source.
void expect_catalog_sources(Verifier verifier, const std::vector<Check>& checks) {
  for (const Check& c : checks) {
    const CheckDefinition* d = find_check_definition(verifier, c.name);
    ASSERT_NE(d, nullptr) << c.name << " is not in the catalog";
    EXPECT_EQ(c.tolerance_source, d->tolerance) << c.name;
  }
}

// Every name is defined for `verifier`, and the names follow the catalog's order.
void expect_defined_in_order(Verifier verifier, const std::vector<std::string>& names) {
  std::size_t last = 0;
  const auto catalog = check_catalog();
  for (const std::string& name : names) {
    const CheckDefinition* d = find_check_definition(verifier, name);
    ASSERT_NE(d, nullptr) << name << " is not in the catalog";
    const auto position = static_cast<std::size_t>(d - catalog.data());
    EXPECT_GE(position, last) << name << " is reported out of the catalog's order";
    last = position;
  }
}

LawUnderTest paper_law_claiming_its_time_to_go() {
  LawUnderTest law = joint_law_under_test("switching-curve", make_switching_curve_law({}));
  law.time_to_go = claimed_time_to_go<2>([](const auto& x) { return time_to_go(x, ControlBounds{}); });
  return law;
}

TEST(CheckCatalog, NamesAreUniquePerVerifier) {
  std::set<std::pair<int, std::string>> seen;
  for (const CheckDefinition& d : check_catalog())
    EXPECT_TRUE(seen.emplace(static_cast<int>(d.verifier), std::string(d.name)).second) << d.name;
}

TEST(CheckCatalog, ThePaperCaseReportIsDefinedInOrder) {
  VerificationOptions o;
  o.law = paper_law_claiming_its_time_to_go();
  const VerificationReport r = verify(o);
  std::vector<Check> all;
  for (const auto& j : r.joints) all.insert(all.end(), j.checks.begin(), j.checks.end());
  expect_defined_in_order(Verifier::PaperCase, first_appearances(all));
  expect_defined_in_order(Verifier::PaperCase, first_appearances(r.shared_checks));
  expect_catalog_sources(Verifier::PaperCase, all);
  expect_catalog_sources(Verifier::PaperCase, r.shared_checks);
}

TEST(CheckCatalog, TheGeneralReportIsDefinedInOrder) {
  DoubleIntegratorProblemOptions po;
  po.start = {-2.0, 0.5};
  po.final_time_guess = 3.0;
  ProblemVerificationOptions o;
  o.sample_lower = Eigen::Vector2d(-4.0, -3.0);
  o.sample_upper = Eigen::Vector2d(4.0, 3.0);
  o.coverage_samples = 2;
  const ProblemVerification r = verify_problem(double_integrator_problem(po), paper_law_claiming_its_time_to_go(), o);
  expect_defined_in_order(Verifier::General, first_appearances(r.checks));
  expect_catalog_sources(Verifier::General, r.checks);
}

TEST(CheckCatalog, ACheckTheCatalogDoesNotDefineCannotBeMade) {
  EXPECT_THROW(judged_check(Verifier::General, "time.closed_loop_arm", true, 0.0, 1.0), std::logic_error);
  EXPECT_THROW(unverified_check(Verifier::PaperCase, "gap.arrival", 1.0, "why"), std::logic_error);
  const Check c = judged_check(Verifier::PaperCase, "time.closed_loop_arm", false, 2.0, 1.0, "detail");
  EXPECT_EQ(c.status, CheckStatus::Fail);
  EXPECT_EQ(c.tolerance_source, find_check_definition(Verifier::PaperCase, "time.closed_loop_arm")->tolerance);
}

TEST(CheckCatalog, AStatusReadBackIsTrustedOnlyWhenSpelledExactly) {
  // A merged record with a status the table lacks cannot pass: it reads back as unverified.
  EXPECT_EQ(parse_check_status("pass"), CheckStatus::Pass);
  EXPECT_EQ(parse_check_status("fail"), CheckStatus::Fail);
  EXPECT_EQ(parse_check_status("unverified"), CheckStatus::Unverified);
  EXPECT_EQ(parse_check_status("Pass"), CheckStatus::Unverified);
  EXPECT_EQ(parse_check_status("pass "), CheckStatus::Unverified);
  EXPECT_EQ(to_string(Verifier::PaperCase), "paper-case");
}

TEST(CheckCatalog, TheDocsCarryTheCatalogsTable) {
  std::ifstream in(std::string(MINTIME_SOURCE_DIR) + "/docs/verification.md");
  ASSERT_TRUE(in) << "docs/verification.md";
  std::stringstream docs;
  docs << in.rdbuf();
  EXPECT_NE(docs.str().find(check_catalog_markdown()), std::string::npos)
      << "docs/verification.md lacks the current catalog: paste `mintime verify --list-checks` into it";
}

}  // namespace
}  // namespace mintime
