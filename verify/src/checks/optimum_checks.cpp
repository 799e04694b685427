#include <algorithm>
#include <cmath>
#include <limits>

#include "mintime/printf_string.hpp"
#include "problem_checks.hpp"

namespace mintime::detail {
namespace {
constexpr double nan = std::numeric_limits<double>::quiet_NaN();
}  // namespace

namespace {

// The Hermite–Simpson mesh's intervals, and how reports name it.
int hermite_simpson_intervals(const SolveResult& hs) {
  return static_cast<int>(std::count(hs.is_node.begin(), hs.is_node.end(), true)) - 1;
}

// The optimum the checks use: the refined one where there is one, else Hermite–Simpson's.
OptimumEstimate optimum_estimate(const OptimumSearch& s, const Problem& problem, const Eigen::VectorXd& band,
                                 double Ts, double refined_tolerance) {
  OptimumEstimate e;
  const SolveResult& hs = s.hermite_simpson;
  const RefinementResult& r = s.refined;
  const int n_hs = hermite_simpson_intervals(hs);
  if (r.status == RefinementStatus::Refined) {
    e.time = r.final_time;
    e.error = refined_tolerance;
    e.source = "refined";
    for (const auto& sw : r.switch_times) e.switches += static_cast<int>(sw.size());
    e.arrival = band_entry_time(problem, r.trajectory, band, Ts);
  } else if (s.hermite_simpson_converged > 0) {
    for (int j = 0; j < problem.control_count(); ++j)
      e.switches += static_cast<int>(control_switch_times(hs, j, 1e-6).size());
    e.time = hs.final_time;
    e.error = collocation_time_tolerance(hs.final_time, e.switches, n_hs);
    e.source = "Hermite-Simpson N = " + std::to_string(n_hs);
    e.arrival = band_entry_time(problem, hs, band, Ts);
  } else {
    e.time = nan;
  }
  return e;
}

// optimum.trapezoidal_agrees: the finest mesh's tf against the reference, within the sequence's
// last change: for any convergence of order p ≥ 1 the finest error is |tf_N − tf_N/2|/(2^p − 1), at
// most that change. (Richardson's extrapolation is reported, not trusted: with switches inside
// intervals the error is not smooth in h, and on the oscillator of docs/examples/03 the
// extrapolated tf was further from the optimum than its own estimate.) Whether it agrees.
bool add_trapezoidal_agreement(const OptimumSearch& s, const OptimumEstimate& e, std::vector<Check>& checks) {
  if (s.trapezoidal_times.size() != s.trapezoidal_meshes.size()) {
    checks.push_back(unverified_check(Verifier::General, "optimum.trapezoidal_agrees", nan, s.trapezoidal_failure));
    return false;
  }
  if (!std::isfinite(e.time)) return true;
  const std::size_t k = s.trapezoidal_times.size() - 1;
  const int n = s.trapezoidal_meshes.back();
  const double finest = s.trapezoidal_times[k];
  const double tol = std::abs(finest - s.trapezoidal_times[k - 1]) + e.error + 1e-8;
  const double d = finest - e.time;
  const bool ok = std::abs(d) <= tol;
  checks.push_back(catalog_check(
      Verifier::General, "optimum.trapezoidal_agrees", ok ? CheckStatus::Pass : CheckStatus::Unverified, d, tol,
      printf_string("tf = %.10f s at N = %d (Richardson %.10f s", finest, n, s.trapezoidal.final_time) +
          printf_string(", observed order %.3f); against ", s.trapezoidal.order) + e.source));
  return ok;
}

}  // namespace

OptimumEstimate add_optimum_checks(const OptimumSearch& s, const Problem& problem, const Eigen::VectorXd& band,
                                   double Ts, std::vector<Check>& checks) {
  const SolveResult& hs = s.hermite_simpson;
  const bool hs_converged = s.hermite_simpson_converged > 0;
  const int n_hs = hermite_simpson_intervals(hs);
  const std::string hs_name = "Hermite-Simpson N = " + std::to_string(n_hs);
  const RefinementResult& r = s.refined;
  // The refinement's tf: the arc NLP meets x(tf) to 1e-13, which moves tf by |ν|·1e-13, plus
  // the integrator's own error as its first-order effect on tf.
  const double refined_tolerance = 1e-10 + r.final_time_error;
  OptimumEstimate e = optimum_estimate(s, problem, band, Ts, refined_tolerance);
  checks.push_back(r.certified()
                       ? judged_check(Verifier::General, "optimum.refined", true, r.final_time, refined_tolerance,
                                      printf_string("tf = %.15f s from Hermite-Simpson N = %d", r.final_time,
                                                    s.refined_from_intervals) +
                                          printf_string("'s %.10f s", r.collocation_final_time))
                       : unverified_check(Verifier::General, "optimum.refined", refined_tolerance,
                                          r.status == RefinementStatus::Refined
                                              ? "refined, but its Pontryagin certificate does not hold (pontryagin.*)"
                                              : to_string(r.status) + ": " + r.reason));
  if (!hs_converged)
    checks.push_back(unverified_check(Verifier::General, "optimum.hermite_simpson", nan,
                                      hs_name + " converged from none of " + std::to_string(s.hermite_simpson_starts) +
                                          " starts: " + hs.solver_status));
  // Agreement of the independent methods: collocation against the refined arcs (solved by
  // shooting), each within its own bang-bang overestimate. A larger difference is two different
  // local optima or a solve gone wrong: the optimum is then not trusted, and nothing passes.
  bool agree = r.certified();
  if (r.certified() && hs_converged) {
    const double tol = hermite_simpson_agreement_tolerance(r.final_time, e.switches, n_hs);
    const double d = hs.final_time - r.final_time;
    const bool ok = std::abs(d) <= tol;
    agree = agree && ok;
    checks.push_back(catalog_check(Verifier::General, "optimum.hermite_simpson_agrees",
                                   ok ? CheckStatus::Pass : CheckStatus::Unverified, d, tol,
                                   printf_string("tf = %.10f s at N = %d, best of %d converged starts of %d",
                                                 hs.final_time, n_hs, s.hermite_simpson_converged,
                                                 s.hermite_simpson_starts) +
                                       s.hermite_simpson_coarser));
  }
  if (!s.trapezoidal_meshes.empty()) agree = add_trapezoidal_agreement(s, e, checks) && agree;
  e.trusted = agree;
  return e;
}

void add_pontryagin_checks(const OptimumSearch& s, std::vector<Check>& checks) {
  const RefinementResult& r = s.refined;
  if (r.status != RefinementStatus::Refined) {
    checks.push_back(unverified_check(Verifier::General, "pontryagin.certificate", nan,
                                      "no refined optimum to check: " + to_string(r.status) + ": " + r.reason));
    return;
  }
  for (const CertificateCondition& c : r.certificate.conditions)
    checks.push_back(catalog_check(Verifier::General, "pontryagin." + c.name,
                                   c.passed ? CheckStatus::Pass : CheckStatus::Unverified, c.value, c.tolerance,
                                   c.passed ? c.detail : "the optimum found fails it: " + c.detail));
}

GapOutcome judge_gap(const std::optional<double>& law_arrival, const OptimumEstimate& o, double tolerance) {
  if (!law_arrival) return {CheckStatus::Fail, std::numeric_limits<double>::infinity(), "the law never arrives"};
  if (!o.arrival) return {CheckStatus::Unverified, nan, "no optimum whose arrival to compare with"};
  const double gap = *law_arrival - *o.arrival;
  const double margin = tolerance + o.error;
  const std::string times = printf_string("law %.6f s, optimum %.6f s (", *law_arrival, *o.arrival) + o.source +
                            printf_string(", tf = %.9f s)", o.time);
  // Later than even an untrusted optimum: the optimum found is a feasible motion, so the law is
  // not time-optimal whatever the true optimum is.
  if (gap > margin) return {CheckStatus::Fail, gap, times + ": the law arrives measurably late"};
  if (gap < -margin)
    return {CheckStatus::Unverified, gap, times + ": the law is faster than the optimum found, which is therefore local "
                                               "or not converged"};
  if (!o.trusted) return {CheckStatus::Unverified, gap, times + ": the optimum is not certified by both methods"};
  return {CheckStatus::Pass, gap, times};
}

}  // namespace mintime::detail
