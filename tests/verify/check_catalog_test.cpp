// The check catalog against what the verifiers report and what the docs say: every check a
// report carries is defined, in the catalog's order, with the catalog's tolerance rule, and
// docs/verification.md carries the catalog's table as `mintime verify --list-checks` prints it.

#include "mintime/check_catalog.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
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

// Each check states its catalog row's tolerance rule as its tolerance_source, and where the row
// fixes the tolerance, carries exactly that number.
void expect_catalog_sources(Verifier verifier, const std::vector<Check>& checks) {
  int fixed = 0;
  for (const Check& c : checks) {
    const CheckDefinition* d = find_check_definition(verifier, c.name);
    ASSERT_NE(d, nullptr) << c.name << " is not in the catalog";
    EXPECT_EQ(c.tolerance_source, d->tolerance) << c.name;
    if (std::isnan(d->tolerance_value)) continue;
    EXPECT_EQ(c.tolerance, d->tolerance_value) << c.name;
    ++fixed;
  }
  EXPECT_GT(fixed, 0) << "no check with a fixed tolerance was reported";
}

// The number a rule's text starts with: "1e-8: ...", "1e-6, as ...", "1 + 1e-3: ...".
double leading_number(std::string_view text) {
  const std::string s(text);
  char* end = nullptr;
  double value = std::strtod(s.c_str(), &end);
  if (std::string_view(end).rfind(" + ", 0) == 0) value += std::strtod(end + 3, nullptr);
  return end == s.c_str() ? std::nan("") : value;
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
  // Each joint's general checks are the general verifier's, in its order; its claimed V is the
  // paper's shared checks', made once.
  for (const auto& j : r.joints) {
    ASSERT_FALSE(j.general_checks.empty());
    expect_defined_in_order(Verifier::General, first_appearances(j.general_checks));
    for (const Check& c : j.general_checks) {
      EXPECT_EQ(c.tolerance_source, find_check_definition(Verifier::General, c.name)->tolerance) << c.name;
      EXPECT_NE(c.name.rfind("hjb.", 0), 0u) << c.name;
    }
  }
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

// The number a fixed row holds is the one its rule states, so the text users read in --list-checks,
// the reports and docs/verification.md cannot drift from the number the checks apply.
TEST(CheckCatalog, AFixedToleranceIsTheNumberItsRuleStates) {
  int fixed = 0;
  for (const CheckDefinition& d : check_catalog()) {
    if (std::isnan(d.tolerance_value)) continue;
    EXPECT_EQ(leading_number(d.tolerance), d.tolerance_value) << d.name << ": " << d.tolerance;
    ++fixed;
  }
  EXPECT_EQ(fixed, 17 + 4);  // the paper case's rows and the general verifier's
}

TEST(CheckCatalog, ACheckCannotDepartFromItsRowsFixedTolerance) {
  EXPECT_EQ(catalog_tolerance(Verifier::PaperCase, "refined.time"), 1e-10);
  EXPECT_EQ(catalog_tolerance(Verifier::PaperCase, "torque_budget"), 1.0 + 1e-3);
  EXPECT_THROW(catalog_tolerance(Verifier::PaperCase, "time.closed_loop_arm"), std::logic_error);  // derived per case
  EXPECT_THROW(catalog_tolerance(Verifier::General, "no.such_check"), std::logic_error);
  EXPECT_THROW(judged_check(Verifier::PaperCase, "refined.time", true, 0.0, 1e-9), std::logic_error);
  EXPECT_EQ(unverified_check(Verifier::PaperCase, "refined.time", std::nan(""), "why").tolerance, 1e-10);
  // Derived rows take the tolerance the check computed.
  EXPECT_EQ(judged_check(Verifier::PaperCase, "time.closed_loop_arm", true, 0.0, 0.25).tolerance, 0.25);
  const Check c = fixed_tolerance_check(Verifier::PaperCase, "refined.time", -2e-10);
  EXPECT_EQ(c.status, CheckStatus::Fail);
  EXPECT_EQ(fixed_tolerance_check(Verifier::PaperCase, "refined.time", -1e-10).status, CheckStatus::Pass);
  EXPECT_EQ(fixed_tolerance_check(Verifier::PaperCase, "refined.time", std::nan("")).status, CheckStatus::Fail);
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

TEST(CheckCatalog, ANameBothVerifiersReportIsOneCheck) {
  // One implementation per name: where both verifiers report a check of the same name, it has one
  // tolerance, one rule and one measure (only its scope and its place in a sweep may differ).
  int shared = 0;
  for (const CheckDefinition& paper : check_catalog()) {
    if (paper.verifier != Verifier::PaperCase) continue;
    const CheckDefinition* general = find_check_definition(Verifier::General, paper.name);
    if (general == nullptr) continue;
    ++shared;
    EXPECT_TRUE(std::isnan(paper.tolerance_value) ? std::isnan(general->tolerance_value)
                                                  : paper.tolerance_value == general->tolerance_value)
        << paper.name;
    EXPECT_EQ(paper.tolerance, general->tolerance) << paper.name;
    EXPECT_EQ(paper.measures, general->measures) << paper.name;
  }
  // The claimed time-to-go's three (at the target, its HJB residual, the law's), and law.host.
  EXPECT_EQ(shared, 4);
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
