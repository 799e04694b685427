#include "mintime/problem_sweep.hpp"

#include <cmath>
#include <limits>
#include <sstream>

#include "mintime/check_catalog.hpp"
#include "mintime/error.hpp"
#include "mintime/random.hpp"
#include "mintime/sweep_table.hpp"
#include "problem_checks.hpp"
#include "process_pool.hpp"
#include "sweep_budget.hpp"
#include "sweep_state_result.hpp"

namespace mintime {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

using detail::state_budget;
using detail::validate_state_seconds;

// What the worker found at one state.
detail::StateResult state_result(const ProblemVerification& r) {
  return {.checks = r.checks,
          .optimum_time = r.optimum_time,
          .law_arrival = r.law_arrival,
          .optimum_arrival = r.optimum_arrival,
          .gap_tolerance = r.gap_tolerance};
}

}  // namespace

void validate(const ProblemSweepOptions& o, int n) {
  validate(o.verification, n);
  if (o.verification.sample_lower.size() != n)
    throw InvalidInput("sample_lower", std::to_string(o.verification.sample_lower.size()) + " values",
                       "a sweep needs its box: one value per state (" + std::to_string(n) + ")");
  if (o.samples < 0 || o.samples > 1000000)
    throw InvalidInput("samples", std::to_string(o.samples), "must be between 0 and 1000000");
  if (o.samples == 0) {
    if (o.points < 2 || o.points > 1001) throw InvalidInput("points", std::to_string(o.points), "must be between 2 and 1001");
    if (std::pow(static_cast<double>(o.points), n) > 1e6)
      throw InvalidInput("points", std::to_string(o.points),
                         "gives more than 1e6 states in " + std::to_string(n) + " dimensions (use samples)");
  }
  if (o.shard.count < 1 || o.shard.index < 1 || o.shard.index > o.shard.count)
    throw InvalidInput("shard", std::to_string(o.shard.index) + "/" + std::to_string(o.shard.count),
                       "must be K/N with 1 <= K <= N");
  validate_state_seconds(o.state_seconds);
}

std::vector<Eigen::VectorXd> problem_sweep_states(const ProblemSweepOptions& o, int n) {
  const Eigen::VectorXd& lo = o.verification.sample_lower;
  const Eigen::VectorXd& hi = o.verification.sample_upper;
  std::vector<Eigen::VectorXd> states;
  if (o.samples > 0) {
    RandomEngine engine(o.verification.seed ^ 0x5357454550ULL);  // "SWEEP": apart from the coverage stream
    for (int k = 0; k < o.samples; ++k) {
      Eigen::VectorXd x(n);
      for (int i = 0; i < n; ++i) x(i) = uniform(engine, lo(i), hi(i));
      states.push_back(x);
    }
    return states;
  }
  const auto total = static_cast<std::size_t>(std::llround(std::pow(static_cast<double>(o.points), n)));
  for (std::size_t k = 0; k < total; ++k) {
    Eigen::VectorXd x(n);
    std::size_t rest = k;
    for (int i = 0; i < n; ++i, rest /= static_cast<std::size_t>(o.points))
      x(i) = lo(i) + (hi(i) - lo(i)) * static_cast<double>(rest % static_cast<std::size_t>(o.points)) / (o.points - 1);
    states.push_back(x);
  }
  return states;
}

const std::vector<std::string>& problem_sweep_check_names() {
  static const std::vector<std::string> names = sweep_check_names(Verifier::General);
  return names;
}

ProblemSweepReport run_problem_sweep(const Problem& problem, const LawUnderTest& law, const ProblemSweepOptions& o,
                                     const ProgressCallback& progress) {
  validate(problem);
  detail::require_minimum_time(problem);
  const int n = problem.state_count();
  validate(o, n);
  (void)instantiate(law, n, problem.control_count());
  const std::vector<Eigen::VectorXd> states = problem_sweep_states(o, n);
  std::vector<std::size_t> mine;
  for (std::size_t k = 0; k < states.size(); ++k)
    if (static_cast<int>(k % static_cast<std::size_t>(o.shard.count)) == o.shard.index - 1) mine.push_back(k);
  ProblemVerificationOptions per_state = o.verification;
  per_state.coverage_samples = 0;  // the sweep is the coverage
  const std::vector<std::string> results = run_in_processes(
      mine.size(), o.workers,
      [&](std::size_t m) -> std::string {
        const Problem at = starting_at(problem, states[mine[m]]);
        if (is_target(at.bounds, states[mine[m]])) return detail::encode_state_result({.skipped = true});
        return detail::encode_state_result(state_result(verify_problem(at, law, per_state)));
      },
      progress, state_budget(Verifier::General, o.state_seconds));

  ProblemSweepReport report{problem.name, law.name, o, states.size(), {}, CheckStatus::Pass};
  VerdictCounts counts;
  for (std::size_t m = 0; m < mine.size(); ++m) {
    detail::StateResult result = detail::decode_state_result(results[m]);
    ProblemSweepRow row;
    row.index = mine[m];
    row.x0 = states[mine[m]];
    row.skipped = result.skipped;
    row.optimum_time = result.optimum_time;
    row.law_arrival = result.law_arrival;
    row.optimum_arrival = result.optimum_arrival;
    row.gap_tolerance = result.gap_tolerance;
    row.checks = std::move(result.checks);
    const Check* hs = find_check(row.checks, "optimum.hermite_simpson_agrees");
    row.hermite_simpson_time = hs ? row.optimum_time + hs->value : nan;
    row.verdict = row.skipped ? CheckStatus::Pass : verdict_of(row.checks);
    counts.add(row.skipped, row.verdict);
    report.rows.push_back(std::move(row));
  }
  report.verdict = counts.verdict();
  return report;
}

}  // namespace mintime
