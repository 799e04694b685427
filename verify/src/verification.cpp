#include "mintime/verification.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <sstream>
#include <Eigen/QR>
#include <unsupported/Eigen/AutoDiff>

#include "mintime/arm_simulation.hpp"
#include "mintime/double_integrator_problem.hpp"
#include "mintime/error.hpp"
#include "mintime/ipopt_solver.hpp"
#include "mintime/switch_aligned_mesh.hpp"
#include "mintime/random.hpp"
#include "mintime/switching_time_refinement.hpp"
#include "mintime/switching_time_solver.hpp"
#include "mintime/joint_laws.hpp"
#include "mintime/version.hpp"

namespace mintime {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

std::string text(const char* format, double a, double b = 0.0, double c = 0.0) {
  char buffer[256];
  std::snprintf(buffer, sizeof buffer, format, a, b, c);
  return buffer;
}

// The double integrator under `law`, sampled every h and integrated exactly; arrival is the first
// entry into the band the sampling analysis gives (tests/lib/double_integrator_test.cpp).
struct SampledRun {
  std::optional<double> arrival;
  std::vector<double> switches;
  std::string failure;  ///< the law's LawFailure, when it ended the run
};

SampledRun sampled_double_integrator(ControlLaw& law, const Eigen::Vector2d& x0, const ControlBounds& b,
                                     double h, double horizon) {
  const double big = std::max(-b.lower, b.upper), small = std::min(-b.lower, b.upper);
  SampledRun run;
  Eigen::Vector2d x = x0;
  double speed = std::abs(x(1));
  int last = 0;
  const auto steps = static_cast<long>(horizon / h);
  for (long k = 0; k <= steps; ++k) {
    const double t = static_cast<double>(k) * h;
    speed = std::max(speed, std::abs(x(1)));
    if (std::abs(x(0)) <= speed * h * (1.0 + big / small) + big * h * h && std::abs(x(1)) <= big * h) {
      run.arrival = t;
      break;
    }
    double raw = 0.0;
    try {
      raw = evaluate_scalar(law, t, x);
    } catch (const LawFailure& e) {
      run.failure = e.what();
      break;
    }
    const double u = std::clamp(raw, b.lower, b.upper);
    const int s = (u > 0.0) - (u < 0.0);
    if (s != 0) {
      if (last != 0 && s != last) run.switches.push_back(t);
      last = s;
    }
    x = propagate_constant_control(x, u, h);
  }
  return run;
}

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
  const std::string exact = "Hermite–Simpson is exact on the arcs with a node on the switch; 1e-6 is four "
                            "orders above the NLP tolerance";
  checks.push_back(judged_check("pontryagin.lambda1_constant", lambda1_spread <= 1e-6, lambda1_spread, 1e-6,
                              "relative spread; " + exact, text("lambda1 = %.9f", r.costates.col(0).mean())));
  const double lambda2_scale = std::max(1e-300, r.costates.col(1).cwiseAbs().maxCoeff());
  checks.push_back(judged_check("pontryagin.lambda2_affine", l2.max_residual / lambda2_scale <= 1e-6,
                              l2.max_residual / lambda2_scale, 1e-6,
                              "residual of a straight-line fit over max |lambda2|; " + exact,
                              text("lambda2 = %.6f %+.6f t", l2.a, l2.b)));
  const double root = -l2.a / l2.b;
  const double tol_root = 1e-6 * r.final_time;
  if (closed_switch) {
    checks.push_back(judged_check("switch.costate_root", std::abs(root - *closed_switch) <= tol_root,
                                root - *closed_switch, tol_root, "1e-6 tf; " + exact,
                                text("lambda2 vanishes at t = %.9f", root)));
  } else {  // one arc: λ2 keeps its sign on (0, tf)
    const double inside = std::max(0.0, std::min(root, r.final_time - root));
    checks.push_back(judged_check("switch.costate_root", inside <= tol_root, inside, tol_root,
                                "no switch: how far inside (0, tf) lambda2 vanishes; 1e-6 tf; " + exact,
                                text("lambda2 vanishes at t = %.9f", root)));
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
  checks.push_back(judged_check("pontryagin.minimum_condition", worst_u <= 1e-6, worst_u, 1e-6,
                              "|u − (−sgn lambda2 bound)| at nodes where lambda2 is clearly non-zero (Ipopt's "
                              "interior-point solution stays about 1e-8 inside an active bound)",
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
  checks.push_back(judged_check("pontryagin.hamiltonian_zero", worst_h <= 1e-6, worst_h, 1e-6,
                              "free tf: H vanishes, not merely constant; at every point farther than 3h/4 from the "
                              "switch; " + exact,
                              text("%.2e including the switch's points", worst_h_all)));
}

// The double integrator's minimum-time problem from x0 to the origin under the verified bounds.
Problem state_problem(const Eigen::Vector2d& x0, const VerificationOptions& o, double final_time_guess = 1.0) {
  DoubleIntegratorProblemOptions po;
  po.start = x0;
  po.bounds = o.bounds;
  po.final_time_guess = final_time_guess;
  return double_integrator_problem(po);
}

// The law's control at x as a run of its own (reset, t = 0), clamped into the bounds; nullopt,
// and the first failure with its state kept in `failure`, where it fails.
std::optional<double> fresh_control(ControlLaw& law, const Eigen::Vector2d& x, const ControlBounds& b,
                                    std::string& failure) {
  law.reset();
  try {
    return std::clamp(evaluate_scalar(law, 0.0, x), b.lower, b.upper);
  } catch (const LawFailure& e) {
    if (failure.empty()) failure = e.what() + std::string(" at x = (") + format_value(x(0)) + ", " + format_value(x(1)) + ")";
    return std::nullopt;
  }
}

// The second method: the Hermite–Simpson optimum's switching times refined (solvers/
// switching_time_refinement.hpp), tf and the switch against the closed form, and Pontryagin's
// conditions on the refined trajectory as its certificate gives them.
void add_refinement_checks(const Eigen::Vector2d& x0, const VerificationOptions& o, const SolveResult& hs,
                           double closed_time, std::optional<double> closed_switch, std::vector<Check>& checks) {
  const RefinementResult r = refine_switching_times(state_problem(x0, o, std::max(1e-3, hs.final_time)), hs);
  const std::string source =
      "the arcs are integrated exactly (quadratic) and the arc NLP meets x(tf) to 1e-13, which moves tf by "
      "|nu|*1e-13; 1e-10 leaves room for |nu| up to 1000";
  if (r.status != RefinementStatus::Refined) {
    for (const char* name : {"refined.time", "refined.switch", "refined.hamiltonian_zero", "refined.minimum_condition"})
      checks.push_back(unverified_check(name, 1e-10, source, to_string(r.status) + ": " + r.reason));
    return;
  }
  checks.push_back(judged_check("refined.time", std::abs(r.final_time - closed_time) <= 1e-10, r.final_time - closed_time,
                              1e-10, source,
                              text("tf = %.15f from Hermite-Simpson's %.10f", r.final_time, r.collocation_final_time)));
  const std::vector<double>& switches = r.switch_times[0];
  if (closed_switch) {
    const bool one = switches.size() == 1;
    checks.push_back(judged_check("refined.switch", one && std::abs(switches[0] - *closed_switch) <= 1e-10,
                                one ? switches[0] - *closed_switch : nan, 1e-10, source,
                                std::to_string(switches.size()) + " refined switch(es)"));
  } else {
    checks.push_back(judged_check("refined.switch", switches.empty(), static_cast<double>(switches.size()), 0.0,
                                "the closed form has one arc: no switch", std::to_string(switches.size()) +
                                " refined switch(es)"));
  }
  for (const CertificateCondition& c : r.certificate.conditions)
    checks.push_back({"refined." + c.name, c.passed ? CheckStatus::Pass : CheckStatus::Fail, c.value, c.tolerance,
                      c.tolerance_source, c.detail});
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

void add_collocation_checks(const Eigen::Vector2d& x0, const VerificationOptions& o, double closed_time,
                            std::optional<double> closed_switch, const SwitchingTimeResult& independent,
                            std::vector<Check>& checks) {
  // The mesh puts a node on the switch the independent method found (not the closed form's), and
  // starts from its tf. Without it the mesh cannot be aligned and the tolerances below, derived for
  // a node on the switch, do not apply.
  const char* names[] = {"time.collocation_trapezoidal", "time.collocation_hermite_simpson", "switch.collocation",
                         "switch.costate_root",          "pontryagin.lambda1_constant",      "pontryagin.lambda2_affine",
                         "pontryagin.minimum_condition", "pontryagin.hamiltonian_zero",  "refined.time",
                         "refined.switch",               "refined.hamiltonian_zero",         "refined.minimum_condition"};
  auto all_unverified = [&](const std::string& why) {
    for (const char* name : names) checks.push_back(unverified_check(name, nan, "", why));
  };
  if (!independent.converged) {
    all_unverified("no switch from the independent method to put a mesh node on (" + independent.status + ")");
    return;
  }
  const std::optional<double> switch_fraction = mesh_switch_fraction(independent);
  // Each mesh starts from the independent method's bang-bang trajectory sampled onto it: the same
  // tf to 1e-9 as from the default guess, in half the iterations (docs/benchmarks.md, "Sweep
  // throughput"). If that does not converge, from the default guess with tf above the optimum
  // (feasible-side: from (0, 0.4) at N = 400, 1.0·T ended at Ipopt's "acceptable level", 1.5·T
  // solved in 31 iterations), then the other guesses.
  const TrajectoryGuess warm = bang_bang_guess(x0, independent, o.bounds);
  auto solve = [&](const MeshOptions& mesh) {
    const Transcription start(state_problem(x0, o, std::max(1e-3, independent.final_time)), mesh);
    SolveResult r;
    if (warm.times.size() >= 2) r = solve_with_ipopt(start, {}, start.guess_from(warm));
    for (const double factor : {1.5, 3.0, 1.0}) {
      if (r.converged()) break;
      r = solve_with_ipopt(Transcription(state_problem(x0, o, factor * std::max(1e-3, independent.final_time)), mesh));
    }
    return r;
  };

  // Minimum time by trapezoidal collocation over a mesh sequence, Richardson-extrapolated.
  std::vector<double> tf;
  for (const int n : o.trapezoidal_meshes) {
    const SolveResult r = solve(aligned_mesh(CollocationMethod::Trapezoidal, n, switch_fraction));
    if (!r.converged()) {
      checks.push_back(unverified_check("time.collocation_trapezoidal", nan, "",
                                  "trapezoidal N = " + std::to_string(n) + ": " + r.solver_status));
      tf.clear();
      break;
    }
    tf.push_back(r.final_time);
  }
  if (!tf.empty()) {
    const std::size_t k = tf.size() - 1;
    double extrapolated = tf[k], order = nan;
    if (k >= 2) {
      const double d1 = tf[k - 2] - tf[k - 1], d2 = tf[k - 1] - tf[k];
      if (std::abs(d2) > 1e-12 && d1 / d2 > 1.0) {
        order = std::log2(d1 / d2);
        extrapolated = tf[k] + (tf[k] - tf[k - 1]) / (std::pow(2.0, order) - 1.0);
      }
    }
    const double finest_error = std::abs(tf[k] - closed_time);
    const double tolerance = std::max(1e-7, 0.1 * finest_error);
    checks.push_back(judged_check(
        "time.collocation_trapezoidal", std::abs(extrapolated - closed_time) <= tolerance, extrapolated - closed_time,
        tolerance, "a tenth of the finest mesh's own error, floored at 1e-7 (NLP tolerances)",
        text("Richardson tf = %.10f from N up to %.0f, observed order %.3f", extrapolated, o.trapezoidal_meshes.back(),
             order)));
  }

  // Hermite–Simpson at one mesh: tf, the switch of u, and Pontryagin's conditions.
  const int n = o.hermite_simpson_intervals;
  const SolveResult hs = solve(aligned_mesh(CollocationMethod::HermiteSimpson, n, switch_fraction));
  if (!hs.converged()) {
    for (std::size_t c = 1; c < std::size(names); ++c) checks.push_back(unverified_check(names[c], nan, "", hs.solver_status));
    return;
  }
  checks.push_back(judged_check("time.collocation_hermite_simpson", std::abs(hs.final_time - closed_time) <= 1e-5,
                              hs.final_time - closed_time, 1e-5,
                              "the issue's 1e-5: with a node on the switch the method is exact up to NLP tolerances",
                              text("tf = %.10f at N = %.0f", hs.final_time, n)));
  const auto switches = control_switch_times(hs, 0, 1e-6);
  const double interval = widest_interval(hs);
  if (closed_switch) {
    const bool one = switches.size() == 1;
    checks.push_back(judged_check("switch.collocation", one && std::abs(switches[0] - *closed_switch) <= interval,
                                one ? switches[0] - *closed_switch : nan, interval, "one Hermite–Simpson interval",
                                std::to_string(switches.size()) + " switch(es) of u"));
  } else {
    checks.push_back(judged_check("switch.collocation", switches.empty(), static_cast<double>(switches.size()), 0.0,
                                "the closed form has one arc: no switch", std::to_string(switches.size()) +
                                " switch(es) of u"));
  }
  add_pontryagin_checks(hs, o, closed_switch, checks);
  add_refinement_checks(x0, o, hs, closed_time, closed_switch, checks);
}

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
  const std::string source = "rounding of grad T, which grows like |sigma|^(-1/2) near the curve (|sigma| > 1e-3)";
  const double t0 = time_to_go(Eigen::Vector2d(0.0, 0.0), o.bounds);
  const std::string where = text("%.0f states: the %.0f x %.0f grid", points, o.hjb_grid, o.hjb_grid) +
                            text(", %.0f seeded states and 80 beside the switching curve", o.coverage_samples);
  checks.push_back(judged_check("hjb.closed_form", worst_closed <= 1e-9 && t0 == 0.0, worst_closed, 1e-9, source,
                              where + " (off the curve); T(0) = " + format_value(t0)));
  checks.push_back(judged_check("hjb.law_attains_minimum", worst_law <= 1e-9, worst_law, 1e-9,
                              "1 + grad T · f(x, law(x)) must vanish wherever T is differentiable",
                              !failure.empty() ? failure
                              : worst_law > 1e-9
                                  ? where + text("; worst at (%.6g, %.6g)", worst_state(0), worst_state(1))
                                  : where));
}

// The time-to-go the law claims, when it claims one, on the HJB checks' states: it vanishes at
// the target, satisfies HJB (1 + min over u of ∇V·f = 0), the law attains that minimum, and it is
// the true time-to-go T of the closed form.
void add_claimed_value_checks(const VerificationOptions& o, std::vector<Check>& checks) {
  if (!o.law.time_to_go) return;
  const char* names[] = {"hjb.claimed_value_at_target", "hjb.claimed_value", "hjb.law_attains_claimed_minimum",
                         "hjb.claimed_value_is_time_to_go"};
  const std::unique_ptr<ControlLaw> law = instantiate(o.law, 2, 1);
  Eigen::VectorXd gradient(2);
  const std::optional<double> at_target = o.law.time_to_go(Eigen::Vector2d::Zero(), gradient);
  checks.push_back(judged_check(names[0], at_target && std::abs(*at_target) <= 1e-9, at_target ? *at_target : nan, 1e-9,
                              "V(target) = 0; rounding", at_target ? "" : "the claimed V is not defined at the target"));
  double worst_hjb = 0.0, worst_law = 0.0, worst_value = 0.0;
  int points = 0, undefined = 0;
  std::string failure;
  for (const Eigen::Vector2d& x : hjb_states(o)) {
    if (std::abs(switching_function(x, o.bounds)) <= 1e-3) continue;  // ∇T is singular on the curve
    const std::optional<double> v = o.law.time_to_go(x, gradient);
    if (!v || !std::isfinite(*v) || !gradient.allFinite()) {
      ++undefined;
      continue;
    }
    ++points;
    const auto hamiltonian = [&](double u) { return 1.0 + gradient(0) * x(1) + gradient(1) * u; };
    worst_hjb = std::max(worst_hjb, std::abs(std::min(hamiltonian(o.bounds.lower), hamiltonian(o.bounds.upper))));
    worst_value = std::max(worst_value, std::abs(*v - time_to_go(x, o.bounds)) / std::max(1.0, time_to_go(x, o.bounds)));
    const std::optional<double> u = fresh_control(*law, x, o.bounds, failure);
    worst_law = std::max(worst_law, u ? std::abs(hamiltonian(*u)) : std::numeric_limits<double>::infinity());
  }
  const std::string where = std::to_string(points) + " states where the claimed V is defined (" +
                            std::to_string(undefined) + " where it is not)";
  if (points == 0) {
    for (std::size_t k = 1; k < std::size(names); ++k)
      checks.push_back(unverified_check(names[k], 1e-9, "", "the claimed V is defined at none of the HJB states"));
    return;
  }
  const std::string source = "as hjb.closed_form: rounding of a gradient that grows like |sigma|^(-1/2) near the curve";
  checks.push_back(judged_check(names[1], worst_hjb <= 1e-9, worst_hjb, 1e-9, source, where));
  checks.push_back(judged_check(names[2], worst_law <= 1e-9, worst_law, 1e-9, source, failure.empty() ? where : failure));
  checks.push_back(judged_check(names[3], worst_value <= 1e-9, worst_value, 1e-9,
                              "|V − T| / max(1, T) against the closed form; rounding", where));
}

// Seeded initial states over the HJB box, each run closed loop on the double integrator: a law
// wrong only in a region the nominal trajectories never enter fails here.
void add_coverage_checks(const VerificationOptions& o, std::vector<Check>& checks) {
  if (o.coverage_samples == 0) return;
  const double h = o.closed_loop_step;
  const double ratio = std::max(-o.bounds.lower, o.bounds.upper) / std::min(-o.bounds.lower, o.bounds.upper);
  const double tolerance = (2.0 + ratio) * h;
  RandomEngine engine(o.seed);
  double worst = 0.0;
  std::string detail;
  for (int k = 0; k < o.coverage_samples; ++k) {
    const Eigen::Vector2d x0{uniform(engine, -4.0, 4.0), uniform(engine, -3.0, 3.0)};
    const double T = time_to_go(x0, o.bounds);
    const std::unique_ptr<ControlLaw> law = instantiate(o.law, 2, 1);
    const SampledRun run = sampled_double_integrator(*law, x0, o.bounds, h, 3.0 * T + 1.0);
    const double gap = run.arrival ? std::abs(*run.arrival - T) : std::numeric_limits<double>::infinity();
    if (gap > worst || (k == 0 && detail.empty())) {
      worst = std::max(worst, gap);
      detail = text("worst from (%.6g, %.6g): ", x0(0), x0(1)) +
               (run.arrival ? text("arrives at %.6f s, T = %.6f s", *run.arrival, T)
                            : run.failure.empty() ? "never arrives within 3T + 1 s" : run.failure);
    }
  }
  checks.push_back(judged_check("coverage.closed_loop", worst <= tolerance, worst, tolerance,
                              "as time.closed_loop_double_integrator, from each state",
                              std::to_string(o.coverage_samples) + " states from seed " + std::to_string(o.seed) +
                                  " uniform over [-4, 4] x [-3, 3]; " + detail));
}

}  // namespace

namespace {

// The checks of one state, and the switch fraction its collocation meshes were aligned with.
struct StateVerification {
  std::vector<Check> checks;
  std::optional<double> switch_fraction;
};

StateVerification verify_state_details(const Eigen::Vector2d& x0, const VerificationOptions& o) {
  validate(o.bounds, "bounds.");
  require_finite("x0[0]", x0(0));
  require_finite("x0[1]", x0(1));
  const std::unique_ptr<ControlLaw> law = instantiate(o.law, 2, 1);
  if (x0.isZero(0.0)) throw InvalidInput("x0", "(0, 0)", "is the target: T = 0, nothing to verify");
  const BangBangPlan<double> plan = bang_bang_plan(x0, o.bounds);
  const double T = plan.total(), ts = plan.first_duration;
  // On the switching curve the optimal control is one arc: no switch to check for.
  std::optional<double> closed_switch;
  if (plan.first_duration > 0.0 && plan.second_duration > 0.0) closed_switch = ts;
  std::vector<Check> checks;

  // 1. Minimum time, and 2. the switch, in closed loop on the double integrator.
  const double h = o.closed_loop_step;
  const double ratio = std::max(-o.bounds.lower, o.bounds.upper) / std::min(-o.bounds.lower, o.bounds.upper);
  const SampledRun run = sampled_double_integrator(*law, x0, o.bounds, h, 3.0 * T + 1.0);
  const double tol_di = (2.0 + ratio) * h;
  checks.push_back(judged_check("time.closed_loop_double_integrator", run.arrival && std::abs(*run.arrival - T) <= tol_di,
                              run.arrival ? *run.arrival - T : nan, tol_di,
                              "sampling every h switches up to h late and rests within (1 + max/min)h of the curve's end",
                              run.arrival           ? text("arrives at %.6f s", *run.arrival)
                              : run.failure.empty() ? "never arrives within 3T + 1 s"
                                                    : run.failure));
  // (From a state on the curve the sampled law crosses it back and forth while riding it, so its
  // switch count says nothing there; the arrival check above still applies.)
  if (closed_switch) {
    const bool one_switch = run.switches.size() == 1;
    checks.push_back(judged_check("switch.closed_loop_double_integrator",
                                one_switch && std::abs(run.switches[0] - ts) <= 2.0 * h,
                                one_switch ? run.switches[0] - ts : nan, 2.0 * h, "two sample steps",
                                std::to_string(run.switches.size()) + " switch(es) before arrival"));
  }

  // 5. The independent method: NLopt on switching times, shooting on the dynamics.
  // One RK4 step per arc: exact on the double integrator's quadratic arcs (RK4 integrates
  // polynomial states of degree ≤ 4 exactly), and 64 times cheaper than the general default.
  SwitchingTimeOptions shooting;
  shooting.steps_per_arc = 1;
  const SwitchingTimeResult st = solve_switching_times(state_problem(x0, o), shooting);
  const std::string source =
      "SLSQP to 1e-12 on the arc durations; RK4 shooting is exact on the quadratic arcs; 1e-8 leaves room for the "
      "1e-10 final-state tolerance";
  if (!st.converged) {
    checks.push_back(unverified_check("independent.nlopt_time", 1e-8, source, st.status));
    checks.push_back(unverified_check("independent.nlopt_switch", 1e-8, source, st.status));
  } else {
    checks.push_back(judged_check("independent.nlopt_time", std::abs(st.final_time - T) <= 1e-8, st.final_time - T, 1e-8,
                                source, text("tf = %.12f, first arc u = %g", st.final_time, st.first_control)));
    // With one arc the parameterization's switch sits at either end of [0, tf].
    const double s = st.switch_times[0];
    const double off = closed_switch ? s - ts : std::min(std::abs(s), std::abs(s - st.final_time));
    checks.push_back(judged_check("independent.nlopt_switch", std::abs(off) <= 1e-8, off, 1e-8, source,
                                text("switch at %.12f", s) + (closed_switch ? "" : " (one arc: 0 or tf)")));
  }

  // 1–3 by collocation: time, switch, costates and the Hamiltonian.
  add_collocation_checks(x0, o, T, closed_switch, st, checks);
  return {std::move(checks), mesh_switch_fraction(st)};
}

}  // namespace

std::vector<Check> verify_state(const Eigen::Vector2d& x0, const VerificationOptions& o) {
  return verify_state_details(x0, o).checks;
}

VerificationReport verify(const VerificationOptions& o) {
  validate(o.bounds, "bounds.");
  validate(o.arm_case.arm);
  require_positive("closed_loop_step", o.closed_loop_step);
  require_positive("arm_sample_period", o.arm_sample_period);
  if (o.trapezoidal_meshes.empty()) throw InvalidInput("trapezoidal_meshes", "[]", "needs at least one mesh");
  if (o.hjb_grid < 2) throw InvalidInput("hjb_grid", std::to_string(o.hjb_grid), "must be at least 2");
  if (o.coverage_samples < 0 || o.coverage_samples > 1000000)
    throw InvalidInput("coverage_samples", std::to_string(o.coverage_samples), "must be between 0 and 1000000");
  (void)instantiate(o.law, 2, 1);  // a law that does not fit is bad input before any run

  VerificationReport report{o, {}, {}, CheckStatus::Pass};
  // The full arm under the law, both joints at once, at a fine sample period.
  ArmSimulationOptions sim;
  sim.plant = sim.controller_model = o.arm_case.arm;
  sim.plant_coriolis = sim.controller_coriolis = o.arm_case.coriolis;
  sim.start = o.arm_case.start;
  sim.target = o.arm_case.target;
  sim.bounds = o.bounds;
  sim.sample_period = o.arm_sample_period;
  sim.substeps = 1;
  // One instance per joint, each reset for this run.
  const std::array<std::unique_ptr<ControlLaw>, 2> joint_laws{instantiate(o.law, 2, 1), instantiate(o.law, 2, 1)};
  const std::array<TimedJointLaw, 2> timed{
      [&](double t, const Eigen::Vector2d& e) { return evaluate_scalar(*joint_laws[0], t, e); },
      [&](double t, const Eigen::Vector2d& e) { return evaluate_scalar(*joint_laws[1], t, e); }};
  std::string arm_failure;
  ArmSimulationResult arm;
  try {
    arm = simulate_arm(sim, timed);
  } catch (const LawFailure& e) {
    arm_failure = std::string("the law failed in the closed-loop arm: ") + e.what();
  }

  for (int i = 0; i < 2; ++i) {
    JointVerification jv;
    jv.joint = i + 1;
    jv.initial_state = Eigen::Vector2d(o.arm_case.start(i) - o.arm_case.target(i), 0.0);
    const BangBangPlan<double> plan = bang_bang_plan(jv.initial_state, o.bounds);
    jv.closed_form_time = plan.total();
    jv.closed_form_switch_time = plan.first_duration;
    const double T = jv.closed_form_time, ts = jv.closed_form_switch_time;
    auto& checks = jv.checks;

    const JointOutcome& joint = arm.joints[static_cast<std::size_t>(i)];
    // The band |ė| ≤ velocity tolerance is entered that tolerance / |u| early on the last arc,
    // u the bound it brakes with (1 ms at |v| = 1; 2 ms braking at 0.5), plus a few samples.
    const double tol_arm = sim.tolerance.velocity / std::abs(plan.second_control) + 5.0 * o.arm_sample_period;
    checks.push_back(judged_check(
        "time.closed_loop_arm", joint.arrival_time && std::abs(*joint.arrival_time - T) <= tol_arm,
        joint.arrival_time ? *joint.arrival_time - T : nan, tol_arm,
        "the arrival band is entered velocity_tolerance/|u| early on the last arc (1 ms at |v| = 1), plus a "
        "few samples",
        joint.arrival_time      ? text("arrives at %.6f s", *joint.arrival_time)
        : arm_failure.empty() ? "never arrives within the horizon"
                              : arm_failure));
    const bool arm_one = joint.switch_times.size() == 1;
    checks.push_back(judged_check("switch.closed_loop_arm",
                                arm_one && std::abs(joint.switch_times[0] - ts) <= 2.0 * o.arm_sample_period,
                                arm_one ? joint.switch_times[0] - ts : nan, 2.0 * o.arm_sample_period,
                                "two sample periods", std::to_string(joint.switch_times.size()) + " switch(es)"));

    // Closed loop on the double integrator, collocation, costates, the independent method.
    const StateVerification state = verify_state_details(jv.initial_state, o);
    checks.insert(checks.end(), state.checks.begin(), state.checks.end());

    // 6. The full arm by collocation, this joint's problem.
    // Its mesh has a node on the joint's switch as the independent method finds it on the double
    // integrator (the arm's θ̈ᵢ is that double integrator's control), so odd N and asymmetric
    // bounds keep the node-on-switch accuracy too.
    const Problem arm_problem = arm_acceleration_problem(o.arm_case, o.bounds, i == 0 ? ArmJoints::Joint1 : ArmJoints::Joint2);
    const SolveResult ar = solve_with_ipopt(Transcription(
        arm_problem, aligned_mesh(CollocationMethod::HermiteSimpson, o.hermite_simpson_intervals, state.switch_fraction)));
    if (ar.converged()) {
      checks.push_back(judged_check("arm.collocation", std::abs(ar.final_time - T) <= 1e-5, ar.final_time - T, 1e-5,
                                  "Hermite–Simpson with the switch on a node, as for the double integrator",
                                  text("tf = %.10f", ar.final_time)));
    } else {
      checks.push_back(unverified_check("arm.collocation", 1e-5, "", ar.solver_status));
    }
    report.joints.push_back(std::move(jv));
  }

  // 4. HJB over a grid of the phase plane (the same double integrator for both joints), and the
  // law in closed loop from a seeded sample of states beyond the paper's two.
  add_hjb_checks(o, report.shared_checks);
  add_claimed_value_checks(o, report.shared_checks);
  add_coverage_checks(o, report.shared_checks);

  // 7. Torque budget: the law's peak torques as bounds of the true minimum-time problem.
  if (o.torque_budget) {
    const auto& j1 = arm.joints[0];
    const auto& j2 = arm.joints[1];
    if (!j1.arrival_time || !j2.arrival_time) {
      report.shared_checks.push_back(unverified_check("torque_budget", 1.0, "", "the law does not bring both joints to rest"));
    } else {
      Eigen::Vector2d peak = Eigen::Vector2d::Zero();
      for (const ArmSample& s : arm.samples) peak = peak.cwiseMax(s.tau.cwiseAbs());
      const double law_time = std::max(*j1.arrival_time, *j2.arrival_time);
      ArmCase c = o.arm_case;
      c.final_time_guess = law_time;
      const Transcription t(arm_torque_problem(c, peak), MeshOptions{CollocationMethod::Trapezoidal, 200, {}});
      const MultiStartResult m = solve_multistart(t, {0.25 * law_time, 0.5 * law_time, law_time});
      if (m.best < 0) {
        report.shared_checks.push_back(unverified_check("torque_budget", 1.0, "", m.result().solver_status));
      } else {
        const double ratio_t = m.result().final_time / law_time;
        report.shared_checks.push_back(judged_check(
            "torque_budget", ratio_t <= 1.0 + 1e-3, ratio_t, 1.0 + 1e-3,
            "the law's own motion meets these torque bounds, so their minimum time cannot be longer (1e-3 for the "
            "trapezoidal overestimate at N = 200)",
            text("peak |tau| = (%.3f, %.3f) N*m; minimum time with them %.6f s", peak(0), peak(1), m.result().final_time) +
                text(" against the law's %.6f s", law_time)));
      }
    }
  }

  std::vector<Check> all = report.shared_checks;
  for (const auto& j : report.joints) all.insert(all.end(), j.checks.begin(), j.checks.end());
  report.verdict = verdict_of(all);
  return report;
}

nlohmann::json to_json(const VerificationReport& r) {
  nlohmann::json checks = nlohmann::json::array();
  for (const auto& j : r.joints)
    for (const Check& c : j.checks) {
      nlohmann::json item = to_json(c);
      item["joint"] = j.joint;
      checks.push_back(item);
    }
  for (const Check& c : r.shared_checks) checks.push_back(to_json(c));
  nlohmann::json joints = nlohmann::json::array();
  for (const auto& j : r.joints)
    joints.push_back({{"joint", j.joint},
                      {"initial_state", {j.initial_state(0), j.initial_state(1)}},
                      {"closed_form_time", j.closed_form_time},
                      {"closed_form_switch_time", j.closed_form_switch_time}});
  const VerificationOptions& o = r.options;
  return {{"command", "verify"},
          {"verdict", to_string(r.verdict)},
          {"law", o.law.name},
          {"seed", o.seed},
          {"parameters",
           {{"m1", o.arm_case.arm.m1}, {"m2", o.arm_case.arm.m2}, {"l1", o.arm_case.arm.l1}, {"l2", o.arm_case.arm.l2},
            {"g", o.arm_case.arm.g}, {"start", {o.arm_case.start(0), o.arm_case.start(1)}},
            {"target", {o.arm_case.target(0), o.arm_case.target(1)}},
            {"bounds", {{"lower", o.bounds.lower}, {"upper", o.bounds.upper}}},
            {"closed_loop_step", o.closed_loop_step}, {"arm_sample_period", o.arm_sample_period},
            {"trapezoidal_meshes", o.trapezoidal_meshes}, {"hermite_simpson_intervals", o.hermite_simpson_intervals},
            {"hjb_grid", o.hjb_grid}}},
          {"software", {{"mintime", mintime_version()}, {"eigen", eigen_version()}, {"compiler", compiler_version()}}},
          {"joints", joints},
          {"checks", checks}};
}

std::string format_table(const VerificationReport& r) {
  std::ostringstream out;
  char line[512];
  std::snprintf(line, sizeof line, "mintime verify: law %s, |v| in [%g, %g], seed %llu\n", r.options.law.name.c_str(),
                r.options.bounds.lower, r.options.bounds.upper, static_cast<unsigned long long>(r.options.seed));
  out << line;
  const auto row = [&](const std::string& joint, const Check& c) {
    std::snprintf(line, sizeof line, "  %-6s %-38s %-10s %11s  tol %-11s %s\n", joint.c_str(), c.name.c_str(),
                  to_string(c.status).c_str(), std::isfinite(c.value) ? text("%+.3e", c.value).c_str() : "-",
                  std::isfinite(c.tolerance) ? text("%.4g", c.tolerance).c_str() : "-", c.detail.c_str());
    out << line;
  };
  for (const auto& j : r.joints) {
    std::snprintf(line, sizeof line, "joint %d: e0 = %.6f rad, closed form T = %.6f s, switch at %.6f s\n", j.joint,
                  j.initial_state(0), j.closed_form_time, j.closed_form_switch_time);
    out << line;
    for (const Check& c : j.checks) row("theta" + std::to_string(j.joint), c);
  }
  for (const Check& c : r.shared_checks) row("both", c);
  out << "verdict: " << to_string(r.verdict) << "\n";
  return out.str();
}

std::string markdown_report(const VerificationReport& r) {
  const VerificationOptions& o = r.options;
  std::ostringstream out;
  out << "# mintime verify: " << to_string(r.verdict) << "\n\n";
  out << "Law under test: `" << o.law.name << "`. Arm m1 = " << o.arm_case.arm.m1 << " kg, m2 = " << o.arm_case.arm.m2
      << " kg, l1 = " << o.arm_case.arm.l1 << " m, l2 = " << o.arm_case.arm.l2 << " m, g = " << o.arm_case.arm.g
      << " m/s², " << to_string(o.arm_case.coriolis) << " Coriolis; v in [" << o.bounds.lower << ", " << o.bounds.upper
      << "] rad/s². mintime " << mintime_version() << ", Eigen " << eigen_version() << ", " << compiler_version()
      << ". Random draws from seed " << o.seed << ".\n\n";
  const auto table = [&](const std::string& heading, const std::vector<Check>& checks) {
    out << "## " << heading << "\n\n" << markdown_table(checks) << "\n";
  };
  for (const auto& j : r.joints)
    table(text("Joint %.0f: e0 = %.6f rad, closed form T = %.6f s", j.joint, j.initial_state(0), j.closed_form_time) +
              text(", switch at %.6f s", j.closed_form_switch_time),
          j.checks);
  table("Shared", r.shared_checks);
  return out.str();
}

}  // namespace mintime
