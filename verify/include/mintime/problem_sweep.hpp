#pragma once
// `mintime verify --problem NAME --sweep`: the general verifier's checks (problem_verification.hpp)
// from every initial state of an n-dimensional grid or seeded sample of a box, in worker
// processes, sliceable into shards that `mintime merge` joins as it joins the paper's sweeps.

#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "mintime/parallel_for.hpp"
#include "mintime/problem_verification.hpp"
#include "mintime/sweep.hpp"

namespace mintime {

/// What to sweep: the box is verification.sample_lower/upper.
struct ProblemSweepOptions {
  /// Per state: the checks from x0 alone (its coverage_samples are not used).
  ProblemVerificationOptions verification;
  int points = 11;   ///< grid points per state component, ends included (with samples = 0)
  int samples = 0;   ///< > 0: this many seeded states uniform over the box instead of a grid
  Shard shard;
  unsigned workers = 0;  ///< processes; 0: one per core
  /// The watchdog's budget per state (process_pool.hpp, JobBudget): a state without a result
  /// after this long is unverified, and the sweep goes on; 0: no watchdog.
  double state_seconds = 300.0;
};

/// Throws InvalidInput naming the first bad field for a problem with n states.
void validate(const ProblemSweepOptions& options, int n);

/// The states in index order: the grid with x1 varying fastest, or the seeded sample.
std::vector<Eigen::VectorXd> problem_sweep_states(const ProblemSweepOptions& options, int n);

/// One state's outcome; a state that is the target itself is skipped.
struct ProblemSweepRow {
  std::size_t index = 0;
  Eigen::VectorXd x0;
  bool skipped = false;
  double optimum_time = 0.0;              ///< NaN: none found
  std::optional<double> law_arrival, optimum_arrival;
  double hermite_simpson_time = 0.0;      ///< NaN: did not converge
  double gap_tolerance = 0.0;
  std::vector<Check> checks;
  CheckStatus verdict = CheckStatus::Unverified;
};

/// The shard's rows in index order.
struct ProblemSweepReport {
  std::string problem_name, law_name;
  ProblemSweepOptions options;
  std::size_t total_states = 0;  ///< of the whole sweep, every shard
  std::vector<ProblemSweepRow> rows;
  CheckStatus verdict = CheckStatus::Unverified;
};

/// Runs the shard's states (identical results for any number of workers); InvalidInput for bad
/// options, a problem whose initial state is not free to set, or a law that does not fit.
ProblemSweepReport run_problem_sweep(const Problem& problem, const LawUnderTest& law, const ProblemSweepOptions& options,
                                     const ProgressCallback& progress = {});

/// The names of the checks a problem sweep reports per state, in CSV column order.
const std::vector<std::string>& problem_sweep_check_names();

// The report as a table, its CSV, merge, summary and heat maps: sweep_table.hpp.

}  // namespace mintime
