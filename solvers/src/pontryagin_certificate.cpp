#include "mintime/pontryagin_certificate.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "mintime/arc_integrator.hpp"
#include "mintime/error.hpp"
#include "mintime/printf_string.hpp"
#include "point_evaluator.hpp"

namespace mintime {
namespace {

using detail::PointEvaluator;

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

void require_sizes(const Problem& problem, const BangBangTrajectory& t, const Eigen::VectorXd& nu) {
  const int n = problem.state_count(), m = problem.control_count();
  if (t.initial_state.size() != n)
    throw InvalidInput("trajectory.initial_state.size()", std::to_string(t.initial_state.size()),
                       "must equal the model's " + std::to_string(n));
  if (nu.size() != n)
    throw InvalidInput("terminal_multipliers.size()", std::to_string(nu.size()), "must equal the model's " + std::to_string(n));
  if (t.arcs.empty()) throw InvalidInput("trajectory.arcs", "[]", "needs at least one arc");
  for (std::size_t k = 0; k < t.arcs.size(); ++k) {
    const BangBangArc& a = t.arcs[k];
    const std::string field = "trajectory.arcs[" + std::to_string(k) + "]";
    if (a.control.size() != m)
      throw InvalidInput(field + ".control.size()", std::to_string(a.control.size()),
                         "must equal the model's " + std::to_string(m));
    require_non_negative(field + ".duration", a.duration);
    if (a.steps < 1) throw InvalidInput(field + ".steps", std::to_string(a.steps), "must be positive");
  }
}

}  // namespace

bool PontryaginCertificate::passed() const {
  return !conditions.empty() &&
         std::all_of(conditions.begin(), conditions.end(), [](const CertificateCondition& c) { return c.passed; });
}

namespace {

// Phase 1: the trajectory at every step point of at least samples_per_arc per arc, and λ
// integrated backward from ν through each step's Jacobian (λᵢ = Mᵢᵀ λᵢ₊₁), with H and σ there.
// Returns, per arc, the index of its first sample.
std::vector<Eigen::Index> sample_trajectory(const Problem& problem, const BangBangTrajectory& trajectory,
                                            const Eigen::VectorXd& nu, int samples_per_arc,
                                            PontryaginCertificate& cert) {
  const int n = problem.state_count(), m = problem.control_count();
  const ArcIntegrator integrator(*problem.functions);
  const std::size_t arcs = trajectory.arcs.size();
  std::vector<ArcPath> paths;
  Eigen::VectorXd x = trajectory.initial_state;
  for (const BangBangArc& a : trajectory.arcs) {
    paths.push_back(integrator.path(x, a.control, a.duration, std::max(a.steps, samples_per_arc)));
    x = paths.back().states.bottomRows(1).transpose();
  }
  std::vector<Eigen::MatrixXd> lambdas(arcs);
  Eigen::VectorXd lambda = nu;
  for (std::size_t k = arcs; k-- > 0;) {
    const ArcPath& p = paths[k];
    Eigen::MatrixXd& l = lambdas[k];
    l.resize(p.states.rows(), n);
    l.row(l.rows() - 1) = lambda.transpose();
    for (Eigen::Index i = l.rows() - 1; i-- > 0;)
      l.row(i) = (p.step_jacobians[static_cast<std::size_t>(i)].transpose() * l.row(i + 1).transpose()).transpose();
    lambda = l.row(0).transpose();
  }
  Eigen::Index rows = 0;
  for (const ArcPath& p : paths) rows += p.states.rows();
  cert.times.resize(rows);
  cert.states.resize(rows, n);
  cert.costates.resize(rows, n);
  cert.switching_functions.resize(rows, m);
  cert.hamiltonian.resize(rows);
  PointEvaluator point(*problem.functions);
  std::vector<Eigen::Index> arc_first(arcs);
  Eigen::Index r = 0;
  for (std::size_t k = 0; k < arcs; ++k) {
    arc_first[k] = r;
    const double t0 = trajectory.arc_start(k);
    for (Eigen::Index i = 0; i < paths[k].states.rows(); ++i, ++r) {
      const Eigen::VectorXd xi = paths[k].states.row(i).transpose();
      const Eigen::VectorXd li = lambdas[k].row(i).transpose();
      point.at(xi, trajectory.arcs[k].control);
      double h = 1.0;
      for (int c = 0; c < n; ++c) h += li(c) * point.f(c);
      cert.times(r) = t0 + paths[k].times(i);
      cert.states.row(r) = xi.transpose();
      cert.costates.row(r) = li.transpose();
      for (int j = 0; j < m; ++j) cert.switching_functions(r, j) = point.sigma(li, j);
      cert.hamiltonian(r) = h;
    }
  }
  return arc_first;
}

// Phase 2: H ≡ 0.
CertificateCondition hamiltonian_condition(const PontryaginCertificate& cert, const CertificateOptions& o) {
  const double worst = cert.hamiltonian.cwiseAbs().maxCoeff();
  return {"hamiltonian_zero", worst, o.hamiltonian_tolerance, worst <= o.hamiltonian_tolerance,
          "free tf: H = 1 + lambda^T f vanishes; the arc NLP's stationarity and the integrator's error keep it near "
          "1e-12, with four orders left for the propagation of lambda",
          std::to_string(cert.times.size()) + " samples"};
}

// Phase 3: the minimum condition, arc by arc; every sign change of σⱼ inside an arc is recorded
// in cert.missing_switches.
CertificateCondition minimum_condition(const Problem& problem, const BangBangTrajectory& trajectory,
                                       const std::vector<Eigen::Index>& arc_first, const std::vector<double>& scale,
                                       const CertificateOptions& o, PontryaginCertificate& cert) {
  const int m = problem.control_count();
  const std::size_t arcs = trajectory.arcs.size();
  double worst = 0.0;
  std::string detail = "every control on a bound, sigma of the sign it selects";
  for (int j = 0; j < m && std::isfinite(worst); ++j) {
    const auto uj = static_cast<std::size_t>(j);
    const Bound& b = problem.bounds.controls[uj];
    if (!(scale[uj] > 0.0)) {
      worst = nan;
      detail = "sigma of control " + std::to_string(j) + " vanishes identically: singular, not bang-bang";
      break;
    }
    for (std::size_t k = 0; k < arcs; ++k) {
      const double u = trajectory.arcs[k].control(j);
      const double direction = u == b.lower ? 1.0 : u == b.upper ? -1.0 : 0.0;  // the sign σ must have
      if (direction == 0.0) {
        worst = std::numeric_limits<double>::infinity();
        detail = "control " + std::to_string(j) + " is not on a bound on arc " + std::to_string(k);
        break;
      }
      // Where σⱼ passes between the sign the bound wants and the other one inside the arc, the
      // minimum condition wants a switch.
      const Eigen::Index first = arc_first[k];
      const Eigen::Index last = k + 1 < arcs ? arc_first[k + 1] - 1 : cert.times.size() - 1;
      bool was_wrong = false;
      for (Eigen::Index i = first; i <= last; ++i) {
        const double wrong = std::max(0.0, -direction * cert.switching_functions(i, j)) / scale[uj];
        worst = std::max(worst, wrong);
        const bool is_wrong = wrong > o.switching_function_tolerance;
        if (i > first && is_wrong != was_wrong) {
          const double a = cert.switching_functions(i - 1, j), c = cert.switching_functions(i, j);
          const double t = a == c ? cert.times(i) : cert.times(i - 1) + (cert.times(i) - cert.times(i - 1)) * a / (a - c);
          cert.missing_switches.push_back({j, std::clamp(t, cert.times(i - 1), cert.times(i))});
        }
        was_wrong = is_wrong;
      }
    }
  }
  if (std::isfinite(worst) && worst > o.switching_function_tolerance)
    detail = cert.missing_switches.empty()
                 ? "sigma has the wrong sign on a whole arc"
                 : std::to_string(cert.missing_switches.size()) +
                       " sign change(s) of sigma inside an arc: a switch is missing at t = " +
                       format_value(cert.missing_switches[0].time);
  return {"minimum_condition", worst, o.switching_function_tolerance, worst <= o.switching_function_tolerance,
          "the worst wrong-signed sigma_j relative to max|sigma_j|: a switch off by d leaves about d/tf (1e-12 at the "
          "refinement's accuracy)",
          detail};
}

// Phase 4: at each switch σⱼ = 0 and a crossing in the switch's direction, on both sides;
// nothing when there is no switch.
std::vector<CertificateCondition> switch_conditions(const Problem& problem, const BangBangTrajectory& trajectory,
                                                    const std::vector<Eigen::Index>& arc_first,
                                                    const std::vector<double>& scale, const CertificateOptions& o,
                                                    const PontryaginCertificate& cert) {
  PointEvaluator point(*problem.functions);
  const double tf = trajectory.final_time();
  double worst_zero = 0.0, least_slope = std::numeric_limits<double>::infinity();
  int switches = 0;
  for (std::size_t k = 0; k + 1 < trajectory.arcs.size(); ++k)
    for (int j = 0; j < problem.control_count(); ++j) {
      const auto uj = static_cast<std::size_t>(j);
      const double before = trajectory.arcs[k].control(j), after = trajectory.arcs[k + 1].control(j);
      if (before == after || !(scale[uj] > 0.0)) continue;
      ++switches;
      const Eigen::Index end = arc_first[k + 1] - 1;  // the last sample of arc k, at the switch
      const Eigen::VectorXd xs = cert.states.row(end).transpose(), ls = cert.costates.row(end).transpose();
      const double direction = after == problem.bounds.controls[uj].lower ? 1.0 : -1.0;
      for (const std::size_t side : {k, k + 1}) {
        point.at(xs, trajectory.arcs[side].control);
        worst_zero = std::max(worst_zero, std::abs(point.sigma(ls, j)) / scale[uj]);
        least_slope = std::min(least_slope, direction * point.sigma_rate(ls, j) * tf / scale[uj]);
      }
    }
  if (switches == 0) return {};
  return {{"switch_zero", worst_zero, o.switching_function_tolerance, worst_zero <= o.switching_function_tolerance,
           "|sigma_j| at each switch relative to max|sigma_j|, on both sides; as for the minimum condition",
           std::to_string(switches) + " switch(es)"},
          {"switch_regular", least_slope, o.minimum_slope, least_slope >= o.minimum_slope,
           "the least slope dsigma_j/dt*tf/max|sigma_j| in the switch's direction, on both sides: a regular switch "
           "crosses zero, a tangency or a singular junction has 0",
           printf_string("least slope %.3g over %d switch(es)", least_slope, switches)}};
}

// Phase 5: finite state bounds hold along the trajectory (the refinement assumes none is active);
// nothing when every state is unbounded.
std::vector<CertificateCondition> state_bound_condition(const Problem& problem, const PontryaginCertificate& cert) {
  double worst = 0.0;
  bool bounded = false;
  for (int i = 0; i < problem.state_count(); ++i) {
    const Bound& b = problem.bounds.states[static_cast<std::size_t>(i)];
    if (!std::isfinite(b.lower) && !std::isfinite(b.upper)) continue;
    bounded = true;
    for (Eigen::Index s = 0; s < cert.states.rows(); ++s)
      worst = std::max({worst, b.lower - cert.states(s, i), cert.states(s, i) - b.upper});
  }
  if (!bounded) return {};
  return {{"state_bounds", worst, 0.0, worst <= 0.0, "the refinement treats the state bounds as inactive, so they must hold strictly",
           std::to_string(cert.states.rows()) + " samples"}};
}

}  // namespace

PontryaginCertificate certify_bang_bang(const Problem& problem, const BangBangTrajectory& given,
                                        const Eigen::VectorXd& nu, const CertificateOptions& o) {
  require_sizes(problem, given, nu);
  // Arcs of zero duration (kept where the optimum lies on a switching surface) are no part of
  // the trajectory; their controls are never applied.
  const BangBangTrajectory trajectory = given.without_empty_arcs();
  if (trajectory.arcs.empty()) throw InvalidInput("trajectory.arcs", "all of zero duration", "leave nothing to check");
  if (o.samples_per_arc < 2)
    throw InvalidInput("samples_per_arc", std::to_string(o.samples_per_arc), "must be at least 2");
  PontryaginCertificate cert;
  const std::vector<Eigen::Index> arc_first = sample_trajectory(problem, trajectory, nu, o.samples_per_arc, cert);
  std::vector<double> scale(static_cast<std::size_t>(problem.control_count()));
  for (int j = 0; j < problem.control_count(); ++j)
    scale[static_cast<std::size_t>(j)] = cert.switching_functions.col(j).cwiseAbs().maxCoeff();
  cert.conditions.push_back(hamiltonian_condition(cert, o));
  cert.conditions.push_back(minimum_condition(problem, trajectory, arc_first, scale, o, cert));
  for (CertificateCondition& c : switch_conditions(problem, trajectory, arc_first, scale, o, cert))
    cert.conditions.push_back(std::move(c));
  for (CertificateCondition& c : state_bound_condition(problem, cert)) cert.conditions.push_back(std::move(c));
  return cert;
}

}  // namespace mintime
