#pragma once
// `mintime verify --sweep`: the double-integrator checks (minimum time, switches, Pontryagin's
// conditions, the independent method) repeated over a grid of initial states, in worker
// processes, sliceable into shards that `mintime merge` joins (sweep_table.hpp).

#include <Eigen/Core>
#include <cstddef>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "mintime/parallel_for.hpp"
#include "mintime/verification.hpp"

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

/// "K/N" with 1 ≤ K ≤ N, or "slurm": this Slurm array task's slice (slurm_array_shard of the
/// process's environment); throws InvalidInput naming `field` otherwise.
Shard parse_shard(std::string_view text, const std::string& field = "--shard");

/// The slice of the array task whose environment `variable` reads (null: not set), as sbatch
/// --array=MIN-MAX[:STEP] sets it: K = (SLURM_ARRAY_TASK_ID − MIN) / STEP + 1 of N =
/// SLURM_ARRAY_TASK_COUNT, MIN and MAX from SLURM_ARRAY_TASK_MIN/MAX, STEP from
/// SLURM_ARRAY_TASK_STEP (1 where unset). InvalidInput naming `field` and the variable where one
/// is missing or not a whole number, or the array is not such a range (a list like 1,3,4).
Shard slurm_array_shard(const std::function<const char*(const char*)>& variable, const std::string& field);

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

// The report as a table, its CSV, merge, summary and heat maps: sweep_table.hpp.

}  // namespace mintime
