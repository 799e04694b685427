#pragma once
// The general verifier: a law under test on any minimum-time Problem, judged against the
// problem's numerical optimum found by two methods (optimum_search.hpp), with a verdict per
// condition: the closed loop, the methods' agreement, the gap between the law's arrival and the
// optimum's, Pontryagin's conditions on the optimum, HJB for a claimed time-to-go, and a seeded
// sample of other initial states. docs/verification.md, "The general verifier".

#include <Eigen/Core>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "mintime/check.hpp"
#include "mintime/closed_loop.hpp"
#include "mintime/control_law.hpp"
#include "mintime/optimum_search.hpp"
#include "mintime/problem.hpp"

namespace mintime {

/// What to run and how finely. The defaults suit a problem with a time scale of seconds.
struct ProblemVerificationOptions {
  ClosedLoopOptions closed_loop;  ///< horizon 0: 3·T* + 1 s; no band: derived_arrival_band
  OptimumSearchOptions optimum;
  /// The largest gap T_law − T* that passes; 0: derived, (s + 1 + ρ)·Ts with s the optimum's
  /// switches and ρ the largest ratio of a control's two bounds (docs/verification.md, "The gap").
  double gap_tolerance = 0.0;
  /// The box of initial states the coverage sample and the HJB states are drawn from; empty:
  /// derived from the problem, the span of the optimum from x0 widened by half of it on each side
  /// within the state bounds (ProblemVerification::options holds the box used).
  Eigen::VectorXd sample_lower, sample_upper;
  /// Seeded initial states run closed loop against their optimum; 0: coverage off (the checks
  /// from x0 only, which the report and its verdict line say).
  int coverage_samples = 64;
  int hjb_samples = 64;      ///< seeded states for the claimed time-to-go's HJB checks
  /// Processes the coverage sample runs in (process_pool.hpp; the report does not depend on
  /// it); 0: one per core; 1: this process, for a law that must not be forked (a Python callable).
  unsigned workers = 0;
  std::uint64_t seed = 1;    ///< of every random draw; reported
};

/// Throws InvalidInput naming the first bad field for a problem with n states.
void validate(const ProblemVerificationOptions& options, int n);

/// One initial state: the law's arrival, the optimum's, and the checks.
/// One state of the coverage sample: where the law started, and how it did against its optimum.
struct CoverageState {
  Eigen::VectorXd x0;
  std::optional<double> law_arrival;      ///< first sample in the arrival band; none: never
  std::optional<double> optimum_arrival;  ///< the optimum's, through the same band
  double gap = 0.0;                       ///< law − optimum arrival; +∞ never arrived, NaN no optimum
  double tolerance = 0.0;                 ///< the gap tolerance at this state
  CheckStatus status = CheckStatus::Unverified;
  std::string reason;                     ///< the gap's judgement
};

struct ProblemVerification {
  std::string problem_name;
  std::string law_name;
  ProblemVerificationOptions options;  ///< as used: the sample box derived when none was given
  Eigen::VectorXd initial_state;
  std::optional<double> law_arrival;      ///< first sample in the arrival band
  ClosedLoopTrajectory closed_loop;       ///< the law's run from x0, sample by sample
  double optimum_time = 0.0;              ///< refined tf when certified, else the collocation's; NaN: none
  std::optional<double> optimum_arrival;  ///< the optimum's first sample in the band
  double gap_tolerance = 0.0;             ///< as used
  Eigen::VectorXd arrival_band;           ///< as used
  std::string coverage;                   ///< which states the coverage sample covered, or why none
  /// Every coverage state but the target, failing first, then unverified, then by gap beyond tolerance.
  std::vector<CoverageState> coverage_states;
  std::vector<Check> checks;
  CheckStatus verdict = CheckStatus::Unverified;
};

/// Every check of `law` (n, m as the problem's) on `problem`, whose initial state must be fixed
/// (it is x0); throws InvalidInput for bad options, a free initial state or a law that does not
/// fit, and reports every other outcome as a check.
ProblemVerification verify_problem(const Problem& problem, const LawUnderTest& law,
                                   const ProblemVerificationOptions& options = {});

/// `problem` with its initial state fixed at x0 (and its final-time guess kept).
Problem starting_at(const Problem& problem, const Eigen::VectorXd& x0);

/// `verdict`, the times, the parameters, the seed and the checks (check.hpp's form).
nlohmann::json to_json(const ProblemVerification& report);
/// A readable table, one row per check.
std::string format_table(const ProblemVerification& report);

/// The Markdown report of `verify --report`, with the note of how a built-in law was fitted.
std::string markdown_report(const ProblemVerification& report, const std::string& law_note);

}  // namespace mintime
