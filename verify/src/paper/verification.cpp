#include "mintime/verification.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "check_text.hpp"
#include "mintime/arm_simulation.hpp"
#include "mintime/double_integrator_problem.hpp"
#include "mintime/error.hpp"
#include "mintime/ipopt_solver.hpp"
#include "mintime/printf_string.hpp"
#include "mintime/problem_verification.hpp"
#include "mintime/switching_time_solver.hpp"
#include "paper_checks.hpp"

namespace mintime {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
using namespace paper_case;

// The checks of one state, and the switch fraction its collocation meshes were aligned with.
struct StateVerification {
  std::vector<Check> checks;
  std::optional<double> switch_fraction;
};

// time.closed_loop_double_integrator and switch.closed_loop_double_integrator: the law sampled
// every h on the double integrator from x0, against the closed form's T and switch ts.
void add_sampled_law_checks(ControlLaw& law, const Eigen::Vector2d& x0, const VerificationOptions& o, double T,
                            std::optional<double> closed_switch, std::vector<Check>& checks) {
  const double h = o.closed_loop_step;
  const SampledRun run = sampled_double_integrator(law, x0, o.bounds, h, 3.0 * T + 1.0);
  const double tol_di = (2.0 + bound_ratio(o.bounds)) * h;
  checks.push_back(judged_check(Verifier::PaperCase, "time.closed_loop_double_integrator",
                                run.arrival && std::abs(*run.arrival - T) <= tol_di,
                                run.arrival ? *run.arrival - T : nan, tol_di,
                                run.arrival           ? printf_string("arrives at %.6f s", *run.arrival)
                                : run.failure.empty() ? "never arrives within 3T + 1 s"
                                                      : run.failure));
  // (From a state on the curve the sampled law crosses it back and forth while riding it, so its
  // switch count says nothing there; the arrival check above still applies.)
  if (!closed_switch) return;
  const double ts = *closed_switch;
  const bool one_switch = run.switches.size() == 1;
  checks.push_back(judged_check(Verifier::PaperCase, "switch.closed_loop_double_integrator",
                                one_switch && std::abs(run.switches[0] - ts) <= 2.0 * h,
                                one_switch ? run.switches[0] - ts : nan, 2.0 * h,
                                std::to_string(run.switches.size()) + " switch(es) before arrival"));
}

// independent.nlopt_time and independent.nlopt_switch: NLopt on switching times, shooting on the
// dynamics, against the closed form. One RK4 step per arc: exact on the double integrator's
// quadratic arcs (RK4 integrates polynomial states of degree ≤ 4 exactly), and 64 times cheaper
// than the general default. The result, whose switch the collocation meshes align with.
SwitchingTimeResult add_independent_checks(const Eigen::Vector2d& x0, const VerificationOptions& o, double T,
                                           std::optional<double> closed_switch, std::vector<Check>& checks) {
  SwitchingTimeOptions shooting;
  shooting.steps_per_arc = 1;
  const SwitchingTimeResult st = solve_switching_times(state_problem(x0, o), shooting);
  if (!st.converged) {
    checks.push_back(unverified_check(Verifier::PaperCase, "independent.nlopt_time", nan, st.status));
    checks.push_back(unverified_check(Verifier::PaperCase, "independent.nlopt_switch", nan, st.status));
    return st;
  }
  checks.push_back(
      fixed_tolerance_check(Verifier::PaperCase, "independent.nlopt_time", st.final_time - T,
                            printf_string("tf = %.12f, first arc u = %g", st.final_time, st.first_control)));
  // With one arc the parameterization's switch sits at either end of [0, tf].
  const double s = st.switch_times[0];
  const double off = closed_switch ? s - *closed_switch : std::min(std::abs(s), std::abs(s - st.final_time));
  checks.push_back(
      fixed_tolerance_check(Verifier::PaperCase, "independent.nlopt_switch", off,
                            printf_string("switch at %.12f", s) + (closed_switch ? "" : " (one arc: 0 or tf)")));
  return st;
}

StateVerification verify_state_details(const Eigen::Vector2d& x0, const VerificationOptions& o) {
  validate(o.bounds, "bounds.");
  require_finite("x0[0]", x0(0));
  require_finite("x0[1]", x0(1));
  const std::unique_ptr<ControlLaw> law = instantiate(o.law, 2, 1);
  if (x0.isZero(0.0)) throw InvalidInput("x0", "(0, 0)", "is the target: T = 0, nothing to verify");
  const BangBangPlan<double> plan = bang_bang_plan(x0, o.bounds);
  const double T = plan.total();
  // On the switching curve the optimal control is one arc: no switch to check for.
  std::optional<double> closed_switch;
  if (plan.first_duration > 0.0 && plan.second_duration > 0.0) closed_switch = plan.first_duration;
  std::vector<Check> checks;
  add_sampled_law_checks(*law, x0, o, T, closed_switch, checks);
  const SwitchingTimeResult st = add_independent_checks(x0, o, T, closed_switch, checks);
  // By collocation: time, switch, costates and the Hamiltonian.
  add_collocation_checks(x0, o, T, closed_switch, st, checks);
  return {std::move(checks), mesh_switch_fraction(st)};
}

}  // namespace

std::vector<Check> verify_state(const Eigen::Vector2d& x0, const VerificationOptions& o) {
  return verify_state_details(x0, o).checks;
}

void validate(const VerificationOptions& o) {
  validate(o.bounds, "bounds.");
  validate(o.arm_case.arm);
  require_positive("closed_loop_step", o.closed_loop_step);
  require_positive("arm_sample_period", o.arm_sample_period);
  // The runs' horizons: 3 T + 1 s of the sampled double integrator, T + 1 s of the arm (T the
  // slower joint's closed-form time).
  double slowest = 0.0;
  for (int i = 0; i < 2; ++i) {
    const Eigen::Vector2d x0(o.arm_case.start(i) - o.arm_case.target(i), 0.0);
    slowest = std::max(slowest, time_to_go(x0, o.bounds));
  }
  require_integration_budget(3.0 * slowest + 1.0, o.closed_loop_step, 1, {"closed_loop_step", "", 1});
  require_integration_budget(slowest + 1.0, o.arm_sample_period, 1, {"arm_sample_period", "", 1});
  const std::vector<int>& meshes = o.trapezoidal_meshes;
  // Richardson's observed order takes three meshes; with fewer the check could never pass.
  if (meshes.size() < 3)
    throw InvalidInput("trapezoidal_meshes", std::to_string(meshes.size()) + " meshes",
                       "needs at least three (the observed order takes three)");
  for (std::size_t k = 0; k < meshes.size(); ++k) {
    if (meshes[k] < 2 || meshes[k] > 100000)
      throw InvalidInput("trapezoidal_meshes", std::to_string(meshes[k]), "must be between 2 and 100000");
    if (k > 0 && meshes[k] != 2 * meshes[k - 1])
      throw InvalidInput("trapezoidal_meshes", std::to_string(meshes[k]), "must be twice the mesh before it");
  }
  if (o.hermite_simpson_intervals < 2 || o.hermite_simpson_intervals > 100000)
    throw InvalidInput("hermite_simpson_intervals", std::to_string(o.hermite_simpson_intervals),
                       "must be between 2 and 100000");
  if (o.hjb_grid < 2 || o.hjb_grid > 1000)
    throw InvalidInput("hjb_grid", std::to_string(o.hjb_grid), "must be between 2 and 1000");
  if (o.coverage_samples < 0 || o.coverage_samples > 1000000)
    throw InvalidInput("coverage_samples", std::to_string(o.coverage_samples), "must be between 0 and 1000000");
  for (int i = 0; i < 2; ++i) {
    const std::string field = "arm_case.start[" + std::to_string(i) + "]";
    require_finite(field, o.arm_case.start(i));
    require_finite("arm_case.target[" + std::to_string(i) + "]", o.arm_case.target(i));
    if (o.arm_case.start(i) == o.arm_case.target(i))
      throw InvalidInput(field, format_value(o.arm_case.start(i)),
                         "is the joint's target: it does not move, and T = 0 leaves nothing to verify");
  }
  (void)instantiate(o.law, 2, 1);  // a law that does not fit is bad input before any run
}

namespace {

// The full arm under the law, both joints at once, at a fine sample period; a law that fails on
// it is a failed check, not an error.
struct ArmRun {
  ArmSimulationOptions simulation;
  ArmSimulationResult result;
  std::string failure;
};

ArmRun closed_loop_arm(const VerificationOptions& o) {
  ArmRun run;
  ArmSimulationOptions& sim = run.simulation;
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
  try {
    run.result = simulate_arm(sim, timed);
  } catch (const LawFailure& e) {
    run.failure = std::string("the law failed in the closed-loop arm: ") + e.what();
  }
  return run;
}

// time.closed_loop_arm and switch.closed_loop_arm of joint i against its closed form.
void add_closed_loop_arm_checks(const ArmRun& run, int i, const BangBangPlan<double>& plan,
                                const VerificationOptions& o, std::vector<Check>& checks) {
  const double T = plan.total(), ts = plan.first_duration;
  const JointOutcome& joint = run.result.joints[static_cast<std::size_t>(i)];
  // The band |ė| ≤ velocity tolerance is entered that tolerance / |u| early on the last arc,
  // u the bound it brakes with (1 ms at |v| = 1; 2 ms braking at 0.5), plus a few samples.
  const double tol_arm =
      run.simulation.tolerance.velocity / std::abs(plan.second_control) + 5.0 * o.arm_sample_period;
  checks.push_back(judged_check(Verifier::PaperCase, "time.closed_loop_arm",
                                joint.arrival_time && std::abs(*joint.arrival_time - T) <= tol_arm,
                                joint.arrival_time ? *joint.arrival_time - T : nan, tol_arm,
                                joint.arrival_time   ? printf_string("arrives at %.6f s", *joint.arrival_time)
                                : run.failure.empty() ? "never arrives within the horizon"
                                                      : run.failure));
  const bool arm_one = joint.switch_times.size() == 1;
  checks.push_back(judged_check(Verifier::PaperCase, "switch.closed_loop_arm",
                                arm_one && std::abs(joint.switch_times[0] - ts) <= 2.0 * o.arm_sample_period,
                                arm_one ? joint.switch_times[0] - ts : nan, 2.0 * o.arm_sample_period,
                                std::to_string(joint.switch_times.size()) + " switch(es)"));
}

// arm.collocation: the full arm by collocation, joint i's problem. Its mesh has a node on the
// joint's switch as the independent method finds it on the double integrator (the arm's θ̈ᵢ is
// that double integrator's control), so odd N and asymmetric bounds keep the node-on-switch
// accuracy too.
void add_arm_collocation_check(const VerificationOptions& o, int i, double T, std::optional<double> switch_fraction,
                               std::vector<Check>& checks) {
  const ArmJoints joint = i == 0 ? ArmJoints::Joint1 : ArmJoints::Joint2;
  const MeshOptions mesh = aligned_mesh(CollocationMethod::HermiteSimpson, o.hermite_simpson_intervals, switch_fraction);
  const SolveResult ar = solve_with_ipopt(Transcription(arm_acceleration_problem(o.arm_case, o.bounds, joint), mesh));
  if (!ar.converged()) {
    checks.push_back(unverified_check(Verifier::PaperCase, "arm.collocation", nan, ar.solver_status));
    return;
  }
  checks.push_back(fixed_tolerance_check(Verifier::PaperCase, "arm.collocation", ar.final_time - T,
                                         printf_string("tf = %.10f", ar.final_time)));
}

// The general verifier on the double integrator from x0 (not the target): the law sampled every
// closed_loop_step, against the optimum found by collocation and certified; its claimed V and the
// coverage are checked once, over the phase plane (shared checks).
std::vector<Check> general_joint_checks(const VerificationOptions& o, const Eigen::Vector2d& x0) {
  if (x0.isZero(0.0)) return {};
  DoubleIntegratorProblemOptions po;
  po.start = x0;
  po.bounds = o.bounds;
  po.final_time_guess = std::max(1e-3, time_to_go(x0, o.bounds));  // the multi-start's scale
  ProblemVerificationOptions g;
  g.closed_loop.sample_period = o.closed_loop_step;
  g.optimum.trapezoidal_meshes = o.trapezoidal_meshes;
  g.optimum.hermite_simpson_intervals = o.hermite_simpson_intervals;
  g.coverage_samples = 0;
  g.seed = o.seed;
  LawUnderTest law = o.law;
  law.time_to_go = {};
  return verify_problem(double_integrator_problem(po), law, g).checks;
}

// Every check of joint i: the closed-loop arm, the double integrator's, the arm's collocation.
JointVerification verify_joint(const VerificationOptions& o, int i, const ArmRun& run) {
  JointVerification jv;
  jv.joint = i + 1;
  jv.initial_state = Eigen::Vector2d(o.arm_case.start(i) - o.arm_case.target(i), 0.0);
  const BangBangPlan<double> plan = bang_bang_plan(jv.initial_state, o.bounds);
  jv.closed_form_time = plan.total();
  jv.closed_form_switch_time = plan.first_duration;
  add_closed_loop_arm_checks(run, i, plan, o, jv.checks);
  // Closed loop on the double integrator, collocation, costates, the independent method.
  const StateVerification state = verify_state_details(jv.initial_state, o);
  jv.checks.insert(jv.checks.end(), state.checks.begin(), state.checks.end());
  add_arm_collocation_check(o, i, jv.closed_form_time, state.switch_fraction, jv.checks);
  jv.general_checks = general_joint_checks(o, jv.initial_state);
  return jv;
}

// torque_budget: the law's peak torques as bounds of the true minimum-time problem.
void add_torque_budget_check(const VerificationOptions& o, const ArmSimulationResult& arm, std::vector<Check>& checks) {
  const auto& j1 = arm.joints[0];
  const auto& j2 = arm.joints[1];
  if (!j1.arrival_time || !j2.arrival_time) {
    checks.push_back(
        unverified_check(Verifier::PaperCase, "torque_budget", nan, "the law does not bring both joints to rest"));
    return;
  }
  Eigen::Vector2d peak = Eigen::Vector2d::Zero();
  for (const ArmSample& s : arm.samples) peak = peak.cwiseMax(s.tau.cwiseAbs());
  const double law_time = std::max(*j1.arrival_time, *j2.arrival_time);
  ArmCase c = o.arm_case;
  c.final_time_guess = law_time;
  const Transcription t(arm_torque_problem(c, peak), MeshOptions{CollocationMethod::Trapezoidal, 200, {}});
  const MultiStartResult m = solve_multistart(t, {0.25 * law_time, 0.5 * law_time, law_time});
  if (m.best < 0) {
    checks.push_back(unverified_check(Verifier::PaperCase, "torque_budget", nan, m.result().solver_status));
    return;
  }
  const double ratio_t = m.result().final_time / law_time;
  checks.push_back(fixed_tolerance_check(
      Verifier::PaperCase, "torque_budget", ratio_t,
      printf_string("peak |tau| = (%.3f, %.3f) N*m; minimum time with them %.6f s", peak(0), peak(1),
                    m.result().final_time) +
          printf_string(" against the law's %.6f s", law_time)));
}

}  // namespace

VerificationReport verify(const VerificationOptions& o) {
  validate(o);
  VerificationReport report{o, {}, {}, CheckStatus::Pass};
  const ArmRun arm = closed_loop_arm(o);
  for (int i = 0; i < 2; ++i) report.joints.push_back(verify_joint(o, i, arm));
  // HJB over a grid of the phase plane (the same double integrator for both joints), and the law
  // in closed loop from a seeded sample of states beyond the paper's two.
  add_hjb_checks(o, report.shared_checks);
  add_claimed_value_checks(o, report.shared_checks);
  add_closed_form_coverage_check(o, report.shared_checks);
  if (o.torque_budget) add_torque_budget_check(o, arm.result, report.shared_checks);
  std::vector<Check> all = report.shared_checks;
  for (const auto& j : report.joints) {
    all.insert(all.end(), j.checks.begin(), j.checks.end());
    all.insert(all.end(), j.general_checks.begin(), j.general_checks.end());
  }
  report.verdict = verdict_of(all);
  return report;
}

}  // namespace mintime
