#pragma once
// The general verifier's checks, one kind per file: closed_loop_checks.cpp, optimum_checks.cpp (the
// optimum and the gap's judgement), claimed_value_checks.cpp (the claimed time-to-go's, which the
// paper's case makes too), coverage_checks.cpp. Private to verify/.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "check_text.hpp"
#include "mintime/check.hpp"
#include "mintime/error.hpp"
#include "mintime/closed_loop.hpp"
#include "mintime/optimum_search.hpp"
#include "mintime/problem_verification.hpp"

namespace mintime::detail {

/// The optimum as the checks use it: its time, how well that is known, and whether it is trusted.
struct OptimumEstimate {
  double time = 0.0;            ///< NaN when no method converged
  double error = 0.0;           ///< bound on |time − the optimum of this structure|
  bool trusted = false;         ///< certified, and the independent method agrees
  int switches = 0;             ///< over every control
  std::optional<double> arrival;  ///< its first sample in the arrival band
  std::string source;           ///< "refined" or "Hermite-Simpson N = …"
};

/// The run, its horizon and its two checks: closed_loop.arrives, closed_loop.control_bounds.
void add_closed_loop_checks(const ClosedLoopRun& run, const Problem& problem, double horizon,
                            std::vector<Check>& checks);

/// The estimate from both methods, with optimum.refined and (with a trapezoidal sequence)
/// optimum.trapezoidal_agrees and optimum.hermite_simpson_agrees; `band` and `sample_period`
/// give the optimum's arrival as the closed loop sees it.
OptimumEstimate add_optimum_checks(const OptimumSearch& search, const Problem& problem, const Eigen::VectorXd& band,
                                   double sample_period, std::vector<Check>& checks);

/// Pontryagin's conditions on the refined optimum (its certificate): pass, or unverified (a
/// condition the optimum found does not meet says nothing against the law).
void add_pontryagin_checks(const OptimumSearch& search, std::vector<Check>& checks);

/// (s + 1 + ρ)·Ts: docs/verification.md, "The gap".
double derived_gap_tolerance(const Problem& problem, int switches, double sample_period);

/// How the law's arrival compares with the optimum's: fail when measurably late, unverified when
/// earlier than the optimum found (a local optimum) or when the optimum is not trusted.
struct GapOutcome {
  CheckStatus status;
  double gap;  ///< law − optimum arrival; +∞ when the law never arrives, NaN without an optimum
  std::string detail;
};
GapOutcome judge_gap(const std::optional<double>& law_arrival, const OptimumEstimate& optimum, double tolerance);

/// hjb.claimed_value_at_target: the claimed V at `target`, for either verifier.
Check claimed_value_at_target_check(Verifier verifier, const LawUnderTest& law, const Eigen::VectorXd& target);

/// hjb.claimed_value and hjb.law_attains_claimed_minimum of the law's claimed V over `states` of
/// `problem` (`which` says what they are), for either verifier; unverified without a bounded
/// control box or a state where V is defined.
void add_claimed_hjb_checks(Verifier verifier, const Problem& problem, const LawUnderTest& law,
                            const std::vector<Eigen::VectorXd>& states, const std::string& which,
                            std::vector<Check>& checks);

/// The claimed time-to-go's checks of the general verifier, when the law claims one.
void add_claimed_value_checks(const Problem& problem, const LawUnderTest& law, const OptimumSearch& search,
                              const OptimumEstimate& optimum, const ProblemVerificationOptions& options,
                              std::vector<Check>& checks);

/// One initial state through the optimum search, the closed loop and the gap.
struct StateOutcome {
  OptimumSearch search;
  OptimumEstimate optimum;
  Eigen::VectorXd band;  ///< the arrival band used
  ClosedLoopRun run;
  double horizon = 0.0;
  double gap_tolerance = 0.0;
  GapOutcome gap;
};

/// `problem` (its initial state fixed) under a fresh instance of `law`, the optimum searched with
/// `search`; the optimum's checks, when asked for, into `checks`.
StateOutcome run_state(const Problem& problem, const LawUnderTest& law, const ProblemVerificationOptions& options,
                       const OptimumSearchOptions& search, std::vector<Check>* checks);

/// coverage.closed_loop over the seeded sample of initial states, unless there are none, in
/// options.workers processes, each state's Hermite–Simpson starting from `nominal` (x0's, when it
/// converged); each state into `states`, failing first.
void add_coverage_check(const Problem& problem, const LawUnderTest& law, const ProblemVerificationOptions& options,
                        const SolveResult& nominal, std::vector<Check>& checks, std::vector<CoverageState>& states);

/// The fixed initial state; InvalidInput naming problem.bounds.initial[i] for a free component.
Eigen::VectorXd fixed_initial_state(const Problem& problem);

/// Throws InvalidInput (field `problem`) unless the problem is plain minimum time
/// (not_minimum_time): the checks are minimum time's (time, switches, H = 0, HJB of T).
void require_minimum_time(const Problem& problem);

}  // namespace mintime::detail
