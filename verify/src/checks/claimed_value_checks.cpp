#include <algorithm>
#include <cmath>
#include <limits>

#include "dynamics_rate.hpp"
#include "mintime/arc_integrator.hpp"
#include "mintime/printf_string.hpp"
#include "mintime/random.hpp"
#include "problem_checks.hpp"

namespace mintime::detail {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// The control box's points the minimum over u is taken on: every vertex and a 5-point grid per
// control (exact for dynamics affine in u, where the minimum is at a vertex).
std::vector<Eigen::VectorXd> box_points(const Problem& p) {
  const int m = p.control_count();
  std::vector<Eigen::VectorXd> points{Eigen::VectorXd(m)};
  for (int j = 0; j < m; ++j) {
    const Bound& b = p.bounds.controls[static_cast<std::size_t>(j)];
    std::vector<Eigen::VectorXd> next;
    for (const Eigen::VectorXd& q : points)
      for (int k = 0; k <= 4; ++k) {
        Eigen::VectorXd r = q;
        r(j) = b.lower + (b.upper - b.lower) * k / 4.0;
        next.push_back(r);
      }
    points = std::move(next);
  }
  return points;
}

// The states the HJB checks evaluate: the seeded sample of the box, the optimum's first arc,
// and beside every switch of the optimum, on either side of its switching surface: x(ts − δ)
// and the arc before the switch continued to ts + δ, for δ = 1e-3 and 1e-2 of tf.
std::vector<Eigen::VectorXd> hjb_states(const Problem& p, const OptimumSearch& s, const ProblemVerificationOptions& o) {
  std::vector<Eigen::VectorXd> states;
  if (o.sample_lower.size() > 0) {
    RandomEngine engine(o.seed ^ 0x484a42ULL);  // "HJB": a stream apart from the coverage sample
    for (int k = 0; k < o.hjb_samples; ++k) {
      Eigen::VectorXd x(o.sample_lower.size());
      for (Eigen::Index i = 0; i < x.size(); ++i) x(i) = uniform(engine, o.sample_lower(i), o.sample_upper(i));
      states.push_back(x);
    }
  }
  if (s.refined.status != RefinementStatus::Refined) return states;
  const BangBangTrajectory& t = s.refined.trajectory;
  const ArcIntegrator integrator(*p.functions);
  const double tf = t.final_time();
  Eigen::VectorXd x = t.initial_state;
  for (std::size_t k = 0; k < t.arcs.size(); ++k) {
    const BangBangArc& arc = t.arcs[k];
    const auto at = [&](double d) {
      const int steps = std::max(1, static_cast<int>(std::ceil(arc.steps * d / std::max(arc.duration, 1e-300))));
      return integrator.integrate(x, arc.control, d, steps, false).state;
    };
    if (k == 0)
      for (int q = 1; q < 8; ++q) states.push_back(at(arc.duration * q / 8.0));
    if (k + 1 < t.arcs.size())
      for (const double delta : {1e-3 * tf, 1e-2 * tf}) {
        if (delta < arc.duration) states.push_back(at(arc.duration - delta));
        states.push_back(at(arc.duration + delta));
      }
    x = integrator.integrate(x, arc.control, arc.duration, arc.steps, false).state;
  }
  return states;
}

}  // namespace

Check claimed_value_at_target_check(Verifier verifier, const LawUnderTest& law, const Eigen::VectorXd& target) {
  Eigen::VectorXd gradient(target.size());
  const std::optional<double> at_target = law.time_to_go(target, gradient);
  return fixed_tolerance_check(verifier, "hjb.claimed_value_at_target", at_target ? *at_target : nan,
                               at_target ? "" : "the claimed V is not defined at the target");
}

namespace {

// Whether every control has finite bounds: the minimum over u that HJB takes exists.
bool bounded_controls(const Problem& p) {
  return std::all_of(p.bounds.controls.begin(), p.bounds.controls.end(),
                     [](const Bound& b) { return std::isfinite(b.lower) && std::isfinite(b.upper); });
}

// The target of the claimed V: the fixed final state, the refined optimum's where it is free.
Eigen::VectorXd claimed_target(const Problem& p, const OptimumSearch& s) {
  const int n = p.state_count();
  Eigen::VectorXd target(n);
  for (int i = 0; i < n; ++i) {
    const BoundaryCondition& c = p.bounds.final[static_cast<std::size_t>(i)];
    target(i) = c.is_fixed() ? c.lower : s.refined.status == RefinementStatus::Refined ? s.refined.final_state(i) : 0.0;
  }
  return target;
}

// The worst HJB residuals of the claimed V over the states, relative to 1 + |∇V|·max|f|: V's
// gradient grows without bound near a switching surface, and the rounding of ∇V·f with it.
struct HjbResiduals {
  double worst_hjb = 0.0, worst_law = 0.0;
  int points = 0, undefined = 0;
  std::string failure, worst_at;
};

HjbResiduals hjb_residuals(const Problem& p, const LawUnderTest& law, const std::vector<Eigen::VectorXd>& states) {
  const int n = p.state_count(), m = p.control_count();
  DynamicsRate f(p);
  const std::vector<Eigen::VectorXd> box = box_points(p);
  const std::unique_ptr<ControlLaw> instance = instantiate(law, n, m);
  Eigen::VectorXd u(m), gradient(n);
  HjbResiduals r;
  for (const Eigen::VectorXd& x : states) {
    const std::optional<double> v = law.time_to_go(x, gradient);
    if (!v || !std::isfinite(*v) || !gradient.allFinite()) {
      ++r.undefined;
      continue;
    }
    ++r.points;
    double lowest = std::numeric_limits<double>::infinity(), scale = 1.0;
    for (const Eigen::VectorXd& w : box) {
      const Eigen::VectorXd fx = f(x, w);
      lowest = std::min(lowest, gradient.dot(fx));
      scale = std::max(scale, gradient.norm() * fx.norm());
    }
    r.worst_hjb = std::max(r.worst_hjb, std::abs(1.0 + lowest) / scale);
    instance->reset();
    try {
      instance->evaluate(0.0, x, u);
      const double residual = std::abs(1.0 + gradient.dot(f(x, u))) / scale;
      if (residual > r.worst_law) {
        r.worst_law = residual;
        r.worst_at = "worst at x = " + format_state(x);
      }
    } catch (const LawFailure& e) {
      if (r.failure.empty()) r.failure = e.what();
      r.worst_law = std::numeric_limits<double>::infinity();
    }
  }
  return r;
}

// hjb.claimed_value_is_time_to_go: V(x0) is the claimed minimum time from x0, against the optimum,
// within its own error.
void add_value_is_time_to_go_check(const Problem& p, const LawUnderTest& law, const OptimumEstimate& optimum,
                                   std::vector<Check>& checks) {
  Eigen::VectorXd gradient(p.state_count());
  const std::optional<double> v0 = law.time_to_go(fixed_initial_state(p), gradient);
  if (!v0 || !std::isfinite(optimum.time)) {
    checks.push_back(unverified_check(Verifier::General, "hjb.claimed_value_is_time_to_go", nan,
                                      !v0 ? "the claimed V is not defined at x0" : "no optimum to compare with"));
    return;
  }
  // A V above the optimum found claims more time than a motion already found needs: wrong
  // whatever the true optimum is. Below it, wrong only if that optimum is trusted.
  const double d = *v0 - optimum.time, tol = optimum.error + 1e-9;
  const CheckStatus status = d > tol            ? CheckStatus::Fail
                             : !optimum.trusted ? CheckStatus::Unverified
                             : d < -tol         ? CheckStatus::Fail
                                                : CheckStatus::Pass;
  checks.push_back(
      catalog_check(Verifier::General, "hjb.claimed_value_is_time_to_go", status, d, tol,
                    printf_string("V(x0) = %.12f s, T*(x0) = %.12f s (", *v0, optimum.time) + optimum.source + ")"));
}

}  // namespace

void add_claimed_hjb_checks(Verifier verifier, const Problem& p, const LawUnderTest& law,
                            const std::vector<Eigen::VectorXd>& states, const std::string& which,
                            std::vector<Check>& checks) {
  const char* names[] = {"hjb.claimed_value", "hjb.law_attains_claimed_minimum"};
  if (!bounded_controls(p)) {  // no minimum over u to take
    for (const char* name : names) checks.push_back(unverified_check(verifier, name, nan, "the control box is not bounded"));
    return;
  }
  const HjbResiduals r = hjb_residuals(p, law, states);
  if (r.points == 0) {
    for (const char* name : names)
      checks.push_back(unverified_check(verifier, name, nan, "the claimed V is defined at none of the states"));
    return;
  }
  const std::string where = std::to_string(r.points) + " states where V is defined (" + std::to_string(r.undefined) +
                            " where it is not): " + which;
  checks.push_back(fixed_tolerance_check(verifier, names[0], r.worst_hjb, where));
  checks.push_back(fixed_tolerance_check(verifier, names[1], r.worst_law,
                                         !r.failure.empty()   ? r.failure
                                         : r.worst_at.empty() ? where
                                                              : where + "; " + r.worst_at));
}

void add_claimed_value_checks(const Problem& p, const LawUnderTest& law, const OptimumSearch& s,
                              const OptimumEstimate& optimum, const ProblemVerificationOptions& o,
                              std::vector<Check>& checks) {
  if (!law.time_to_go) return;
  checks.push_back(claimed_value_at_target_check(Verifier::General, law, claimed_target(p, s)));
  add_claimed_hjb_checks(Verifier::General, p, law, hjb_states(p, s, o),
                         "seeded in the box, along the optimum's first arc and beside its switches", checks);
  if (bounded_controls(p)) add_value_is_time_to_go_check(p, law, optimum, checks);  // as the HJB checks, not made otherwise
}

}  // namespace mintime::detail
