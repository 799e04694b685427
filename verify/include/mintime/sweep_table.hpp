#pragma once
// A sweep's result as one typed table, whichever sweep made it (the paper's, `run_sweep`, or a
// problem's, `run_problem_sweep`): its parameters, and a row per state with the state's figures,
// verdict, failed checks and each swept check's status and value. A sweep builds it once from its
// rows; the CSV is its one text form (write_sweep_csv, read back by parse_sweep_csv, which merge
// uses); the summary, the verdict and the heat maps read the table, never the text.

#include <cstddef>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "mintime/check.hpp"
#include "mintime/output_transaction.hpp"
#include "mintime/problem_sweep.hpp"
#include "mintime/sweep.hpp"
#include "mintime/sweep_parameter_line.hpp"

namespace mintime {

/// One swept check's status and value in a row.
struct SweepCell {
  CheckStatus status = CheckStatus::Unverified;
  double value = 0.0;  ///< NaN where it could not be measured
};

/// One state's row.
struct SweepTableRow {
  std::size_t index = 0;                          ///< the state's index in the whole sweep
  std::vector<double> figures;                    ///< one per sweep_figure_columns; NaN: none
  bool skipped = false;                           ///< the target itself: nothing checked
  CheckStatus verdict = CheckStatus::Pass;        ///< over all of the state's checks
  std::vector<std::string> failed_checks;         ///< the names that failed, in report order
  std::vector<std::optional<SweepCell>> checks;   ///< one per sweep_check_columns; nullopt: not reported
  /// Why the state has no result (its worker process died, or ran out of --state-timeout), as its
  /// unverified checks say; "" where it has one. Not in the CSV: the run's summary carries it.
  std::string note;
};

/// A sweep, or a shard of one: its rows in index order.
struct SweepTable {
  SweepParameters parameters;
  std::vector<SweepTableRow> rows;
};

/// The figure columns between "index" and "verdict": for the paper's sweep i, j, x1, x2,
/// closed_form_time, hermite_simpson_time, relative_gap, closed_loop_time,
/// closed_loop_relative_gap; for a problem's x1 … xn, optimum_time, law_arrival, gap,
/// gap_tolerance, relative_gap, closed_loop_relative_gap.
std::vector<std::string> sweep_figure_columns(const SweepParameters& parameters);

/// Where figure column `name` is in sweep_figure_columns(parameters); nullopt where the sweep has none.
std::optional<std::size_t> figure_index(const SweepParameters& parameters, std::string_view name);

/// The checks the sweep reports per state, in column order (the catalog's in_sweep rows).
std::vector<std::string> sweep_check_columns(const SweepParameters& parameters);

/// The paper's sweep (or its shard) as a table.
SweepTable sweep_table(const SweepReport& report);

/// A problem's sweep (or its shard) as a table.
SweepTable sweep_table(const ProblemSweepReport& report);

/// The verdict over a sweep's states: fail where one failed, else unverified where one was or
/// none was verified (no state, or only the target), else pass.
CheckStatus sweep_verdict(std::size_t passed, std::size_t failed, std::size_t unverified);

/// The states' verdicts counted as sweep_verdict takes them (a skipped state counts in none).
struct VerdictCounts {
  std::size_t passed = 0, failed = 0, unverified = 0;
  /// Counts one state's verdict.
  void add(bool skipped, CheckStatus verdict) {
    if (skipped) return;
    passed += verdict == CheckStatus::Pass;
    failed += verdict == CheckStatus::Fail;
    unverified += verdict == CheckStatus::Unverified;
  }
  /// sweep_verdict of the counts.
  [[nodiscard]] CheckStatus verdict() const { return sweep_verdict(passed, failed, unverified); }
};

/// The CSV: the parameter line, the header (index, the figures, verdict, failed_checks, then
/// NAME.status and NAME.value per check column), one line per row; a NaN figure or value is an
/// empty field, a check not reported "-" with an empty value.
std::string write_sweep_csv(const SweepTable& table);

/// The table write_sweep_csv wrote. Throws InvalidInput (field `inputs`, value `where` and the
/// line) at the first thing that is not: another header, a field count, a number that is not one
/// or not finite where a figure must be, a status, a verdict or failed checks that disagree with
/// the statuses, a state off the grid its index gives.
SweepTable parse_sweep_csv(const std::string& csv, const std::string& where);

/// The shards of one sweep joined, rows by index. Throws InvalidInput (field `inputs`) when they
/// are of different sweeps, overlap, or leave states out.
SweepTable merge_sweep_tables(const std::vector<SweepTable>& shards);

/// What a sweep found: states, verdict counts, the worst relative gaps and the verdict.
struct SweepSummary {
  std::size_t states = 0, passed = 0, failed = 0, unverified = 0, skipped = 0;
  double worst_collocation_gap = 0.0;      ///< max |relative_gap|: collocation against the optimum
  double worst_closed_loop_gap = 0.0;      ///< max |closed_loop_relative_gap| over states that arrived
  std::vector<std::string> failed_checks;  ///< names that failed somewhere, sorted
  std::vector<std::string> without_result;  ///< "state INDEX: why" for each row with a note, by index
  CheckStatus verdict = CheckStatus::Pass;
};

/// The summary of a table.
SweepSummary summarize(const SweepTable& table);

/// Writes heat maps of log10 of the relative gaps (collocation vs the optimum, and the law's
/// closed-loop arrival vs the optimum's) over the x1-x2 grid, failed states marked, as
/// DIR/collocation_gap.{png,svg} and DIR/closed_loop_gap.{png,svg}, staged in `outputs`;
/// `csv_path` is a file holding write_sweep_csv(table), which gnuplot reads.
void write_sweep_heat_maps(const SweepTable& table, const std::string& csv_path, const std::string& directory,
                           OutputTransaction& outputs);

/// Writes DIRECTORY/sweep.csv and, with `heat_maps`, its heat maps as one transaction: they appear
/// together or not at all, an earlier sweep's files left as they were. Returns the CSV's path.
std::string write_sweep_files(const SweepTable& table, const std::string& directory, bool heat_maps);

/// A sweep's summary (summarize) as `verify --sweep --json` and `merge --json` print it: `command`,
/// the verdict, the CSV's path, the counts, the failed checks, the worst gaps and the parameter line.
nlohmann::json to_json(const SweepSummary& summary, const SweepParameters& parameters, const std::string& csv_path,
                       const std::string& command);

}  // namespace mintime
