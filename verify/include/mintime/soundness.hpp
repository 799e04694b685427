#pragma once
// Whether a verification can tell a right law from wrong ones on a problem: the correct law
// must pass and every deliberately wrong one (law_mutants.hpp) must fail, each by named checks.
// docs/verification.md, "Soundness"; docs/examples/03 and 09 run it on their problems.

#include <string>
#include <vector>

#include "mintime/problem_verification.hpp"

namespace mintime {

/// One law's verification as the soundness table shows it.
struct SoundnessRow {
  bool correct = false;  ///< the law that must pass; the others must fail
  ProblemVerification report;
  /// The names of the checks that failed, in report order.
  [[nodiscard]] std::vector<std::string> failed_checks() const;
  /// Pass for the correct law, fail for a wrong one.
  [[nodiscard]] bool as_expected() const {
    return report.verdict == (correct ? CheckStatus::Pass : CheckStatus::Fail);
  }
};

/// verify_problem of `correct`, then of each of `wrong`, on `problem` with `options`.
std::vector<SoundnessRow> soundness_rows(const Problem& problem, const LawUnderTest& correct,
                                         const std::vector<LawUnderTest>& wrong,
                                         const ProblemVerificationOptions& options = {});

/// Every row as expected.
bool sound(const std::vector<SoundnessRow>& rows);

/// A readable table: law, verdict, as expected or not, the failed checks.
std::string format_soundness(const std::vector<SoundnessRow>& rows);

}  // namespace mintime
