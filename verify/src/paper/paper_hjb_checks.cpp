#include "paper_checks.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unsupported/Eigen/AutoDiff>

#include "check_text.hpp"
#include "mintime/double_integrator.hpp"
#include "mintime/error.hpp"
#include "mintime/printf_string.hpp"
#include "mintime/random.hpp"
#include "problem_checks.hpp"

namespace mintime::paper_case {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// The states the HJB checks evaluate: the grid, the coverage sample, and pairs on either side
// of the switching curve at |σ| = 2e-3 (just outside where ∇T is treated as singular), 41 values
// of x2, so that a law switching on a curve a few per cent off the true one is caught there.
std::vector<Eigen::Vector2d> hjb_states(const VerificationOptions& o) {
  std::vector<Eigen::Vector2d> states;
  const int g = o.hjb_grid;
  for (int i = 0; i < g; ++i)
    for (int j = 0; j < g; ++j) states.emplace_back(-4.0 + 8.0 * i / (g - 1), -3.0 + 6.0 * j / (g - 1));
  RandomEngine engine(o.seed ^ 0x484a42ULL);  // "HJB": its own stream, apart from the closed-loop sample
  for (int k = 0; k < o.coverage_samples; ++k) states.push_back({uniform(engine, -4.0, 4.0), uniform(engine, -3.0, 3.0)});
  for (int k = 0; k <= 40; ++k) {
    const double x2 = -3.0 + 6.0 * k / 40;
    if (x2 == 0.0) continue;
    const double on_curve = switching_function(Eigen::Vector2d(0.0, x2), o.bounds);  // σ(0, x2); σ is x1 + that
    for (const double side : {-2e-3, 2e-3}) states.emplace_back(side - on_curve, x2);
  }
  return states;
}

}  // namespace

void add_hjb_checks(const VerificationOptions& o, std::vector<Check>& checks) {
  using AD = Eigen::AutoDiffScalar<Eigen::Vector2d>;
  const std::unique_ptr<ControlLaw> law = instantiate(o.law, 2, 1);
  std::string failure;
  double worst_closed = 0.0, worst_law = 0.0;
  Eigen::Vector2d worst_state = Eigen::Vector2d::Zero();
  int points = 0;
  for (const Eigen::Vector2d& x : hjb_states(o)) {
    if (std::abs(switching_function(x, o.bounds)) <= 1e-3) continue;  // ∇T is singular on the curve
    const Eigen::Matrix<AD, 2, 1> xa(AD(x(0), 2, 0), AD(x(1), 2, 1));
    const Eigen::Vector2d grad = time_to_go<AD>(xa, o.bounds).derivatives();
    const auto hamiltonian = [&](double u) { return 1.0 + grad(0) * x(1) + grad(1) * u; };
    worst_closed = std::max(worst_closed, std::abs(std::min(hamiltonian(o.bounds.lower), hamiltonian(o.bounds.upper))));
    const std::optional<double> u = fresh_control(*law, x, o.bounds, failure);
    const double residual = u ? std::abs(hamiltonian(*u)) : std::numeric_limits<double>::infinity();
    if (residual > worst_law) {
      worst_law = residual;
      worst_state = x;
    }
    ++points;
  }
  const double t0 = time_to_go(Eigen::Vector2d(0.0, 0.0), o.bounds);
  const std::string where = printf_string("%d states: the %d x %d grid", points, o.hjb_grid, o.hjb_grid) +
                            printf_string(", %d seeded states and 80 beside the switching curve", o.coverage_samples);
  const double tol_closed = catalog_tolerance(Verifier::PaperCase, "hjb.closed_form");
  checks.push_back(judged_check(Verifier::PaperCase, "hjb.closed_form", worst_closed <= tol_closed && t0 == 0.0,
                                worst_closed, tol_closed, where + " (off the curve); T(0) = " + format_value(t0)));
  const double tol_law = catalog_tolerance(Verifier::PaperCase, "hjb.law_attains_minimum");
  checks.push_back(fixed_tolerance_check(
      Verifier::PaperCase, "hjb.law_attains_minimum", worst_law,
      !failure.empty()        ? failure
      : worst_law > tol_law ? where + printf_string("; worst at (%.6g, %.6g)", worst_state(0), worst_state(1))
                              : where));
}

namespace {

// hjb.claimed_value_is_closed_form: the claimed V is the closed form's T at every state where it
// is defined, relative to max(1, T).
Check claimed_value_is_closed_form_check(const VerificationOptions& o, const std::vector<Eigen::VectorXd>& states) {
  Eigen::VectorXd gradient(2);
  double worst = 0.0;
  int points = 0;
  for (const Eigen::VectorXd& x : states) {
    const std::optional<double> v = o.law.time_to_go(x, gradient);
    if (!v || !std::isfinite(*v)) continue;
    const double t = time_to_go(Eigen::Vector2d(x), o.bounds);
    worst = std::max(worst, std::abs(*v - t) / std::max(1.0, t));
    ++points;
  }
  if (points == 0)
    return unverified_check(Verifier::PaperCase, "hjb.claimed_value_is_closed_form", nan,
                            "the claimed V is defined at none of the HJB states");
  return fixed_tolerance_check(Verifier::PaperCase, "hjb.claimed_value_is_closed_form", worst,
                               std::to_string(points) + " states where the claimed V is defined");
}

}  // namespace

// The time-to-go the law claims, when it claims one, on the HJB checks' states (off the switching
// curve): it vanishes at the target, satisfies HJB and the law attains its minimum (the general
// verifier's checks, claimed_value_checks.cpp, on the double integrator), and it is the closed
// form's time-to-go T.
void add_claimed_value_checks(const VerificationOptions& o, std::vector<Check>& checks) {
  if (!o.law.time_to_go) return;
  checks.push_back(detail::claimed_value_at_target_check(Verifier::PaperCase, o.law, Eigen::Vector2d::Zero()));
  std::vector<Eigen::VectorXd> states;
  for (const Eigen::Vector2d& x : hjb_states(o))
    if (std::abs(switching_function(x, o.bounds)) > 1e-3) states.emplace_back(x);  // ∇T is singular on the curve
  const Problem double_integrator = state_problem(Eigen::Vector2d(1.0, 0.0), o);  // its dynamics and control box
  const std::string which = printf_string("the %d x %d grid, %d seeded states and 80 beside the switching curve",
                                          o.hjb_grid, o.hjb_grid, o.coverage_samples);
  detail::add_claimed_hjb_checks(Verifier::PaperCase, double_integrator, o.law, states, which, checks);
  checks.push_back(claimed_value_is_closed_form_check(o, states));
}

}  // namespace mintime::paper_case
