#include "mintime/sweep.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <sstream>

#include "atomic_file.hpp"
#include "check_text.hpp"
#include "gnuplot.hpp"
#include "mintime/check_catalog.hpp"
#include "mintime/error.hpp"
#include "mintime/joint_laws.hpp"
#include "mintime/sweep_parameter_line.hpp"
#include "process_pool.hpp"
#include "sweep_budget.hpp"
#include "version.hpp"

namespace mintime {

using detail::timed_out_checks;
using detail::validate_state_seconds;

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// A worker's result: the checks of one state, as JSON text.
std::string checks_to_text(const std::vector<Check>& checks) {
  nlohmann::json out = nlohmann::json::array();
  for (const Check& c : checks) out.push_back(to_json(c));
  return out.dump();
}

std::vector<Check> checks_from_text(const std::string& text) {
  std::vector<Check> checks;
  for (const auto& c : nlohmann::json::parse(text)) checks.push_back(check_from_json(c));
  return checks;
}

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

std::string parameter_line(const SweepOptions& o) {
  const VerificationOptions& v = o.verification;
  return sweep_parameter_line(PaperSweepParameters{.law = v.law.name,
                                                   .bounds = v.bounds,
                                                   .grid = o.grid,
                                                   .trapezoidal_meshes = v.trapezoidal_meshes,
                                                   .hermite_simpson_intervals = v.hermite_simpson_intervals,
                                                   .closed_loop_step = v.closed_loop_step,
                                                   .version = mintime_version()});
}

// A number field, NaN when empty or malformed (merge has refused malformed rows before).
double field_number(const std::string& s) { return detail::csv_field_number(s).value_or(nan); }

}  // namespace

Shard parse_shard(std::string_view text, const std::string& field) {
  const std::string value(text);
  const std::size_t slash = value.find('/');
  int k = 0, n = 0;
  bool ok = slash != std::string::npos;
  if (ok) {
    const auto a = std::from_chars(value.data(), value.data() + slash, k);
    const auto b = std::from_chars(value.data() + slash + 1, value.data() + value.size(), n);
    ok = a.ec == std::errc() && a.ptr == value.data() + slash && b.ec == std::errc() &&
         b.ptr == value.data() + value.size() && n >= 1 && k >= 1 && k <= n;
  }
  if (!ok) throw InvalidInput(field, "'" + value + "'", "must be K/N with 1 <= K <= N");
  return {k, n};
}

void validate(const SweepOptions& o) {
  validate(o.verification.bounds, "bounds.");
  const SweepGrid& g = o.grid;
  require_finite("x1_min", g.x1_min);
  require_finite("x1_max", g.x1_max);
  require_finite("x2_min", g.x2_min);
  require_finite("x2_max", g.x2_max);
  if (!(g.x1_min < g.x1_max)) throw InvalidInput("x1_min", format_value(g.x1_min), "must be below x1_max");
  if (!(g.x2_min < g.x2_max)) throw InvalidInput("x2_min", format_value(g.x2_min), "must be below x2_max");
  if (g.x1_points < 2 || g.x1_points > 1001)
    throw InvalidInput("x1_points", std::to_string(g.x1_points), "must be between 2 and 1001");
  if (g.x2_points < 2 || g.x2_points > 1001)
    throw InvalidInput("x2_points", std::to_string(g.x2_points), "must be between 2 and 1001");
  if (o.shard.count < 1 || o.shard.index < 1 || o.shard.index > o.shard.count)
    throw InvalidInput("shard", std::to_string(o.shard.index) + "/" + std::to_string(o.shard.count),
                       "must be K/N with 1 <= K <= N");
  validate_state_seconds(o.state_seconds);
  validate(o.verification);  // the arm's fields too: they are defaults, and valid
}

std::vector<Eigen::Vector2d> sweep_states(const SweepGrid& g) {
  std::vector<Eigen::Vector2d> states;
  for (int j = 0; j < g.x2_points; ++j)
    for (int i = 0; i < g.x1_points; ++i)
      states.emplace_back(g.x1_min + (g.x1_max - g.x1_min) * i / (g.x1_points - 1),
                          g.x2_min + (g.x2_max - g.x2_min) * j / (g.x2_points - 1));
  return states;
}

const std::vector<std::string>& sweep_check_names() {
  static const std::vector<std::string> names = sweep_check_names(Verifier::PaperCase);
  return names;
}

SweepReport run_sweep(const SweepOptions& o, const ProgressCallback& progress) {
  validate(o);
  const std::vector<Eigen::Vector2d> states = sweep_states(o.grid);
  std::vector<std::size_t> mine;
  for (std::size_t k = 0; k < states.size(); ++k)
    if (static_cast<int>(k % static_cast<std::size_t>(o.shard.count)) == o.shard.index - 1) mine.push_back(k);

  const std::vector<std::string> results = run_in_processes(
      mine.size(), o.workers,
      [&](std::size_t m) -> std::string {
        const Eigen::Vector2d& x0 = states[mine[m]];
        if (x0.isZero(0.0)) return "skipped";
        return checks_to_text(verify_state(x0, o.verification));
      },
      progress, JobBudget{o.state_seconds, checks_to_text(timed_out_checks(Verifier::PaperCase, o.state_seconds))});

  SweepReport report{o, {}, CheckStatus::Pass};
  std::vector<Check> all;
  for (std::size_t m = 0; m < mine.size(); ++m) {
    const std::size_t k = mine[m];
    const auto n1 = static_cast<std::size_t>(o.grid.x1_points);
    SweepRow row{k,     static_cast<int>(k % n1), static_cast<int>(k / n1), states[k],
                 time_to_go(states[k], o.verification.bounds), results[m] == "skipped", {},
                 CheckStatus::Pass};
    if (!row.skipped) row.checks = checks_from_text(results[m]);
    row.verdict = verdict_of(row.checks);
    all.insert(all.end(), row.checks.begin(), row.checks.end());
    report.rows.push_back(std::move(row));
  }
  // Nothing verified (a shard without states, or only the target) is not a pass.
  report.verdict = all.empty() ? CheckStatus::Unverified : verdict_of(all);
  return report;
}

std::string sweep_csv(const SweepReport& report) {
  std::string csv = parameter_line(report.options) + "\n";
  csv += "index,i,j,x1,x2,closed_form_time,hermite_simpson_time,relative_gap,closed_loop_time,"
         "closed_loop_relative_gap,verdict,failed_checks";
  for (const std::string& name : sweep_check_names()) csv += "," + name + ".status," + name + ".value";
  csv += "\n";
  for (const SweepRow& r : report.rows) {
    const double t = r.closed_form_time;
    const Check* hs = find_check(r.checks, "time.collocation_hermite_simpson");
    const Check* loop = find_check(r.checks, "time.closed_loop_double_integrator");
    const double hs_gap = hs && hs->status != CheckStatus::Unverified ? hs->value : nan;
    const double loop_gap = loop ? loop->value : nan;
    std::string failed;
    for (const Check& c : r.checks)
      if (c.status == CheckStatus::Fail) {
        if (!failed.empty()) failed += ';';
        failed += c.name;
      }
    csv += std::to_string(r.index) + "," + std::to_string(r.i) + "," + std::to_string(r.j) + "," +
           format_value(r.x0(0)) + "," + format_value(r.x0(1)) + "," + format_value(t) + "," +
           detail::csv_number(t + hs_gap) + "," + detail::csv_number(r.skipped ? nan : hs_gap / t) + "," +
           detail::csv_number(t + loop_gap) + "," + detail::csv_number(r.skipped ? nan : loop_gap / t) + "," +
           (r.skipped ? "skipped" : to_string(r.verdict)) + "," + failed;
    for (const std::string& name : sweep_check_names()) {
      const Check* c = find_check(r.checks, name);
      if (c == nullptr) {
        csv += ",-,";
        continue;
      }
      csv += ',';
      csv += to_string(c->status);
      csv += ',';
      csv += detail::csv_number(c->value);
    }
    csv += "\n";
  }
  return csv;
}

namespace {

// A whole number at the start of `text` (up to `end`); InvalidInput naming `where` otherwise.
std::size_t whole_number(const std::string& text, const std::string& where) {
  std::size_t v = 0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || ptr == text.data() ||
      (ptr != text.data() + text.size() && *ptr != ',' && *ptr != ';' && *ptr != ' '))
    throw InvalidInput("inputs", where, "has '" + text.substr(0, 20) + "' where a whole number belongs");
  return v;
}

// What a row must be: as many fields as the header, numbers where numbers belong, statuses,
// a verdict and failed checks that agree with the statuses, and, where the sweep is a grid, the
// coordinates (and for the paper's sweep the closed-form time) of its index. What the first line
// of input 1 says the sweep is (sweep_parameter_line.hpp), and how many states it has.
class RowSchema {
 public:
  RowSchema(const SweepParameters& parameters, const std::string& header, const std::string& where)
      : header_(split(header, ',')), states_(sweep_state_count(parameters)) {
    for (std::size_t c = 0; c < header_.size(); ++c) column_[header_[c]] = c;
    for (const char* name : {"index", "x1", "x2", "verdict", "failed_checks"})
      if (!column_.count(name)) throw InvalidInput("inputs", where, std::string("has no column ") + name);
    if (const auto* paper = std::get_if<PaperSweepParameters>(&parameters)) {  // bounds and a 2-D grid
      const SweepGrid& g = paper->grid;
      bounds_ = paper->bounds;
      lower_ = Eigen::Vector2d(g.x1_min, g.x2_min);
      upper_ = Eigen::Vector2d(g.x1_max, g.x2_max);
      points_ = {static_cast<std::size_t>(g.x1_points), static_cast<std::size_t>(g.x2_points)};
      paper_ = true;
      return;
    }
    const auto& problem = std::get<ProblemSweepParameters>(parameters);
    if (problem.samples > 0) return;  // a seeded sample: its coordinates are not recomputed
    lower_ = problem.lower;
    upper_ = problem.upper;
    points_.assign(static_cast<std::size_t>(problem.lower.size()), static_cast<std::size_t>(problem.points));
  }

  /// The number of states of the whole sweep.
  [[nodiscard]] std::size_t states() const { return states_; }

  /// Throws InvalidInput naming `where` for the first thing wrong with `line`.
  void check(const std::string& line, std::size_t index, const std::string& where) const {
    const std::vector<std::string> f = split(line, ',');
    if (f.size() != header_.size())
      throw InvalidInput("inputs", where,
                         "has " + std::to_string(f.size()) + " fields where the header has " + std::to_string(header_.size()));
    if (index >= states_)
      throw InvalidInput("inputs", where, "has index " + std::to_string(index) + ", beyond the sweep's " +
                                              std::to_string(states_) + " states");
    std::set<std::string> failed_columns;
    bool unverified = false;
    for (std::size_t c = 0; c < f.size(); ++c) {
      const std::string& name = header_[c];
      if (name == "verdict" || name == "failed_checks") continue;
      if (name.size() > 7 && name.compare(name.size() - 7, 7, ".status") == 0) {
        if (f[c] != "pass" && f[c] != "fail" && f[c] != "unverified" && f[c] != "-")
          throw InvalidInput("inputs", where, "has status '" + f[c] + "' in " + name);
        if (f[c] == "fail") failed_columns.insert(name.substr(0, name.size() - 7));
        unverified = unverified || f[c] == "unverified";
        continue;
      }
      if (!detail::csv_field_number(f[c])) throw InvalidInput("inputs", where, "has '" + f[c] + "' in " + name);
    }
    const std::string& verdict = f[column_.at("verdict")];
    const std::vector<std::string> failed = split(f[column_.at("failed_checks")], ';');
    std::set<std::string> named;
    for (const std::string& n : failed)
      if (!n.empty()) named.insert(n);
    // Every check failing in a column is named; a named one is not passing in its column.
    for (const std::string& n : failed_columns)
      if (!named.count(n)) throw InvalidInput("inputs", where, "has " + n + " failing but not among its failed checks");
    for (const std::string& n : named)
      if (column_.count(n + ".status") && f[column_.at(n + ".status")] != "fail")
        throw InvalidInput("inputs", where, "names " + n + " as failed, but its status is not fail");
    const std::string recomputed = !named.empty() ? "fail" : unverified ? "unverified" : "pass";
    if (verdict == "skipped") {
      if (!named.empty() || unverified || failed_columns.size())
        throw InvalidInput("inputs", where, "is skipped but carries checks");
    } else if (verdict != recomputed && !(verdict == "unverified" && recomputed == "pass")) {
      // (unverified over passing columns: a check not in the columns, such as a claimed V's)
      throw InvalidInput("inputs", where, "has verdict '" + verdict + "' where its checks give '" + recomputed + "'");
    }
    if (points_.empty()) return;
    // The grid's coordinates of this index (x1 fastest), as the sweep wrote them.
    std::size_t rest = index;
    for (std::size_t i = 0; i < points_.size(); ++i, rest /= points_[i - 1]) {
      const double x = lower_(static_cast<Eigen::Index>(i)) +
                       (upper_(static_cast<Eigen::Index>(i)) - lower_(static_cast<Eigen::Index>(i))) *
                           static_cast<double>(rest % points_[i]) / static_cast<double>(points_[i] - 1);
      std::string column = "x";  // (not "x" + …: GCC 12 warns falsely, -Wrestrict)
      column += std::to_string(i + 1);
      const std::optional<double> written = detail::csv_field_number(f[column_.at(column)]);
      if (!written || std::abs(*written - x) > 1e-12 * std::max(1.0, std::abs(x)))
        throw InvalidInput("inputs", where, "has " + column + " = " + f[column_.at(column)] + " off the grid's " +
                                                format_value(x) + " for index " + std::to_string(index));
    }
    if (paper_ && column_.count("closed_form_time")) {
      const Eigen::Vector2d x0(*detail::csv_field_number(f[column_.at("x1")]), *detail::csv_field_number(f[column_.at("x2")]));
      const double t = time_to_go(x0, bounds_);
      const std::optional<double> written = detail::csv_field_number(f[column_.at("closed_form_time")]);
      if (!written || std::abs(*written - t) > 1e-12 * std::max(1.0, t))
        throw InvalidInput("inputs", where, "has closed_form_time " + f[column_.at("closed_form_time")] +
                                                " where the closed form gives " + format_value(t));
    }
  }

 private:
  std::vector<std::string> header_;
  std::map<std::string, std::size_t> column_;
  bool paper_ = false;
  std::size_t states_ = 0;
  ControlBounds bounds_;
  Eigen::VectorXd lower_, upper_;
  std::vector<std::size_t> points_;
};

}  // namespace

std::string merge_sweep_csv(const std::vector<std::string>& shards) {
  if (shards.empty()) throw InvalidInput("inputs", "none", "needs at least one sweep CSV");
  std::string first_line, header;
  std::map<std::size_t, std::string> rows;
  std::optional<RowSchema> schema;  // what input 1's first line says the sweep is
  for (std::size_t s = 0; s < shards.size(); ++s) {
    const std::vector<std::string> lines = lines_of(shards[s]);
    const std::string which = "input " + std::to_string(s + 1);
    if (lines.size() < 2 || lines[0].rfind("# mintime sweep: ", 0) != 0)
      throw InvalidInput("inputs", which, "is not a mintime sweep CSV");
    if (s == 0) {
      first_line = lines[0];
      header = lines[1];
      schema.emplace(parse_sweep_parameter_line(first_line, which + " line 1"), header, which + " line 1");
    } else if (lines[0] != first_line || lines[1] != header) {
      throw InvalidInput("inputs", which, "is of another sweep (its parameters differ from input 1's)");
    }
    for (std::size_t k = 2; k < lines.size(); ++k) {
      const std::string where = which + " line " + std::to_string(k + 1);
      const std::size_t index = whole_number(lines[k].substr(0, lines[k].find(',')), where);
      schema->check(lines[k], index, where);
      if (!rows.emplace(index, lines[k]).second)
        throw InvalidInput("inputs", which, "repeats state " + std::to_string(index));
    }
  }
  const std::size_t expected = schema->states();
  for (std::size_t k = 0; k < expected; ++k)
    if (rows.count(k) == 0)
      throw InvalidInput("inputs", "state " + std::to_string(k),
                         "is missing: " + std::to_string(rows.size()) + " of " + std::to_string(expected) +
                             " states given (a shard left out?)");
  if (rows.size() != expected)
    throw InvalidInput("inputs", std::to_string(rows.size()) + " states", "more than the grid's " +
                                                                      std::to_string(expected));
  std::string csv = first_line + "\n" + header + "\n";
  for (const auto& [index, line] : rows) csv += line + "\n";
  return csv;
}

SweepSummary summarize_sweep_csv(const std::string& csv) {
  const std::vector<std::string> lines = lines_of(csv);
  SweepSummary s;
  if (lines.size() < 2) return s;
  const std::vector<std::string> header = split(lines[1], ',');
  auto column = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  };
  const std::size_t verdict = column("verdict"), failed = column("failed_checks");
  const std::size_t gap = column("relative_gap"), loop = column("closed_loop_relative_gap");
  std::set<std::string> names;
  for (std::size_t k = 2; k < lines.size(); ++k) {
    const std::vector<std::string> f = split(lines[k], ',');
    if (f.size() < header.size()) continue;
    ++s.states;
    const std::string& v = f[verdict];
    if (v == "pass") ++s.passed;
    if (v == "fail") ++s.failed;
    if (v == "unverified") ++s.unverified;
    if (v == "skipped") ++s.skipped;
    for (const std::string& name : split(f[failed], ';'))
      if (!name.empty()) names.insert(name);
    const double g = field_number(f[gap]), l = field_number(f[loop]);
    if (std::isfinite(g)) s.worst_collocation_gap = std::max(s.worst_collocation_gap, std::abs(g));
    if (std::isfinite(l)) s.worst_closed_loop_gap = std::max(s.worst_closed_loop_gap, std::abs(l));
  }
  s.failed_checks.assign(names.begin(), names.end());
  // Nothing verified (no state, or only the target) is not a pass.
  s.verdict = s.failed > 0                                       ? CheckStatus::Fail
              : s.unverified > 0 || s.passed == 0                ? CheckStatus::Unverified
                                                                 : CheckStatus::Pass;
  return s;
}

void write_sweep_heat_maps(const std::string& csv, const std::string& csv_path, const std::string& directory,
                           OutputTransaction& outputs) {
  // Cell half-widths from the distinct grid coordinates of the sweep.
  const std::vector<std::string> lines = lines_of(csv);
  std::set<double> x1s, x2s;
  const std::vector<std::string> header = lines.size() > 1 ? split(lines[1], ',') : std::vector<std::string>{};
  const auto x1 = static_cast<std::size_t>(std::find(header.begin(), header.end(), "x1") - header.begin());
  const auto x2 = static_cast<std::size_t>(std::find(header.begin(), header.end(), "x2") - header.begin());
  for (std::size_t k = 2; k < lines.size(); ++k) {
    const std::vector<std::string> f = split(lines[k], ',');
    if (f.size() <= std::max(x1, x2)) continue;
    x1s.insert(field_number(f[x1]));
    x2s.insert(field_number(f[x2]));
  }
  auto half_cell = [](const std::set<double>& v) {
    return v.size() > 1 ? (*v.rbegin() - *v.begin()) / (2.0 * static_cast<double>(v.size() - 1)) : 0.5;
  };
  const std::string data = gnuplot_quote(csv_path);
  const double dx = half_cell(x1s), dy = half_cell(x2s);
  std::string law;
  if (!lines.empty())
    law = ", law " +
          std::visit([](const auto& p) { return p.law; }, parse_sweep_parameter_line(lines[0], "the sweep CSV"));
  std::string ranges;
  if (!x1s.empty() && !x2s.empty())
    ranges = "set xrange [" + format_value(*x1s.begin() - dx) + ":" + format_value(*x1s.rbegin() + dx) +
             "]\nset yrange [" + format_value(*x2s.begin() - dy) + ":" + format_value(*x2s.rbegin() + dy) + "]\n";
  const std::string common = ranges +
      "set datafile separator ','\nset datafile commentschars '#'\nset key above\n"
      "set xlabel 'x1 = e (rad)'\nset ylabel 'x2 = de/dt (rad/s)'\nset palette rgbformulae 33,13,10\n"
      "dx = " + format_value(dx) + "\ndy = " + format_value(dy) + "\n"
      "failed(col) = strcol('verdict') eq 'fail' ? column(col) : NaN\n";
  auto map = [&](const std::string& name, const std::string& column, const std::string& title,
                 const std::string& label) {
    // log10 of a zero gap is −inf; 1e-17 floors it below double precision.
    const std::string commands =
        common + "set title " + gnuplot_quote(title + law) + " noenhanced\nset cblabel " + gnuplot_quote(label) +
        " noenhanced\nplot " + data + " using 'x1':'x2':(dx):(dy):(log10(abs(column('" + column +
        "')) + 1e-17)) with boxxyerror fs solid 1.0 noborder lc palette title '', " + data +
        " using 'x1':(failed('x2')) with points pt 2 ps 1.5 lc rgb 'black' title 'a check failed'\n";
    render_figure(commands, directory + "/" + name, outputs);
  };
  map("collocation_gap", "relative_gap",
      "Relative gap |tf - T| / T: Hermite-Simpson collocation vs the optimum",
      "log10 |tf_HS - T| / T");
  map("closed_loop_gap", "closed_loop_relative_gap",
      "Relative gap |arrival - T| / T: the law in closed loop vs the optimum",
      "log10 |arrival - T| / T");
}

}  // namespace mintime
