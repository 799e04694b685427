#include <algorithm>
#include <cmath>
#include <limits>

#include "mintime/random.hpp"
#include "problem_checks.hpp"

namespace mintime::detail {

namespace {

// Whether coverage state a is listed before b: failures first, then unverified states, then
// passes; within each, the larger gap beyond the tolerance first (a gap that is NaN last).
bool listed_before(const CoverageState& a, const CoverageState& b) {
  const auto rank = [](CheckStatus s) { return s == CheckStatus::Fail ? 0 : s == CheckStatus::Unverified ? 1 : 2; };
  if (rank(a.status) != rank(b.status)) return rank(a.status) < rank(b.status);
  const double excess_a = a.gap - a.tolerance, excess_b = b.gap - b.tolerance;
  if (std::isnan(excess_b)) return !std::isnan(excess_a);
  return excess_a > excess_b;
}

}  // namespace

void add_coverage_check(const Problem& problem, const LawUnderTest& law, const ProblemVerificationOptions& o,
                        std::vector<Check>& checks, std::vector<CoverageState>& states) {
  if (o.sample_lower.size() == 0 || o.coverage_samples == 0) return;
  // Hermite–Simpson and the refinement only: the trapezoidal sequence of x0 is not repeated.
  OptimumSearchOptions search = o.optimum;
  search.trapezoidal_meshes.clear();
  RandomEngine engine(o.seed);
  int failed = 0, unverified = 0, run = 0;
  double worst_excess = -std::numeric_limits<double>::infinity(), worst_gap = 0.0, worst_tolerance = 0.0;
  std::string worst;
  for (int k = 0; k < o.coverage_samples; ++k) {
    Eigen::VectorXd x0(o.sample_lower.size());
    for (Eigen::Index i = 0; i < x0.size(); ++i) x0(i) = uniform(engine, o.sample_lower(i), o.sample_upper(i));
    const Problem at = starting_at(problem, x0);
    if (is_target(at.bounds, x0)) continue;
    ++run;
    const StateOutcome s = run_state(at, law, o, search, nullptr);
    states.push_back({x0, s.run.arrival, s.optimum.arrival, s.gap.gap, s.gap_tolerance, s.gap.status, s.gap.detail});
    failed += s.gap.status == CheckStatus::Fail ? 1 : 0;
    unverified += s.gap.status == CheckStatus::Unverified ? 1 : 0;
    // The worst state: a failure first, then the largest gap beyond its tolerance.
    const double excess = s.gap.status == CheckStatus::Fail ? std::numeric_limits<double>::infinity()
                          : std::isnan(s.gap.gap)           ? -std::numeric_limits<double>::infinity()
                                                            : s.gap.gap - s.gap_tolerance;
    if (worst.empty() || excess > worst_excess) {
      worst_excess = excess;
      worst_gap = s.gap.gap;
      worst_tolerance = s.gap_tolerance;
      worst = "x0 = " + format_state(x0) + ": " + s.gap.detail;
    }
  }
  std::stable_sort(states.begin(), states.end(), listed_before);
  const CheckStatus status = failed > 0 ? CheckStatus::Fail : unverified > 0 ? CheckStatus::Unverified : CheckStatus::Pass;
  std::string detail = std::to_string(run) + " states from seed " + std::to_string(o.seed) + " uniform over the box (" +
                       std::to_string(failed) + " late, " + std::to_string(unverified) + " unverified)";
  if (run == 0) {
    checks.push_back(
        unverified_check(Verifier::General, "coverage.closed_loop", 0.0, detail + ": every state was the target"));
    return;
  }
  checks.push_back(catalog_check(Verifier::General, "coverage.closed_loop", status, worst_gap, worst_tolerance,
                                 detail + "; worst " + worst));
}

}  // namespace mintime::detail
