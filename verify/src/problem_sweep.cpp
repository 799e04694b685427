#include "mintime/problem_sweep.hpp"

#include <cmath>
#include <limits>
#include <sstream>

#include "check_text.hpp"
#include "mintime/check_catalog.hpp"
#include "mintime/error.hpp"
#include "mintime/random.hpp"
#include "mintime/sweep_parameter_line.hpp"
#include "problem_checks.hpp"
#include "process_pool.hpp"
#include "sweep_budget.hpp"
#include "version.hpp"

namespace mintime {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

nlohmann::json optional_json(const std::optional<double>& v) { return v ? nlohmann::json(*v) : nlohmann::json(nullptr); }
std::optional<double> optional_from(const nlohmann::json& j) {
  return j.is_null() ? std::nullopt : std::optional<double>(j.get<double>());
}

// A worker's result: one state's figures and checks, as JSON text.
std::string row_to_text(const ProblemVerification& r) {
  nlohmann::json checks = nlohmann::json::array();
  for (const Check& c : r.checks) checks.push_back(to_json(c));
  return nlohmann::json{{"optimum_time", std::isfinite(r.optimum_time) ? nlohmann::json(r.optimum_time) : nullptr},
                        {"law_arrival", optional_json(r.law_arrival)},
                        {"optimum_arrival", optional_json(r.optimum_arrival)},
                        {"gap_tolerance", r.gap_tolerance},
                        {"checks", checks}}
      .dump();
}

using detail::csv_number;
using detail::timed_out_checks;
using detail::validate_state_seconds;
std::string csv_number(const std::optional<double>& v) { return v ? format_value(*v) : ""; }

std::string parameter_line(const ProblemSweepReport& r, int n) {
  const ProblemSweepOptions& o = r.options;
  const ProblemVerificationOptions& v = o.verification;
  return sweep_parameter_line(ProblemSweepParameters{.problem = r.problem_name,
                                                     .law = r.law_name,
                                                     .lower = v.sample_lower,
                                                     .upper = v.sample_upper,
                                                     .samples = o.samples,
                                                     .seed = v.seed,
                                                     .points = o.points,
                                                     .states = r.total_states,
                                                     .n = n,
                                                     .sample_period = v.closed_loop.sample_period,
                                                     .substeps = v.closed_loop.substeps,
                                                     .hermite_simpson_intervals = v.optimum.hermite_simpson_intervals,
                                                     .trapezoidal_meshes = v.optimum.trapezoidal_meshes,
                                                     .version = mintime_version()});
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
        if (is_target(at.bounds, states[mine[m]])) return "skipped";
        return row_to_text(verify_problem(at, law, per_state));
      },
      progress, JobBudget{o.state_seconds, "timeout"});

  ProblemSweepReport report{problem.name, law.name, o, states.size(), {}, CheckStatus::Pass};
  std::vector<Check> all;
  for (std::size_t m = 0; m < mine.size(); ++m) {
    ProblemSweepRow row;
    row.index = mine[m];
    row.x0 = states[mine[m]];
    row.skipped = results[m] == "skipped";
    row.optimum_time = row.hermite_simpson_time = nan;
    if (results[m] == "timeout") {
      row.gap_tolerance = nan;
      row.checks = timed_out_checks(Verifier::General, o.state_seconds);
    } else if (!row.skipped) {
      const nlohmann::json j = nlohmann::json::parse(results[m]);
      if (!j["optimum_time"].is_null()) row.optimum_time = j["optimum_time"].get<double>();
      row.law_arrival = optional_from(j["law_arrival"]);
      row.optimum_arrival = optional_from(j["optimum_arrival"]);
      row.gap_tolerance = j["gap_tolerance"].get<double>();
      for (const auto& c : j["checks"]) row.checks.push_back(check_from_json(c));
      if (const Check* hs = find_check(row.checks, "optimum.hermite_simpson_agrees"))
        row.hermite_simpson_time = row.optimum_time + hs->value;
    }
    row.verdict = row.skipped ? CheckStatus::Pass : verdict_of(row.checks);
    all.insert(all.end(), row.checks.begin(), row.checks.end());
    report.rows.push_back(std::move(row));
  }
  // Nothing verified is not a pass.
  report.verdict = all.empty() ? CheckStatus::Unverified : verdict_of(all);
  return report;
}

std::string problem_sweep_csv(const ProblemSweepReport& report) {
  const int n = static_cast<int>(report.options.verification.sample_lower.size());
  std::string csv = parameter_line(report, n) + "\nindex";
  for (int i = 0; i < n; ++i) {
    csv += ",x";
    csv += std::to_string(i + 1);
  }
  csv += ",optimum_time,law_arrival,gap,gap_tolerance,relative_gap,closed_loop_relative_gap,verdict,failed_checks";
  for (const std::string& name : problem_sweep_check_names()) {
    csv += ',';
    csv += name;
    csv += ".status,";
    csv += name;
    csv += ".value";
  }
  csv += "\n";
  for (const ProblemSweepRow& r : report.rows) {
    std::string failed;
    for (const Check& c : r.checks)
      if (c.status == CheckStatus::Fail) {
        if (!failed.empty()) failed += ';';
        failed += c.name;
      }
    const double T = r.optimum_time;
    const double gap = r.law_arrival && r.optimum_arrival ? *r.law_arrival - *r.optimum_arrival : nan;
    // Field by field: GCC 12 warns falsely (-Wrestrict) on chains of literal + std::string.
    const std::vector<std::string> fields = {
        csv_number(T), csv_number(r.law_arrival), csv_number(gap), r.skipped ? "" : format_value(r.gap_tolerance),
        csv_number((r.hermite_simpson_time - T) / T), csv_number(gap / T),
        r.skipped ? "skipped" : to_string(r.verdict), failed};
    csv += std::to_string(r.index);
    const auto field = [&](const std::string& f) {
      csv += ',';
      csv += f;
    };
    for (int i = 0; i < n; ++i) field(format_value(r.x0(i)));
    for (const std::string& f : fields) field(f);
    for (const std::string& name : problem_sweep_check_names()) {
      const Check* c = find_check(r.checks, name);
      field(c ? to_string(c->status) : "-");
      field(c ? csv_number(c->value) : "");
    }
    csv += "\n";
  }
  return csv;
}

}  // namespace mintime
