#pragma once
// `mintime verify --sweep`: the double-integrator checks (minimum time, switches, Pontryagin's
// conditions, the independent method) repeated over a grid of initial states, in worker
// processes, sliceable into shards that `mintime merge` joins.

#include <Eigen/Core>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "mintime/parallel_for.hpp"
#include "mintime/verification.hpp"

#include "mintime/output_transaction.hpp"

namespace mintime {

/// The box of initial error states (x1, x2) = (e, ė) and the points per side, ends included.
struct SweepGrid {
  double x1_min = -4.0, x1_max = 4.0;  ///< rad
  int x1_points = 21;
  double x2_min = -2.0, x2_max = 2.0;  ///< rad/s
  int x2_points = 21;
};

/// Slice K of N: the states whose index i satisfies i mod N = K − 1.
struct Shard {
  int index = 1;
  int count = 1;
};

/// "K/N" with 1 ≤ K ≤ N; throws InvalidInput naming `field` otherwise.
Shard parse_shard(std::string_view text, const std::string& field = "--shard");

/// What to sweep.
struct SweepOptions {
  VerificationOptions verification;  ///< law, bounds, meshes (the arm's fields are not used)
  SweepGrid grid;
  Shard shard;
  unsigned workers = 0;  ///< processes; 0: one per core
  /// The watchdog's budget per state (process_pool.hpp, JobBudget): a state without a result
  /// after this long is unverified, and the sweep goes on; 0: no watchdog.
  double state_seconds = 300.0;
};

/// Throws InvalidInput naming the first bad field.
void validate(const SweepOptions& options);

/// The grid's states in index order: x1 varies fastest, index = j·x1_points + i.
std::vector<Eigen::Vector2d> sweep_states(const SweepGrid& grid);

/// One state's outcome. The target itself (T = 0) is skipped: T(0) = 0 is an HJB check.
struct SweepRow {
  std::size_t index;
  int i, j;
  Eigen::Vector2d x0;
  double closed_form_time;
  bool skipped;
  std::vector<Check> checks;
  CheckStatus verdict;
};

/// The rows of this shard, in index order, and the verdict over them.
struct SweepReport {
  SweepOptions options;
  std::vector<SweepRow> rows;
  CheckStatus verdict;
};

/// Runs the shard's states in options.workers processes (identical results for any number).
SweepReport run_sweep(const SweepOptions& options, const ProgressCallback& progress = {});

/// The names of the checks a sweep reports per state, in CSV column order.
const std::vector<std::string>& sweep_check_names();

/// The CSV: a first line "# mintime sweep: …" with every parameter but the shard, a header, then
/// one row per state (index, i, j, x1, x2, closed-form T, Hermite–Simpson tf, their relative gap,
/// the law's closed-loop arrival and its relative gap, verdict, failed checks, then status and
/// value of each check). Shards of one sweep have the same first line.
std::string sweep_csv(const SweepReport& report);

/// Joins the CSVs of the shards of one sweep into the CSV of the whole sweep, rows by index.
/// Throws InvalidInput (field `inputs`) when they are of different sweeps, overlap, or leave
/// states out.
std::string merge_sweep_csv(const std::vector<std::string>& shards);

/// Summary of a sweep's CSV: states, verdict counts and the worst relative gaps.
struct SweepSummary {
  std::size_t states = 0, passed = 0, failed = 0, unverified = 0, skipped = 0;
  double worst_collocation_gap = 0.0;      ///< max |tf_HS − T| / T
  double worst_closed_loop_gap = 0.0;      ///< max |arrival − T| / T over states that arrived
  std::vector<std::string> failed_checks;  ///< names that failed somewhere, sorted
  CheckStatus verdict = CheckStatus::Pass;
};

/// Reads the summary back from a sweep CSV (what merge prints).
SweepSummary summarize_sweep_csv(const std::string& csv);

/// Writes heat maps of log10 of the relative gaps (collocation vs the optimum, and the law's
/// closed-loop arrival vs the optimum's: the closed form on the paper's sweep) over the grid, failed states marked, as
/// DIR/collocation_gap.{png,svg} and DIR/closed_loop_gap.{png,svg}, staged in `outputs`: `csv` is
/// the sweep CSV, and `csv_path` a file holding it, which gnuplot reads (its staged copy).
void write_sweep_heat_maps(const std::string& csv, const std::string& csv_path, const std::string& directory,
                           OutputTransaction& outputs);

}  // namespace mintime
