#include "mintime/problem_verification.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "mintime/error.hpp"
#include "mintime/printf_string.hpp"
#include "problem_checks.hpp"
#include "version.hpp"

namespace mintime {

void validate(const ProblemVerificationOptions& o, int n) {
  validate(o.closed_loop, n, "closed_loop.");
  validate(o.optimum, "optimum.");
  require_finite("gap_tolerance", o.gap_tolerance);
  if (o.gap_tolerance < 0.0) throw InvalidInput("gap_tolerance", format_value(o.gap_tolerance), "must not be negative");
  if (o.sample_lower.size() != o.sample_upper.size())
    throw InvalidInput("sample_upper", std::to_string(o.sample_upper.size()) + " values",
                       "must have as many as sample_lower (" + std::to_string(o.sample_lower.size()) + ")");
  if (o.sample_lower.size() != 0 && o.sample_lower.size() != n)
    throw InvalidInput("sample_lower", std::to_string(o.sample_lower.size()) + " values",
                       "needs one per state (" + std::to_string(n) + ") or none");
  for (Eigen::Index i = 0; i < o.sample_lower.size(); ++i) {
    const std::string lower = "sample_lower[" + std::to_string(i) + "]";
    const std::string upper = "sample_upper[" + std::to_string(i) + "]";
    require_finite(lower, o.sample_lower(i));
    require_finite(upper, o.sample_upper(i));
    if (!(o.sample_lower(i) < o.sample_upper(i)))
      throw InvalidInput(lower, format_value(o.sample_lower(i)), "must be below " + upper);
  }
  if (o.coverage_samples < 0 || o.coverage_samples > 1000000)
    throw InvalidInput("coverage_samples", std::to_string(o.coverage_samples), "must be between 0 and 1000000");
  if (o.hjb_samples < 0 || o.hjb_samples > 1000000)
    throw InvalidInput("hjb_samples", std::to_string(o.hjb_samples), "must be between 0 and 1000000");
}

Problem starting_at(const Problem& problem, const Eigen::VectorXd& x0) {
  if (x0.size() != problem.state_count())
    throw InvalidInput("x0", std::to_string(x0.size()) + " values", "needs one per state (" +
                                                                       std::to_string(problem.state_count()) + ")");
  Problem p = problem;
  for (Eigen::Index i = 0; i < x0.size(); ++i) {
    require_finite("x0[" + std::to_string(i) + "]", x0(i));
    p.bounds.initial[static_cast<std::size_t>(i)] = BoundaryCondition::fixed(x0(i));
  }
  return p;
}

namespace detail {

Eigen::VectorXd fixed_initial_state(const Problem& p) {
  Eigen::VectorXd x0(p.state_count());
  for (int i = 0; i < p.state_count(); ++i) {
    const BoundaryCondition& c = p.bounds.initial[static_cast<std::size_t>(i)];
    if (!c.is_fixed())
      throw InvalidInput("problem.bounds.initial[" + std::to_string(i) + "]",
                         "[" + format_value(c.lower) + ", " + format_value(c.upper) + "]",
                         "is free: a law is verified from a fixed initial state");
    x0(i) = c.lower;
  }
  return x0;
}

void require_minimum_time(const Problem& p) {
  if (const std::string why = not_minimum_time(p); !why.empty())
    throw InvalidInput("problem", p.name, why + ": a law is verified against a minimum-time problem");
}

StateOutcome run_state(const Problem& problem, const LawUnderTest& law, const ProblemVerificationOptions& o,
                       const OptimumSearchOptions& search, std::vector<Check>* checks) {
  StateOutcome s;
  const Eigen::VectorXd x0 = fixed_initial_state(problem);
  const double Ts = o.closed_loop.sample_period;
  // Before the search, at the scale of the problem's final-time guess (the horizon is 3 T* + 1 s;
  // the closed loop checks its own): a period too fine is refused before anything is sampled.
  const double scale =
      o.closed_loop.horizon > 0.0 ? o.closed_loop.horizon : 3.0 * problem.initial_guess.final_time + 1.0;
  require_integration_budget(scale, Ts, o.closed_loop.substeps, closed_loop_fields);
  s.search = search_optimum(problem, search);
  // Without a band given, from the optimum's rates (collocation points and refined arcs); without
  // an optimum, from the rates at x0 under the box's upper bounds (the run still says whether
  // the law arrives at all).
  s.band = o.closed_loop.arrival_band;
  if (s.band.size() == 0) {
    SolveResult rates = s.search.hermite_simpson;
    if (s.search.hermite_simpson_converged == 0) {
      rates.times = Eigen::VectorXd::Zero(1);
      rates.states = x0.transpose();
      rates.controls.resize(1, problem.control_count());
      for (int j = 0; j < problem.control_count(); ++j) {
        const Bound& b = problem.bounds.controls[static_cast<std::size_t>(j)];
        rates.controls(0, j) = std::isfinite(b.upper) ? b.upper : std::isfinite(b.lower) ? b.lower : 0.0;
      }
    }
    const bool refined = s.search.refined.status == RefinementStatus::Refined;
    s.band = derived_arrival_band(problem, rates, refined ? s.search.refined.trajectory : BangBangTrajectory{}, Ts);
  }
  std::vector<Check> scratch;
  s.optimum = add_optimum_checks(s.search, problem, s.band, Ts, checks ? *checks : scratch);
  // Long enough for a law three times slower than the optimum (or than the largest tf allowed).
  const double reference = std::isfinite(s.optimum.time) ? s.optimum.time : problem.bounds.final_time_max;
  s.horizon = o.closed_loop.horizon > 0.0 ? o.closed_loop.horizon : 3.0 * reference + 1.0;
  ClosedLoopOptions loop = o.closed_loop;
  loop.horizon = s.horizon;
  loop.arrival_band = s.band;
  const std::unique_ptr<ControlLaw> instance = instantiate(law, problem.state_count(), problem.control_count());
  s.run = run_closed_loop(problem, *instance, x0, loop);
  s.gap_tolerance = o.gap_tolerance > 0.0 ? o.gap_tolerance : derived_gap_tolerance(problem, s.optimum.switches, Ts);
  s.gap = judge_gap(s.run.arrival, s.optimum, s.gap_tolerance);
  return s;
}

}  // namespace detail

namespace {

// Which states the coverage sample covers, or why it covers none.
std::string coverage_statement(const ProblemVerificationOptions& o, bool derived) {
  if (o.coverage_samples == 0) return "off (coverage_samples = 0): the law is checked from x0 only";
  return std::to_string(o.coverage_samples) + " seeded states over the box " + detail::format_state(o.sample_lower) +
         " to " + detail::format_state(o.sample_upper) +
         (derived ? " (derived: the span of the optimum from x0, widened by half of it on each side)" : "");
}

// Where component i of the target is: its fixed value, or x0's clamped into its range.
double target_component(const Problem& p, const Eigen::VectorXd& x0, int i) {
  const BoundaryCondition& c = p.bounds.final[static_cast<std::size_t>(i)];
  return std::clamp(x0(i), c.lower, c.upper);
}

// The coverage box when none is given: the span of the optimum's states (Hermite–Simpson's
// points; x0 and the target without one), widened by half of it on each side (by half of the
// widest span where a component does not move), within the state bounds.
void derive_sample_box(const Problem& p, const OptimumSearch& search, const Eigen::VectorXd& x0,
                       ProblemVerificationOptions& o) {
  const int n = p.state_count();
  Eigen::VectorXd lo = x0, hi = x0;
  for (int i = 0; i < n; ++i) {
    lo(i) = std::min(lo(i), target_component(p, x0, i));
    hi(i) = std::max(hi(i), target_component(p, x0, i));
  }
  if (search.hermite_simpson_converged > 0) {
    lo = lo.cwiseMin(search.hermite_simpson.states.colwise().minCoeff().transpose());
    hi = hi.cwiseMax(search.hermite_simpson.states.colwise().maxCoeff().transpose());
  }
  const double widest = (hi - lo).maxCoeff();
  for (int i = 0; i < n; ++i) {
    const double pad = 0.5 * (hi(i) > lo(i) ? hi(i) - lo(i) : widest);
    const Bound& b = p.bounds.states[static_cast<std::size_t>(i)];
    lo(i) = std::max(lo(i) - pad, b.lower);
    hi(i) = std::min(hi(i) + pad, b.upper);
  }
  o.sample_lower = lo;
  o.sample_upper = hi;
}

}  // namespace

ProblemVerification verify_problem(const Problem& problem, const LawUnderTest& law,
                                   const ProblemVerificationOptions& o) {
  validate(problem);
  detail::require_minimum_time(problem);
  const int n = problem.state_count(), m = problem.control_count();
  validate(o, n);
  (void)instantiate(law, n, m);  // a law that does not fit is bad input before any run
  ProblemVerification r;
  r.problem_name = problem.name;
  r.law_name = law.name;
  r.initial_state = detail::fixed_initial_state(problem);
  if (is_target(problem.bounds, r.initial_state))
    throw InvalidInput("x0", detail::format_state(r.initial_state), "is the target: nothing to verify");

  std::vector<Check> optimum_checks;
  ProblemVerificationOptions recorded = o;  // x0's run is kept, sample by sample
  recorded.closed_loop.record = true;
  const detail::StateOutcome s = detail::run_state(problem, law, recorded, o.optimum, &optimum_checks);
  r.options = o;
  const bool derived = o.sample_lower.size() == 0;
  if (derived) derive_sample_box(problem, s.search, r.initial_state, r.options);
  r.coverage = coverage_statement(r.options, derived);
  r.law_arrival = s.run.arrival;
  r.closed_loop = s.run.trajectory;
  r.optimum_time = s.optimum.time;
  r.optimum_arrival = s.optimum.arrival;
  r.gap_tolerance = s.gap_tolerance;
  r.arrival_band = s.band;
  detail::add_closed_loop_checks(s.run, problem, s.horizon, r.checks);
  r.checks.insert(r.checks.end(), optimum_checks.begin(), optimum_checks.end());
  r.checks.push_back(
      catalog_check(Verifier::General, "gap.arrival", s.gap.status, s.gap.gap, s.gap_tolerance,
                    o.gap_tolerance > 0.0 ? "tolerance given (gap_tolerance); " + s.gap.detail : s.gap.detail));
  detail::add_pontryagin_checks(s.search, r.checks);
  detail::add_claimed_value_checks(problem, law, s.search, s.optimum, r.options, r.checks);
  detail::add_coverage_check(problem, law, r.options, s.search.hermite_simpson, r.checks, r.coverage_states);
  r.verdict = verdict_of(r.checks);
  return r;
}

nlohmann::json to_json(const ProblemVerification& r) {
  const auto optional = [](const std::optional<double>& v) { return v ? nlohmann::json(*v) : nlohmann::json(nullptr); };
  nlohmann::json checks = nlohmann::json::array();
  for (const Check& c : r.checks) checks.push_back(to_json(c));
  const ProblemVerificationOptions& o = r.options;
  const auto vector = [](const Eigen::VectorXd& v) { return std::vector<double>(v.data(), v.data() + v.size()); };
  const auto number = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
  nlohmann::json coverage_states = nlohmann::json::array();
  for (const CoverageState& s : r.coverage_states)
    coverage_states.push_back({{"x0", vector(s.x0)},
                               {"law_arrival", optional(s.law_arrival)},
                               {"optimum_arrival", optional(s.optimum_arrival)},
                               {"gap", number(s.gap)},
                               {"tolerance", s.tolerance},
                               {"status", to_string(s.status)},
                               {"reason", s.reason}});
  return {{"command", "verify"},
          {"problem", r.problem_name},
          {"law", r.law_name},
          {"verdict", to_string(r.verdict)},
          {"seed", o.seed},
          {"initial_state", vector(r.initial_state)},
          {"law_arrival", optional(r.law_arrival)},
          {"optimum_time", std::isfinite(r.optimum_time) ? nlohmann::json(r.optimum_time) : nlohmann::json(nullptr)},
          {"optimum_arrival", optional(r.optimum_arrival)},
          {"gap", r.law_arrival && r.optimum_arrival ? nlohmann::json(*r.law_arrival - *r.optimum_arrival)
                                                     : nlohmann::json(nullptr)},
          {"gap_tolerance", r.gap_tolerance},
          {"coverage", r.coverage},
          {"coverage_states", coverage_states},
          {"parameters",
           {{"sample_period", o.closed_loop.sample_period},
            {"substeps", o.closed_loop.substeps},
            {"arrival_band", vector(r.arrival_band)},
            {"trapezoidal_meshes", o.optimum.trapezoidal_meshes},
            {"hermite_simpson_intervals", o.optimum.hermite_simpson_intervals},
            {"final_time_factors", o.optimum.final_time_factors},
            {"sample_lower", vector(o.sample_lower)},
            {"sample_upper", vector(o.sample_upper)},
            {"coverage_samples", o.coverage_samples},
            {"hjb_samples", o.hjb_samples}}},
          {"software", {{"mintime", mintime_version()}, {"eigen", eigen_version()}, {"compiler", compiler_version()}}},
          {"checks", checks}};
}

std::string format_table(const ProblemVerification& r) {
  std::ostringstream out;
  std::string line;
  const auto time = [](const std::optional<double>& t) {
    return t ? printf_string("%.6f s", *t) : std::string("never");
  };
  out << "mintime verify: problem " << r.problem_name << ", law " << r.law_name << ", seed " << r.options.seed << "\n";
  out << "x0 = " << detail::format_state(r.initial_state) << ": the law arrives " << time(r.law_arrival)
      << ", the optimum " << time(r.optimum_arrival)
      << (std::isfinite(r.optimum_time) ? printf_string(" (tf = %.9f s)", r.optimum_time) : std::string()) << "\n";
  for (const Check& c : r.checks) {
    line =
        printf_string("  %-36s %-10s %11s  tol %-11s %s\n", c.name.c_str(), to_string(c.status).c_str(),
                      std::isfinite(c.value) ? printf_string("%+.3e", c.value).c_str() : "-",
                      std::isfinite(c.tolerance) ? printf_string("%.4g", c.tolerance).c_str() : "-", c.detail.c_str());
    out << line;
  }
  out << "coverage: " << r.coverage << "\n";
  if (!r.coverage_states.empty()) out << "  " << "coverage states, failing first:\n";
  for (const CoverageState& s : r.coverage_states)
    out << printf_string("    %-10s %11s  tol %-9.4g ", to_string(s.status).c_str(),
                         std::isfinite(s.gap) ? printf_string("%+.3e", s.gap).c_str() : "-", s.tolerance)
        << "x0 = " << detail::format_state(s.x0) << ": " << s.reason << "\n";
  const bool off = r.coverage.rfind("off", 0) == 0;
  out << "verdict: " << to_string(r.verdict) << (off ? " (from x0 only: coverage off)" : "") << "\n";
  return out.str();
}

}  // namespace mintime
