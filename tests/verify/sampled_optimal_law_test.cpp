// The general verifier's arrival band and gap tolerance (closed_loop.hpp, problem_checks.hpp)
// against the laws whose optimum is known in closed form: the double integrator's switching
// curve law, sampled every Ts. From 1000 seeded states per pair of bounds, symmetric or not, the
// exactly optimal law arrives within the derived band no later than the derived tolerance after
// the optimum's own entry into it (docs/verification.md, "The arrival band" and "The gap"); a
// curve built for bounds 10 % too large is late from many of the same states. The same for the
// harmonic oscillator ẍ = −x + u, |u| ≤ 1, and its semicircle law (make_semicircle_law), from
// 1000 states whose optimum is built backward from the target (backward_oscillator_optimum).

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include "mintime/closed_loop.hpp"
#include "mintime/double_integrator.hpp"
#include "mintime/double_integrator_problem.hpp"
#include "mintime/error.hpp"
#include "mintime/harmonic_oscillator_problem.hpp"
#include "mintime/joint_laws.hpp"
#include "mintime/random.hpp"
#include "problem_checks.hpp"

namespace mintime {
namespace {

constexpr double Ts = 1e-3;  // the general verifier's default sample period

// The closed form's optimum from x0 as arcs: its first arc, then its second where it has one.
BangBangTrajectory closed_form_optimum(const Eigen::Vector2d& x0, const ControlBounds& bounds) {
  const BangBangPlan<double> plan = bang_bang_plan(x0, bounds);
  BangBangTrajectory t;
  t.initial_state = x0;
  // One step per arc: RK4 is exact on the double integrator's quadratic arcs.
  t.arcs.push_back({Eigen::VectorXd::Constant(1, plan.first_control), plan.first_duration, 1});
  if (plan.second_duration > 0.0)
    t.arcs.push_back({Eigen::VectorXd::Constant(1, plan.second_control), plan.second_duration, 1});
  return t;
}

// Why `law` sampled every Ts from the optimum's initial state is late on `problem`: its arrival
// more than the derived gap tolerance after the optimum's own band entry, or never; empty when
// it is not.
std::string lateness(const Problem& problem, const JointLaw& law, const BangBangTrajectory& optimum) {
  const Eigen::Vector2d x0 = optimum.initial_state;
  ClosedLoopOptions o;
  o.sample_period = Ts;
  o.horizon = 3.0 * optimum.final_time() + 1.0;
  o.arrival_band = derived_arrival_band(problem, SolveResult{}, optimum, Ts);
  const std::unique_ptr<ControlLaw> instance = instantiate(joint_law_under_test("law", law), 2, 1);
  const ClosedLoopRun run = run_closed_loop(problem, *instance, x0, o);
  const std::optional<double> entry = band_entry_time(problem, optimum, o.arrival_band, Ts);
  const double tolerance = detail::derived_gap_tolerance(problem, static_cast<int>(optimum.arcs.size()) - 1, Ts);
  EXPECT_TRUE(entry.has_value());
  if (run.arrival && entry && *run.arrival - *entry <= tolerance) return "";
  return "from (" + std::to_string(x0(0)) + ", " + std::to_string(x0(1)) + "), T* = " +
         std::to_string(optimum.final_time()) + ": " +
         (run.arrival && entry ? "gap " + std::to_string(*run.arrival - *entry) + " s against " +
                                     std::to_string(tolerance) + " s"
                               : std::string("never arrives"));
}

// How many of `count` seeded states over [−4, 4] × [−3, 3] `law` reaches the target late.
int late_states(const JointLaw& law, const ControlBounds& bounds, int count, std::string& first_late) {
  RandomEngine engine(1);  // seeded: the same 1000 states every run
  int late = 0;
  for (int k = 0; k < count; ++k) {
    const Eigen::Vector2d x0{uniform(engine, -4.0, 4.0), uniform(engine, -3.0, 3.0)};
    DoubleIntegratorProblemOptions po;
    po.start = x0;
    po.bounds = bounds;
    const std::string why = lateness(double_integrator_problem(po), law, closed_form_optimum(x0, bounds));
    if (!why.empty() && late++ == 0) first_late = why;
  }
  return late;
}

// "from_minus2_to_1" for bounds (−2, 1): the test's name.
std::string bounds_name(const ::testing::TestParamInfo<ControlBounds>& info) {
  const auto shown = [](double v) {
    std::string text = format_value(std::abs(v));
    for (char& c : text) c = c == '.' ? 'p' : c;
    return (v < 0.0 ? "minus" : "") + text;
  };
  return "from_" + shown(info.param.lower) + "_to_" + shown(info.param.upper);
}

class SampledOptimalLaw : public ::testing::TestWithParam<ControlBounds> {};

TEST_P(SampledOptimalLaw, ArrivesWithinTheDerivedGapFromEveryState) {
  const ControlBounds bounds = GetParam();
  std::string first_late;
  EXPECT_EQ(late_states(make_switching_curve_law(bounds), bounds, 1000, first_late), 0) << first_late;
}

TEST_P(SampledOptimalLaw, ACurveForBoundsTenPerCentTooLargeIsLate) {
  // Its curve x1 + x2|x2|/(2·1.1·U) = 0 brakes too late: it overshoots and comes back, a loss far
  // beyond a few samples from every state whose braking arc is long enough to show it.
  const ControlBounds bounds = GetParam();
  const ControlBounds misstated{1.1 * bounds.lower, 1.1 * bounds.upper};
  std::string first_late;
  EXPECT_GT(late_states(make_switching_curve_law(misstated), bounds, 200, first_late), 100);
}

INSTANTIATE_TEST_SUITE_P(Bounds, SampledOptimalLaw,
                         ::testing::Values(ControlBounds{-1.0, 1.0}, ControlBounds{-2.0, 1.0},
                                           ControlBounds{-1.0, 3.0}, ControlBounds{-0.1, 1.0}),
                         bounds_name);

// An optimum built backward from the origin: the costate's λ₂ = A·sin(t + φ) has its zeros π
// apart, so an extremal has a first arc of τ₁ ≤ π, then arcs of exactly π, then a last arc τ_L < π,
// the control ±1 alternating; on a linear system with bounded control every extremal to the
// origin is the time-optimal motion (Pontryagin et al. 1962, §III.14). Going back by τ on u
// turns (x₁ − u, x₂) by τ counterclockwise. From 1 to 3 switches, durations drawn from `engine`:
// a state with none left lies on the switching curve itself, a set of measure zero that a uniform
// sample never draws, and where a sampled law chatters about the curve as it rides it.
BangBangTrajectory backward_oscillator_optimum(RandomEngine& engine) {
  const int switches = static_cast<int>(std::floor(uniform(engine, 1.0, 4.0)));
  const double last_control = uniform(engine, -1.0, 1.0) < 0.0 ? -1.0 : 1.0;
  std::vector<double> durations(static_cast<std::size_t>(switches) + 1, M_PI);
  durations.back() = uniform(engine, 0.05, M_PI - 0.05);
  durations.front() = uniform(engine, 0.05, M_PI - 0.05);
  Eigen::Vector2d x = Eigen::Vector2d::Zero();
  BangBangTrajectory t;
  double u = last_control;
  for (std::size_t k = durations.size(); k-- > 0; u = -u) {
    const double c = std::cos(durations[k]), s = std::sin(durations[k]);
    const Eigen::Vector2d z(x(0) - u, x(1));
    x = Eigen::Vector2d(c * z(0) - s * z(1) + u, s * z(0) + c * z(1));
    // RK4 at h ≤ 1e-3 on a circle: 1e-13 per unit of time, far below the band's millimetres.
    const int steps = static_cast<int>(std::ceil(durations[k] / 1e-3));
    t.arcs.insert(t.arcs.begin(), {Eigen::VectorXd::Constant(1, u), durations[k], steps});
  }
  t.initial_state = x;
  return t;
}

// How many of `count` backward-built optima `law` does not reach within the derived tolerance.
int late_oscillator_states(const JointLaw& law, int count, std::string& first_late) {
  RandomEngine engine(1);  // seeded: the same states every run
  int late = 0;
  for (int k = 0; k < count; ++k) {
    const BangBangTrajectory optimum = backward_oscillator_optimum(engine);
    const std::string why = lateness(harmonic_oscillator_problem(optimum.initial_state), law, optimum);
    if (!why.empty() && late++ == 0) first_late = why;
  }
  return late;
}

TEST(SampledOptimalOscillatorLaw, ArrivesWithinTheDerivedGapFromEveryState) {
  std::string first_late;
  EXPECT_EQ(late_oscillator_states(make_semicircle_law(1.0), 1000, first_late), 0) << first_late;
}

TEST(SampledOptimalOscillatorLaw, ACurveForABoundTenPerCentTooLargeIsLate) {
  // Its semicircles of radius 1.1 about ±1.1, ±3.3, … are not where the arcs of |u| = 1 meet
  // the target: the law switches off the optimum's switching curve and comes back.
  std::string first_late;
  EXPECT_GT(late_oscillator_states(make_semicircle_law(1.1), 200, first_late), 100);
}

}  // namespace
}  // namespace mintime
