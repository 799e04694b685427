#include "paper_checks.hpp"

#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "check_text.hpp"
#include "mintime/double_integrator_problem.hpp"
#include "mintime/error.hpp"
#include "mintime/ipopt_solver.hpp"
#include "mintime/optimum_search.hpp"
#include "mintime/printf_string.hpp"
#include "mintime/switch_aligned_mesh.hpp"
#include "mintime/switching_time_refinement.hpp"

namespace mintime::paper_case {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// Least-squares line through (t, y): returns (a, b) with y ≈ a + b t and the max residual.
struct Line {
  double a, b, max_residual;
};

Line fit_line(const Eigen::VectorXd& t, const Eigen::VectorXd& y) {
  Eigen::MatrixXd design(t.size(), 2);
  design.col(0).setOnes();
  design.col(1) = t;
  const Eigen::Vector2d coef = design.colPivHouseholderQr().solve(y);
  return {coef(0), coef(1), (design * coef - y).cwiseAbs().maxCoeff()};
}

// The widest mesh interval (between nodes; Hermite–Simpson midpoints are not nodes).
double widest_interval(const SolveResult& r) {
  double widest = 0.0, last = r.times(0);
  for (Eigen::Index k = 1; k < r.times.size(); ++k) {
    if (!r.is_node[static_cast<std::size_t>(k)]) continue;
    widest = std::max(widest, r.times(k) - last);
    last = r.times(k);
  }
  return widest;
}

// The costate checks of Pontryagin's principle on one collocation solution whose mesh has a node
// on the switch: Hermite–Simpson is then exact on the quadratic arcs, so λ, the switch and H are
// those of the continuous problem up to the NLP tolerance (1e-10), and 1e-6 leaves four orders.
void add_pontryagin_checks(const SolveResult& r, const VerificationOptions& o, std::optional<double> closed_switch,
                           std::vector<Check>& checks) {
  const double h = widest_interval(r);
  const Line l1 = fit_line(r.costate_times, r.costates.col(0));
  const Line l2 = fit_line(r.costate_times, r.costates.col(1));
  const double lambda1_spread = (r.costates.col(0).maxCoeff() - r.costates.col(0).minCoeff()) /
                                std::max(1e-300, std::abs(r.costates.col(0).mean()));
  checks.push_back(fixed_tolerance_check(Verifier::PaperCase, "pontryagin.lambda1_constant", lambda1_spread,
                                         printf_string("lambda1 = %.9f", r.costates.col(0).mean())));
  const double lambda2_scale = std::max(1e-300, r.costates.col(1).cwiseAbs().maxCoeff());
  checks.push_back(fixed_tolerance_check(Verifier::PaperCase, "pontryagin.lambda2_affine",
                                         l2.max_residual / lambda2_scale,
                                         printf_string("lambda2 = %.6f %+.6f t", l2.a, l2.b)));
  const double root = -l2.a / l2.b;
  const double tol_root = 1e-6 * r.final_time;
  if (closed_switch) {
    checks.push_back(judged_check(Verifier::PaperCase, "switch.costate_root",
                                  std::abs(root - *closed_switch) <= tol_root, root - *closed_switch, tol_root,
                                  printf_string("lambda2 vanishes at t = %.9f", root)));
  } else {  // one arc: λ2 keeps its sign on (0, tf)
    const double inside = std::max(0.0, std::min(root, r.final_time - root));
    checks.push_back(
        judged_check(Verifier::PaperCase, "switch.costate_root", inside <= tol_root, inside, tol_root,
                     printf_string("no switch: how far inside (0, tf) lambda2 vanishes; it does at t = %.9f", root)));
  }
  double worst_u = 0.0;
  int tested = 0;
  for (Eigen::Index p = 0; p < r.times.size(); ++p) {
    const double lambda2 = l2.a + l2.b * r.times(p);
    if (std::abs(lambda2) <= 0.01 * lambda2_scale || std::abs(r.times(p) - root) <= h) continue;
    const double expected = lambda2 > 0.0 ? o.bounds.lower : o.bounds.upper;
    worst_u = std::max(worst_u, std::abs(r.controls(p, 0) - expected));
    ++tested;
  }
  checks.push_back(fixed_tolerance_check(Verifier::PaperCase, "pontryagin.collocation_minimum_condition", worst_u,
                                         std::to_string(tested) + " nodes checked"));
  // H = 1 + λ1x2 + λ2u at every point, λ from the fitted lines. At the switch node u is between
  // the bounds (the control jumps there), and the midpoints on either side interpolate it, so the
  // points within 3h/4 of the switch are left out.
  double worst_h = 0.0, worst_h_all = 0.0;
  for (Eigen::Index p = 0; p < r.times.size(); ++p) {
    const double t = r.times(p);
    const double value = std::abs(1.0 + (l1.a + l1.b * t) * r.states(p, 1) + (l2.a + l2.b * t) * r.controls(p, 0));
    worst_h_all = std::max(worst_h_all, value);
    if (std::abs(t - root) > 0.75 * h) worst_h = std::max(worst_h, value);
  }
  checks.push_back(fixed_tolerance_check(Verifier::PaperCase, "pontryagin.collocation_hamiltonian_zero", worst_h,
                                         printf_string("%.2e including the switch's points", worst_h_all)));
}

// The second method: the Hermite–Simpson optimum's switching times refined (solvers/
// switching_time_refinement.hpp), tf and the switch against the closed form, and Pontryagin's
// conditions on the refined trajectory as its certificate gives them.
void add_refinement_checks(const Eigen::Vector2d& x0, const VerificationOptions& o, const SolveResult& hs,
                           double closed_time, std::optional<double> closed_switch, std::vector<Check>& checks) {
  const RefinementResult r = refine_switching_times(state_problem(x0, o, std::max(1e-3, hs.final_time)), hs);
  if (r.status != RefinementStatus::Refined) {
    for (const char* name : {"refined.time", "refined.switch", "refined.hamiltonian_zero", "refined.minimum_condition"})
      checks.push_back(unverified_check(Verifier::PaperCase, name, nan, to_string(r.status) + ": " + r.reason));
    return;
  }
  checks.push_back(
      fixed_tolerance_check(Verifier::PaperCase, "refined.time", r.final_time - closed_time,
                            printf_string("tf = %.15f from Hermite-Simpson's %.10f", r.final_time, r.collocation_final_time)));
  const std::vector<double>& switches = r.switch_times[0];
  if (closed_switch) {
    const bool one = switches.size() == 1;
    checks.push_back(fixed_tolerance_check(Verifier::PaperCase, "refined.switch", one ? switches[0] - *closed_switch : nan,
                                           std::to_string(switches.size()) + " refined switch(es)"));
  } else {  // the value is the number of refined switches, which must be 0
    checks.push_back(
        fixed_tolerance_check(Verifier::PaperCase, "refined.switch", static_cast<double>(switches.size()),
                              "the closed form has one arc: " + std::to_string(switches.size()) + " refined switch(es)"));
  }
  for (const CertificateCondition& c : r.certificate.conditions)
    checks.push_back(catalog_check(Verifier::PaperCase, "refined." + c.name,
                                   c.passed ? CheckStatus::Pass : CheckStatus::Fail, c.value, c.tolerance, c.detail));
}

// The independent method's optimum as a trajectory: its arcs from x0, alternating between the
// bounds from its first control, sampled 100 times per arc (the collocation interpolates linearly
// between samples).
TrajectoryGuess bang_bang_guess(const Eigen::Vector2d& x0, const SwitchingTimeResult& r, const ControlBounds& b) {
  const int per_arc = 100;
  std::vector<double> times;
  std::vector<Eigen::Vector2d> states;
  std::vector<double> controls;
  // A sample only where time has moved on: an arc of rounding-level length adds none.
  const auto add = [&](double t, const Eigen::Vector2d& x, double u) {
    if (!times.empty() && !(t > times.back())) return;
    times.push_back(t);
    states.push_back(x);
    controls.push_back(u);
  };
  // Arcs shorter than 1e-9 tf are left out: NLopt leaves a rounding-level arc where the optimum
  // has one arc (2e-36 s from (−2, 2)), and its control at the final node led one mesh of the
  // trapezoidal sequence to a tf 5e-5 above the optimum.
  Eigen::Vector2d x = x0;
  double t = 0.0, u = r.first_control, last = r.first_control;
  for (const double d : r.durations) {
    if (d > 1e-9 * r.final_time) {
      for (int q = 0; q < per_arc; ++q) add(t + d * q / per_arc, propagate_constant_control(x, u, d * q / per_arc), u);
      x = propagate_constant_control(x, u, d);
      t += d;
      last = u;
    }
    u = u == b.lower ? b.upper : b.lower;
  }
  add(t, x, last);
  const auto n = static_cast<Eigen::Index>(times.size());
  TrajectoryGuess g{times.back(), Eigen::VectorXd(n), Eigen::MatrixXd(n, 2), Eigen::MatrixXd(n, 1)};
  for (Eigen::Index k = 0; k < n; ++k) {
    g.times(k) = times[static_cast<std::size_t>(k)];
    g.states.row(k) = states[static_cast<std::size_t>(k)].transpose();
    g.controls(k, 0) = controls[static_cast<std::size_t>(k)];
  }
  return g;
}

// The costates of the independent method's arcs, from Pontryagin's conditions on the double
// integrator: λ1 = c, λ2(t) = c (t_s − t) vanishing at the one switch t_s, and H(0) = 1 + c x2(0)
// + λ2(0) u0 = 0, so c = −1/(x2(0) + t_s u0), the velocity at the switch. None without exactly one
// switch. They make the coarsest mesh a primal-dual start like the finer ones.
std::optional<Eigen::MatrixXd> bang_bang_costates(const Eigen::Vector2d& x0, const SwitchingTimeResult& r,
                                                  const Eigen::VectorXd& times) {
  if (r.switch_times.size() != 1) return std::nullopt;
  const double ts = r.switch_times[0], speed = x0(1) + ts * r.first_control;
  if (!(std::abs(speed) > 1e-9)) return std::nullopt;
  const double c = -1.0 / speed;
  Eigen::MatrixXd lambda(times.size(), 2);
  for (Eigen::Index k = 0; k < times.size(); ++k) lambda.row(k) << c, c * (ts - times(k));
  return lambda;
}

}  // namespace

// The double integrator's minimum-time problem from x0 to the origin under the verified bounds.
Problem state_problem(const Eigen::Vector2d& x0, const VerificationOptions& o, double final_time_guess) {
  DoubleIntegratorProblemOptions po;
  po.start = x0;
  po.bounds = o.bounds;
  po.final_time_guess = final_time_guess;
  return double_integrator_problem(po);
}

// N intervals of width tf/N with a node on the switch at `switch_fraction` of tf (uniform when
// there is none): the error then comes from the switch node alone and scales as h².
MeshOptions aligned_mesh(CollocationMethod method, int n, std::optional<double> switch_fraction) {
  if (!switch_fraction) return MeshOptions{method, n, {}};
  const std::vector<double> fractions = switch_aligned_fractions(*switch_fraction, n);
  return MeshOptions{method, static_cast<int>(fractions.size()), fractions};
}

// Where the independent method puts the one switch, as a fraction of its tf: the node the
// collocation meshes align with. None when it did not converge or found no switch inside (0, tf).
std::optional<double> mesh_switch_fraction(const SwitchingTimeResult& independent) {
  if (!independent.converged || independent.switch_times.size() != 1) return std::nullopt;
  const double f = independent.switch_times[0] / independent.final_time;
  if (!(f > 1e-9 && f < 1.0 - 1e-9)) return std::nullopt;
  return f;
}

namespace {

// One state's collocation solves, each next to its optimum. The coarsest mesh starts from the
// independent method's bang-bang trajectory sampled onto it, with Pontryagin's costates of its
// arcs; every later mesh from the one before it, multipliers included (warm_start.hpp): the same
// optimum to 1e-9 in a third of the iterations of a primal start (docs/verification.md, "Sweep
// throughput"). If that does not converge, from the bang-bang trajectory alone, then from the
// default guess with tf above the optimum (feasible-side: from (0, 0.4) at N = 400, 1.0·T ended at
// Ipopt's "acceptable level", 1.5·T solved in 31 iterations), then the other guesses.
class WarmStartedSolves {
 public:
  WarmStartedSolves(const Eigen::Vector2d& x0, const VerificationOptions& o, const SwitchingTimeResult& independent)
      : x0_(x0), o_(o), final_time_(std::max(1e-3, independent.final_time)),
        warm_(bang_bang_guess(x0, independent, o.bounds)),
        warm_costates_(bang_bang_costates(x0, independent, warm_.times)) {}

  SolveResult solve(const MeshOptions& mesh) {
    const Transcription start(state_problem(x0_, o_, final_time_), mesh);
    SolveResult r;
    if (previous_)
      r = solve_with_ipopt(start, {}, warm_start_point(start, *previous_));
    else if (warm_costates_)
      r = solve_with_ipopt(start, {}, warm_start_point(start, warm_, warm_.times, *warm_costates_));
    if (!r.converged() && warm_.times.size() >= 2) r = solve_with_ipopt(start, {}, start.guess_from(warm_));
    for (const double factor : {1.5, 3.0, 1.0}) {
      if (r.converged()) break;
      r = solve_with_ipopt(Transcription(state_problem(x0_, o_, factor * final_time_), mesh));
    }
    if (r.converged()) previous_ = r;
    return r;
  }

 private:
  const Eigen::Vector2d& x0_;
  const VerificationOptions& o_;
  double final_time_;
  TrajectoryGuess warm_;
  std::optional<Eigen::MatrixXd> warm_costates_;
  std::optional<SolveResult> previous_;
};

// time.collocation_trapezoidal: minimum time by trapezoidal collocation over the mesh sequence,
// Richardson-extrapolated.
void add_trapezoidal_check(WarmStartedSolves& solves, const VerificationOptions& o,
                           std::optional<double> switch_fraction, double closed_time, std::vector<Check>& checks) {
  std::vector<double> tf;
  for (const int n : o.trapezoidal_meshes) {
    const SolveResult r = solves.solve(aligned_mesh(CollocationMethod::Trapezoidal, n, switch_fraction));
    if (!r.converged()) {
      checks.push_back(unverified_check(Verifier::PaperCase, "time.collocation_trapezoidal", nan,
                                        "trapezoidal N = " + std::to_string(n) + ": " + r.solver_status));
      return;
    }
    tf.push_back(r.final_time);
  }
  const RichardsonEstimate richardson = richardson_extrapolation(tf);
  const double extrapolated = richardson.final_time, order = richardson.order;
  const double finest_error = std::abs(tf.back() - closed_time);
  const double tolerance = std::max(1e-7, 0.1 * finest_error);
  checks.push_back(judged_check(Verifier::PaperCase, "time.collocation_trapezoidal",
                                std::abs(extrapolated - closed_time) <= tolerance, extrapolated - closed_time, tolerance,
                                printf_string("Richardson tf = %.10f from N up to %d, observed order %.3f",
                                              extrapolated, o.trapezoidal_meshes.back(), order)));
}

// time.collocation_hermite_simpson and switch.collocation of a converged Hermite–Simpson solve.
void add_hermite_simpson_checks(const SolveResult& hs, int n, double closed_time, std::optional<double> closed_switch,
                                std::vector<Check>& checks) {
  checks.push_back(fixed_tolerance_check(Verifier::PaperCase, "time.collocation_hermite_simpson",
                                         hs.final_time - closed_time,
                                         printf_string("tf = %.10f at N = %d", hs.final_time, n)));
  const auto switches = control_switch_times(hs, 0, 1e-6);
  const double interval = widest_interval(hs);
  if (closed_switch) {
    const bool one = switches.size() == 1;
    checks.push_back(judged_check(
        Verifier::PaperCase, "switch.collocation", one && std::abs(switches[0] - *closed_switch) <= interval,
        one ? switches[0] - *closed_switch : nan, interval, std::to_string(switches.size()) + " switch(es) of u"));
  } else {
    checks.push_back(
        judged_check(Verifier::PaperCase, "switch.collocation", switches.empty(), static_cast<double>(switches.size()),
                     0.0, "the closed form has one arc: " + std::to_string(switches.size()) + " switch(es) of u"));
  }
}

}  // namespace

void add_collocation_checks(const Eigen::Vector2d& x0, const VerificationOptions& o, double closed_time,
                            std::optional<double> closed_switch, const SwitchingTimeResult& independent,
                            std::vector<Check>& checks) {
  // The mesh puts a node on the switch the independent method found (not the closed form's), and
  // starts from its tf. Without it the mesh cannot be aligned and the tolerances below, derived for
  // a node on the switch, do not apply.
  const char* names[] = {"time.collocation_trapezoidal",
                         "time.collocation_hermite_simpson",
                         "switch.collocation",
                         "switch.costate_root",
                         "pontryagin.lambda1_constant",
                         "pontryagin.lambda2_affine",
                         "pontryagin.collocation_minimum_condition",
                         "pontryagin.collocation_hamiltonian_zero",
                         "refined.time",
                         "refined.switch",
                         "refined.hamiltonian_zero",
                         "refined.minimum_condition"};
  if (!independent.converged) {
    for (const char* name : names)
      checks.push_back(unverified_check(
          Verifier::PaperCase, name, nan,
          "no switch from the independent method to put a mesh node on (" + independent.status + ")"));
    return;
  }
  const std::optional<double> switch_fraction = mesh_switch_fraction(independent);
  WarmStartedSolves solves(x0, o, independent);
  add_trapezoidal_check(solves, o, switch_fraction, closed_time, checks);
  // Hermite–Simpson at one mesh: tf, the switch of u, and Pontryagin's conditions.
  const int n = o.hermite_simpson_intervals;
  const SolveResult hs = solves.solve(aligned_mesh(CollocationMethod::HermiteSimpson, n, switch_fraction));
  if (!hs.converged()) {
    for (std::size_t c = 1; c < std::size(names); ++c)
      checks.push_back(unverified_check(Verifier::PaperCase, names[c], nan, hs.solver_status));
    return;
  }
  add_hermite_simpson_checks(hs, n, closed_time, closed_switch, checks);
  add_pontryagin_checks(hs, o, closed_switch, checks);
  add_refinement_checks(x0, o, hs, closed_time, closed_switch, checks);
}

}  // namespace mintime::paper_case
