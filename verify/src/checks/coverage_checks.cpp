#include <algorithm>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

#include "mintime/random.hpp"
#include "problem_checks.hpp"
#include "process_pool.hpp"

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

// The seeded states of the box, in the order drawn, the target itself left out.
std::vector<Eigen::VectorXd> coverage_sample(const Problem& problem, const ProblemVerificationOptions& o) {
  RandomEngine engine(o.seed);
  std::vector<Eigen::VectorXd> states;
  for (int k = 0; k < o.coverage_samples; ++k) {
    Eigen::VectorXd x0(o.sample_lower.size());
    for (Eigen::Index i = 0; i < x0.size(); ++i) x0(i) = uniform(engine, o.sample_lower(i), o.sample_upper(i));
    if (!is_target(problem.bounds, x0)) states.push_back(x0);
  }
  return states;
}

// What a worker process sends for one state (x0 is the parent's own).
std::string encode_coverage_state(const CoverageState& s) {
  const auto optional = [](const std::optional<double>& v) { return v ? exact_json(*v) : nlohmann::json(nullptr); };
  return nlohmann::json{{"law_arrival", optional(s.law_arrival)},
                        {"optimum_arrival", optional(s.optimum_arrival)},
                        {"gap", exact_json(s.gap)},
                        {"tolerance", exact_json(s.tolerance)},
                        {"status", to_string(s.status)},
                        {"reason", s.reason}}
      .dump();
}

// The state encode_coverage_state wrote; NumericalFailure for any other text.
CoverageState decode_coverage_state(const std::string& text, const Eigen::VectorXd& x0) {
  const std::string what = "a coverage worker's result";
  try {
    const nlohmann::json j = nlohmann::json::parse(text);
    const auto optional = [&](const nlohmann::json& v) {
      return v.is_null() ? std::nullopt : std::optional<double>(exact_number(v, what));
    };
    CoverageState s{x0,
                    optional(j.at("law_arrival")),
                    optional(j.at("optimum_arrival")),
                    exact_number(j.at("gap"), what),
                    exact_number(j.at("tolerance"), what),
                    parse_check_status(j.at("status").get<std::string>()),
                    j.at("reason").get<std::string>()};
    return s;
  } catch (const std::exception& e) {
    throw NumericalFailure(what + " is malformed: " + e.what());
  }
}

// One coverage state: Hermite–Simpson from the nominal state's optimum (a start next to this
// state's own when the two are near), and from the problem's final-time guesses where that
// start leaves the gap unverified (not converged, not certified, or slower than the law).
// Without a nominal optimum, from_nominal is from_guesses: the guesses, once.
CoverageState run_coverage_state(const Problem& at, const LawUnderTest& law, const ProblemVerificationOptions& o,
                                 const OptimumSearchOptions& from_nominal, const OptimumSearchOptions& from_guesses) {
  StateOutcome s = run_state(at, law, o, from_nominal, nullptr);
  if (s.gap.status == CheckStatus::Unverified && !from_nominal.trajectory_starts.empty())
    s = run_state(at, law, o, from_guesses, nullptr);
  return {fixed_initial_state(at), s.run.arrival, s.optimum.arrival, s.gap.gap, s.gap_tolerance, s.gap.status,
          s.gap.detail};
}

}  // namespace

void add_coverage_check(const Problem& problem, const LawUnderTest& law, const ProblemVerificationOptions& o,
                        const SolveResult& nominal, std::vector<Check>& checks, std::vector<CoverageState>& states) {
  if (o.sample_lower.size() == 0 || o.coverage_samples == 0) return;
  // Hermite–Simpson and the refinement only: the trapezoidal sequence of x0 is not repeated.
  OptimumSearchOptions from_guesses = o.optimum;
  from_guesses.trapezoidal_meshes.clear();
  OptimumSearchOptions from_nominal = from_guesses;
  if (nominal.converged())
    from_nominal.trajectory_starts = {{nominal.final_time, nominal.times, nominal.states, nominal.controls}};
  const std::vector<Eigen::VectorXd> sample = coverage_sample(problem, o);
  // A state whose worker dies is unverified with how it died; the others keep their results.
  JobBudget budget;
  budget.lost = [](const LostJob& lost) {
    return encode_coverage_state({{}, std::nullopt, std::nullopt, std::numeric_limits<double>::quiet_NaN(), 0.0, CheckStatus::Unverified,
                                  "no result: its worker process " + lost.how});
  };
  const std::vector<std::string> results = run_in_processes(
      sample.size(), o.workers,
      [&](std::size_t k) {
        return encode_coverage_state(run_coverage_state(starting_at(problem, sample[k]), law, o, from_nominal, from_guesses));
      },
      {}, budget);
  int failed = 0, unverified = 0;
  for (std::size_t k = 0; k < sample.size(); ++k) {
    states.push_back(decode_coverage_state(results[k], sample[k]));
    failed += states.back().status == CheckStatus::Fail ? 1 : 0;
    unverified += states.back().status == CheckStatus::Unverified ? 1 : 0;
  }
  std::stable_sort(states.begin(), states.end(), listed_before);
  const CheckStatus status = failed > 0 ? CheckStatus::Fail : unverified > 0 ? CheckStatus::Unverified : CheckStatus::Pass;
  const std::string detail = std::to_string(sample.size()) + " states from seed " + std::to_string(o.seed) +
                             " uniform over the box (" + std::to_string(failed) + " late, " +
                             std::to_string(unverified) + " unverified)";
  if (sample.empty()) {
    checks.push_back(
        unverified_check(Verifier::General, "coverage.closed_loop", 0.0, detail + ": every state was the target"));
    return;
  }
  const CoverageState& worst = states.front();
  checks.push_back(catalog_check(Verifier::General, "coverage.closed_loop", status, worst.gap, worst.tolerance,
                                 detail + "; worst x0 = " + format_state(worst.x0) + ": " + worst.reason));
}

}  // namespace mintime::detail
