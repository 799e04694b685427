#include "mintime/sweep_table.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include "check_text.hpp"
#include "mintime/check_catalog.hpp"
#include "mintime/error.hpp"
#include "sweep_budget.hpp"
#include "version.hpp"

namespace mintime {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// "x1", "x2", ...: the column of state component i (not "x" + …, which GCC 12 warns about falsely, -Wrestrict).
std::string state_column(int i) {
  std::string column = "x";
  column += std::to_string(i);
  return column;
}

// The names of the checks that failed, in report order.
std::vector<std::string> failed_names(const std::vector<Check>& checks) {
  std::vector<std::string> names;
  for (const Check& c : checks)
    if (c.status == CheckStatus::Fail) names.push_back(c.name);
  return names;
}

// Each check column's cell of a state's checks.
std::vector<std::optional<SweepCell>> check_cells(const std::vector<Check>& checks,
                                                  const std::vector<std::string>& columns) {
  std::vector<std::optional<SweepCell>> cells;
  for (const std::string& name : columns) {
    const Check* c = find_check(checks, name);
    cells.push_back(c ? std::optional<SweepCell>(SweepCell{c->status, c->value}) : std::nullopt);
  }
  return cells;
}

PaperSweepParameters paper_parameters(const SweepOptions& o) {
  const VerificationOptions& v = o.verification;
  return {.law = v.law.name,
          .bounds = v.bounds,
          .grid = o.grid,
          .trapezoidal_meshes = v.trapezoidal_meshes,
          .hermite_simpson_intervals = v.hermite_simpson_intervals,
          .closed_loop_step = v.closed_loop_step,
          .version = mintime_version()};
}

ProblemSweepParameters problem_parameters(const ProblemSweepReport& r) {
  const ProblemSweepOptions& o = r.options;
  const ProblemVerificationOptions& v = o.verification;
  return {.problem = r.problem_name,
          .law = r.law_name,
          .lower = v.sample_lower,
          .upper = v.sample_upper,
          .samples = o.samples,
          .seed = v.seed,
          .points = o.points,
          .states = r.total_states,
          .n = static_cast<int>(v.sample_lower.size()),
          .sample_period = v.closed_loop.sample_period,
          .substeps = v.closed_loop.substeps,
          .hermite_simpson_intervals = v.optimum.hermite_simpson_intervals,
          .trapezoidal_meshes = v.optimum.trapezoidal_meshes,
          .version = mintime_version()};
}

}  // namespace

std::vector<std::string> sweep_figure_columns(const SweepParameters& parameters) {
  if (std::holds_alternative<PaperSweepParameters>(parameters))
    return {"i",  "j", "x1", "x2", "closed_form_time", "hermite_simpson_time", "relative_gap", "closed_loop_time",
            "closed_loop_relative_gap"};
  std::vector<std::string> columns;
  for (int i = 1; i <= std::get<ProblemSweepParameters>(parameters).n; ++i) columns.push_back(state_column(i));
  for (const char* name :
       {"optimum_time", "law_arrival", "gap", "gap_tolerance", "relative_gap", "closed_loop_relative_gap"})
    columns.emplace_back(name);
  return columns;
}

std::optional<std::size_t> figure_index(const SweepParameters& parameters, std::string_view name) {
  const std::vector<std::string> figures = sweep_figure_columns(parameters);
  const auto at = std::find(figures.begin(), figures.end(), name);
  return at == figures.end() ? std::nullopt : std::optional<std::size_t>(static_cast<std::size_t>(at - figures.begin()));
}

std::vector<std::string> sweep_check_columns(const SweepParameters& parameters) {
  return sweep_check_names(std::holds_alternative<PaperSweepParameters>(parameters) ? Verifier::PaperCase
                                                                                   : Verifier::General);
}

SweepTable sweep_table(const SweepReport& report) {
  SweepTable table{paper_parameters(report.options), {}};
  const std::vector<std::string> columns = sweep_check_columns(table.parameters);
  for (const SweepRow& r : report.rows) {
    const double t = r.closed_form_time;
    const Check* hs = find_check(r.checks, "time.collocation_hermite_simpson");
    const Check* loop = find_check(r.checks, "time.closed_loop_double_integrator");
    const double hs_gap = hs && hs->status != CheckStatus::Unverified ? hs->value : nan;
    const double loop_gap = loop ? loop->value : nan;
    table.rows.push_back({r.index,
                          {static_cast<double>(r.i), static_cast<double>(r.j), r.x0(0), r.x0(1), t, t + hs_gap,
                           r.skipped ? nan : hs_gap / t, t + loop_gap, r.skipped ? nan : loop_gap / t},
                          r.skipped,
                          r.verdict,
                          failed_names(r.checks),
                          check_cells(r.checks, columns),
                          detail::lost_state_note(r.checks)});
  }
  return table;
}

SweepTable sweep_table(const ProblemSweepReport& report) {
  SweepTable table{problem_parameters(report), {}};
  const std::vector<std::string> columns = sweep_check_columns(table.parameters);
  for (const ProblemSweepRow& r : report.rows) {
    const double T = r.optimum_time;
    const double gap = r.law_arrival && r.optimum_arrival ? *r.law_arrival - *r.optimum_arrival : nan;
    std::vector<double> figures(r.x0.data(), r.x0.data() + r.x0.size());
    for (const double f : {T, r.law_arrival.value_or(nan), gap, r.skipped ? nan : r.gap_tolerance,
                           (r.hermite_simpson_time - T) / T, gap / T})
      figures.push_back(f);
    table.rows.push_back(
        {r.index, std::move(figures), r.skipped, r.verdict, failed_names(r.checks), check_cells(r.checks, columns),
         detail::lost_state_note(r.checks)});
  }
  return table;
}

CheckStatus sweep_verdict(std::size_t passed, std::size_t failed, std::size_t unverified) {
  if (failed > 0) return CheckStatus::Fail;
  return unverified > 0 || passed == 0 ? CheckStatus::Unverified : CheckStatus::Pass;
}

namespace {

// "index", the figures, "verdict", "failed_checks", NAME.status and NAME.value per check.
std::vector<std::string> header_columns(const SweepParameters& parameters) {
  std::vector<std::string> header = {"index"};
  for (std::string& figure : sweep_figure_columns(parameters)) header.push_back(std::move(figure));
  header.emplace_back("verdict");
  header.emplace_back("failed_checks");
  for (const std::string& name : sweep_check_columns(parameters)) {
    header.push_back(name + ".status");
    header.push_back(name + ".value");
  }
  return header;
}

std::string joined(const std::vector<std::string>& items, char separator) {
  std::string out;
  for (std::size_t k = 0; k < items.size(); ++k) {
    if (k > 0) out += separator;
    out += items[k];
  }
  return out;
}

std::string csv_line(const SweepTableRow& r) {
  std::vector<std::string> fields = {std::to_string(r.index)};
  for (const double f : r.figures) fields.push_back(detail::csv_number(f));
  fields.push_back(r.skipped ? "skipped" : to_string(r.verdict));
  fields.push_back(joined(r.failed_checks, ';'));
  for (const std::optional<SweepCell>& c : r.checks) {
    fields.push_back(c ? to_string(c->status) : "-");
    fields.push_back(c ? detail::csv_number(c->value) : "");
  }
  return joined(fields, ',');
}

}  // namespace

std::string write_sweep_csv(const SweepTable& table) {
  std::string csv = sweep_parameter_line(table.parameters) + "\n" + joined(header_columns(table.parameters), ',') + "\n";
  for (const SweepTableRow& r : table.rows) csv += csv_line(r) + "\n";
  return csv;
}

namespace {

std::vector<std::string> split(const std::string& line, char separator) {
  std::vector<std::string> fields;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, separator)) fields.push_back(field);
  if (!line.empty() && line.back() == separator) fields.emplace_back();
  return fields;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) lines.push_back(line);
  return lines;
}

// The index field: a whole number; InvalidInput naming `where` otherwise.
std::size_t whole_number(const std::string& text, const std::string& where) {
  std::size_t v = 0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || ptr == text.data() || ptr != text.data() + text.size())
    throw InvalidInput("inputs", where, "has " + detail::quoted_bytes(text) + " where a whole number belongs");
  return v;
}

// A number field as csv_number writes it: empty for NaN, "inf", "-inf" or a finite number; never
// the text "nan", which no writer of a sweep writes.
double number_field(const std::string& text, const std::string& column, const std::string& where) {
  const std::optional<double> v = detail::csv_field_number(text);
  if (!v || (std::isnan(*v) && !text.empty()))
    throw InvalidInput("inputs", where, "has " + detail::quoted_bytes(text) + " in " + column);
  return *v;
}

CheckStatus status_field(const std::string& text, const std::string& column, const std::string& where) {
  const std::optional<CheckStatus> status = parse_enum<CheckStatus>(text);
  if (!status) throw InvalidInput("inputs", where, "has status " + detail::quoted_bytes(text) + " in " + column);
  return *status;
}

// One line as the row it writes; its fields' syntax checked, their agreement not yet.
SweepTableRow parse_row(const std::string& line, const std::vector<std::string>& header, std::size_t figures,
                        const std::string& where) {
  const std::vector<std::string> f = split(line, ',');
  if (f.size() != header.size())
    throw InvalidInput("inputs", where,
                       "has " + std::to_string(f.size()) + " fields where the header has " + std::to_string(header.size()));
  SweepTableRow r;
  r.index = whole_number(f[0], where);
  for (std::size_t c = 1; c <= figures; ++c) r.figures.push_back(number_field(f[c], header[c], where));
  const std::string& verdict = f[figures + 1];
  r.skipped = verdict == "skipped";
  if (!r.skipped) r.verdict = status_field(verdict, "verdict", where);
  for (std::string& name : split(f[figures + 2], ';'))
    if (!name.empty()) r.failed_checks.push_back(std::move(name));
  for (std::size_t c = figures + 3; c + 1 < f.size(); c += 2) {
    if (f[c] == "-") {
      if (!f[c + 1].empty()) throw InvalidInput("inputs", where, "has a value in " + header[c + 1] + " without a status");
      r.checks.emplace_back();
      continue;
    }
    r.checks.push_back(SweepCell{status_field(f[c], header[c], where), number_field(f[c + 1], header[c + 1], where)});
  }
  return r;
}

}  // namespace

namespace {

// What a row must agree with: its verdict and failed checks with its statuses, and where the
// sweep is a grid, its coordinates (and on the paper's sweep its closed-form time) with its index.
class RowRules {
 public:
  RowRules(const SweepParameters& parameters)
      : columns_(sweep_check_columns(parameters)), states_(sweep_state_count(parameters)) {
    if (const auto* paper = std::get_if<PaperSweepParameters>(&parameters)) {
      const SweepGrid& g = paper->grid;
      bounds_ = paper->bounds;
      lower_ = Eigen::Vector2d(g.x1_min, g.x2_min);
      upper_ = Eigen::Vector2d(g.x1_max, g.x2_max);
      points_ = {static_cast<std::size_t>(g.x1_points), static_cast<std::size_t>(g.x2_points)};
      closed_form_column_ = figure_index(parameters, "closed_form_time");
    } else {
      const auto& problem = std::get<ProblemSweepParameters>(parameters);
      if (problem.samples > 0) return;  // a seeded sample: its coordinates are not recomputed
      lower_ = problem.lower;
      upper_ = problem.upper;
      points_.assign(static_cast<std::size_t>(problem.lower.size()), static_cast<std::size_t>(problem.points));
    }
    for (std::size_t i = 0; i < points_.size(); ++i)
      coordinate_columns_.push_back(*figure_index(parameters, state_column(static_cast<int>(i) + 1)));
  }

  /// Throws InvalidInput naming `where` for the first thing in `r` that disagrees.
  void check(const SweepTableRow& r, const std::string& where) const {
    if (r.index >= states_)
      throw InvalidInput("inputs", where, "has index " + std::to_string(r.index) + ", beyond the sweep's " +
                                              std::to_string(states_) + " states");
    check_verdict(r, where);
    check_coordinates(r, where);
  }

 private:
  void check_verdict(const SweepTableRow& r, const std::string& where) const {
    std::set<std::string> failing;
    bool unverified = false;
    for (std::size_t c = 0; c < r.checks.size(); ++c) {
      if (!r.checks[c]) continue;
      if (r.checks[c]->status == CheckStatus::Fail) failing.insert(columns_[c]);
      unverified = unverified || r.checks[c]->status == CheckStatus::Unverified;
    }
    const std::set<std::string> named(r.failed_checks.begin(), r.failed_checks.end());
    // Every check failing in a column is named; a named one in a column is failing there.
    for (const std::string& n : failing)
      if (!named.count(n)) throw InvalidInput("inputs", where, "has " + n + " failing but not among its failed checks");
    for (const std::string& n : named) {
      const auto c = static_cast<std::size_t>(std::find(columns_.begin(), columns_.end(), n) - columns_.begin());
      if (c < columns_.size() && (!r.checks[c] || r.checks[c]->status != CheckStatus::Fail))
        throw InvalidInput("inputs", where, "names " + n + " as failed, but its status is not fail");
    }
    const CheckStatus recomputed = !named.empty() ? CheckStatus::Fail
                                   : unverified   ? CheckStatus::Unverified
                                                  : CheckStatus::Pass;
    if (r.skipped) {
      if (!named.empty() || unverified || !failing.empty())
        throw InvalidInput("inputs", where, "is skipped but carries checks");
    } else if (r.verdict != recomputed && !(r.verdict == CheckStatus::Unverified && recomputed == CheckStatus::Pass)) {
      // (unverified over passing columns: a check not in the columns, such as a claimed V's)
      throw InvalidInput("inputs", where, "has verdict '" + to_string(r.verdict) + "' where its checks give '" +
                                              to_string(recomputed) + "'");
    }
  }

  // The grid's coordinates of the row's index (x1 fastest), as the sweep wrote them.
  void check_coordinates(const SweepTableRow& r, const std::string& where) const {
    if (points_.empty()) return;
    std::size_t rest = r.index;
    for (std::size_t i = 0; i < points_.size(); ++i, rest /= points_[i - 1]) {
      const auto e = static_cast<Eigen::Index>(i);
      const double x = lower_(e) + (upper_(e) - lower_(e)) * static_cast<double>(rest % points_[i]) /
                                       static_cast<double>(points_[i] - 1);
      const double written = r.figures[coordinate_columns_[i]];
      if (!(std::abs(written - x) <= 1e-12 * std::max(1.0, std::abs(x))))
        throw InvalidInput("inputs", where, "has " + state_column(static_cast<int>(i) + 1) + " = " +
                                                format_value(written) + " off the grid's " + format_value(x) +
                                                " for index " + std::to_string(r.index));
    }
    if (!closed_form_column_) return;  // the paper's sweep: the closed form of its coordinates
    const double t =
        time_to_go(Eigen::Vector2d(r.figures[coordinate_columns_[0]], r.figures[coordinate_columns_[1]]), bounds_);
    const double written = r.figures[*closed_form_column_];
    if (!(std::abs(written - t) <= 1e-12 * std::max(1.0, t)))
      throw InvalidInput("inputs", where, "has closed_form_time " + format_value(written) +
                                              " where the closed form gives " + format_value(t));
  }

  std::vector<std::string> columns_;
  std::size_t states_ = 0;
  ControlBounds bounds_;
  Eigen::VectorXd lower_, upper_;
  std::vector<std::size_t> points_;
  std::vector<std::size_t> coordinate_columns_;     // x1 … xn among the figures, for a grid
  std::optional<std::size_t> closed_form_column_;   // the paper's sweep only
};

}  // namespace

SweepTable parse_sweep_csv(const std::string& csv, const std::string& where) {
  const std::vector<std::string> lines = lines_of(csv);
  if (lines.size() < 2 || lines[0].rfind(sweep_parameter_line_prefix, 0) != 0)
    throw InvalidInput("inputs", where, "is not a mintime sweep CSV");
  SweepTable table{parse_sweep_parameter_line(lines[0], where + " line 1"), {}};
  const std::vector<std::string> header = header_columns(table.parameters);
  if (lines[1] != joined(header, ','))
    throw InvalidInput("inputs", where + " line 2", "is not the header its first line's sweep writes");
  const RowRules rules(table.parameters);
  const std::size_t figures = sweep_figure_columns(table.parameters).size();
  std::set<std::size_t> seen;
  for (std::size_t k = 2; k < lines.size(); ++k) {
    const std::string at = where + " line " + std::to_string(k + 1);
    SweepTableRow row = parse_row(lines[k], header, figures, at);
    rules.check(row, at);
    if (!seen.insert(row.index).second) throw InvalidInput("inputs", where, "repeats state " + std::to_string(row.index));
    table.rows.push_back(std::move(row));
  }
  std::sort(table.rows.begin(), table.rows.end(),
            [](const SweepTableRow& a, const SweepTableRow& b) { return a.index < b.index; });
  return table;
}

SweepTable merge_sweep_tables(const std::vector<SweepTable>& shards) {
  if (shards.empty()) throw InvalidInput("inputs", "none", "needs at least one sweep CSV");
  // Two shards are of one sweep exactly when their first lines are the same text.
  const std::string first_line = sweep_parameter_line(shards[0].parameters);
  std::map<std::size_t, const SweepTableRow*> rows;
  for (std::size_t s = 0; s < shards.size(); ++s) {
    const std::string which = "input " + std::to_string(s + 1);
    if (s > 0 && sweep_parameter_line(shards[s].parameters) != first_line)
      throw InvalidInput("inputs", which, "is of another sweep (its parameters differ from input 1's)");
    for (const SweepTableRow& row : shards[s].rows)
      if (!rows.emplace(row.index, &row).second)
        throw InvalidInput("inputs", which, "repeats state " + std::to_string(row.index));
  }
  const std::size_t expected = sweep_state_count(shards[0].parameters);
  for (std::size_t k = 0; k < expected; ++k)
    if (rows.count(k) == 0)
      throw InvalidInput("inputs", "state " + std::to_string(k),
                         "is missing: " + std::to_string(rows.size()) + " of " + std::to_string(expected) +
                             " states given (a shard left out?)");
  SweepTable merged{shards[0].parameters, {}};
  for (const auto& [index, row] : rows) merged.rows.push_back(*row);
  return merged;
}

SweepSummary summarize(const SweepTable& table) {
  SweepSummary s;
  // Both sweeps have these two columns.
  const std::size_t gap = *figure_index(table.parameters, "relative_gap");
  const std::size_t loop = *figure_index(table.parameters, "closed_loop_relative_gap");
  VerdictCounts counts;
  std::set<std::string> names;
  for (const SweepTableRow& r : table.rows) {
    ++s.states;
    counts.add(r.skipped, r.verdict);
    if (r.skipped) {
      ++s.skipped;
      continue;
    }
    names.insert(r.failed_checks.begin(), r.failed_checks.end());
    if (!r.note.empty()) s.without_result.push_back("state " + std::to_string(r.index) + ": " + r.note);
    if (std::isfinite(r.figures[gap])) s.worst_collocation_gap = std::max(s.worst_collocation_gap, std::abs(r.figures[gap]));
    if (std::isfinite(r.figures[loop]))
      s.worst_closed_loop_gap = std::max(s.worst_closed_loop_gap, std::abs(r.figures[loop]));
  }
  s.failed_checks.assign(names.begin(), names.end());
  s.passed = counts.passed;
  s.failed = counts.failed;
  s.unverified = counts.unverified;
  s.verdict = counts.verdict();
  return s;
}

}  // namespace mintime
