// What a control law costs per step, against the alternatives a user would otherwise write,
// measured side by side in one binary so that every figure can be read as a ratio.
// Inputs cycle through 4096 random states so that branches are not predicted for free.

#include <benchmark/benchmark.h>
#include <sleef.h>

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <optional>
#include <vector>

#include "mintime/batched_laws.hpp"
#include "mintime/double_integrator.hpp"
#include "mintime/double_integrator_problem.hpp"
#include "mintime/fast_sincos.hpp"
#include "mintime/feedback_linearization.hpp"
#include "mintime/ipopt_solver.hpp"
#include "mintime/joint_observer.hpp"
#include "mintime/random.hpp"
#include "mintime/switching_curve_law.hpp"
#include "mintime/transcription.hpp"

namespace {

using namespace mintime;

constexpr std::size_t count = 4096;  // a power of two: index with a mask

struct Inputs {
  std::vector<Eigen::Vector2d> error_states;  // (e, ė)
  std::vector<Eigen::Vector2d> theta, theta_dot, v;
  std::vector<double> x1, x2;
  Inputs() {
    RandomEngine engine(71);
    for (std::size_t i = 0; i < count; ++i) {
      error_states.push_back({uniform(engine, -3.0, 3.0), uniform(engine, -2.0, 2.0)});
      theta.push_back({uniform(engine, -std::numbers::pi, std::numbers::pi), uniform(engine, -std::numbers::pi, std::numbers::pi)});
      theta_dot.push_back({uniform(engine, -2.0, 2.0), uniform(engine, -2.0, 2.0)});
      v.push_back({uniform(engine, -1.0, 1.0), uniform(engine, -1.0, 1.0)});
      x1.push_back(error_states.back()(0));
      x2.push_back(error_states.back()(1));
    }
  }
};

const Inputs& inputs() {
  static const Inputs in;
  return in;
}

// The straightforward versions: dynamic-size Eigen, std::pow, separate sin and cos calls.
double reference_law(const Eigen::VectorXd& x) {
  const double sigma = x(0) + 0.5 * x(1) * std::abs(x(1));
  return sigma > 0 ? -1.0 : (sigma < 0 ? 1.0 : (x(1) > 0 ? -1.0 : (x(1) < 0 ? 1.0 : 0.0)));
}

double reference_time_to_go(const Eigen::VectorXd& x) {
  const double sigma = x(0) + 0.5 * x(1) * std::abs(x(1));
  if (sigma > 0 || (sigma == 0 && x(1) < 0)) {
    const double peak = std::sqrt(std::pow(x(1), 2) / 2.0 + x(0));
    return x(1) + 2.0 * peak;
  }
  const double peak = std::sqrt(std::pow(x(1), 2) / 2.0 - x(0));
  return -x(1) + 2.0 * peak;
}

Eigen::VectorXd reference_torque(const ArmParameters& p, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                 const Eigen::VectorXd& v) {
  Eigen::MatrixXd m(2, 2);
  m(0, 0) = (p.m1 + p.m2) * std::pow(p.l1, 2) + p.m2 * std::pow(p.l2, 2) + 2 * p.m2 * p.l1 * p.l2 * std::cos(q(1));
  m(0, 1) = m(1, 0) = p.m2 * std::pow(p.l2, 2) + p.m2 * p.l1 * p.l2 * std::cos(q(1));
  m(1, 1) = p.m2 * std::pow(p.l2, 2);
  Eigen::VectorXd c(2), g(2);
  const double h = p.m2 * p.l1 * p.l2 * std::sin(q(1));
  c(0) = -h * (2 * qd(0) * qd(1) + std::pow(qd(1), 2));
  c(1) = h * std::pow(qd(0), 2);
  g(0) = -(p.m1 + p.m2) * p.g * p.l1 * std::sin(q(0)) - p.m2 * p.g * p.l2 * std::sin(q(0) + q(1));
  g(1) = -p.m2 * p.g * p.l2 * std::sin(q(0) + q(1));
  return m * v + c + g;
}

// The law object a controller holds (reciprocals precomputed, branch-free selection).
void BM_Law(benchmark::State& state) {
  const Inputs& in = inputs();
  const SwitchingCurveLaw law{ControlBounds{}};
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(law(in.error_states[i++ & (count - 1)]));
  state.SetItemsProcessed(state.iterations());
}

// The generic template switching_curve_law(x, bounds), which also serves automatic differentiation.
void BM_LawFunction(benchmark::State& state) {
  const Inputs& in = inputs();
  const ControlBounds b;
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(switching_curve_law(in.error_states[i++ & (count - 1)], b));
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_LawReference(benchmark::State& state) {
  const Inputs& in = inputs();
  std::vector<Eigen::VectorXd> xs(in.error_states.begin(), in.error_states.end());
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(reference_law(xs[i++ & (count - 1)]));
  state.SetItemsProcessed(state.iterations());
}

void BM_TimeToGo(benchmark::State& state) {
  const Inputs& in = inputs();
  const ControlBounds b;
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(time_to_go(in.error_states[i++ & (count - 1)], b));
  state.SetItemsProcessed(state.iterations());
}

void BM_TimeToGoReference(benchmark::State& state) {
  const Inputs& in = inputs();
  std::vector<Eigen::VectorXd> xs(in.error_states.begin(), in.error_states.end());
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(reference_time_to_go(xs[i++ & (count - 1)]));
  state.SetItemsProcessed(state.iterations());
}

template <bool fast>
void BM_FeedbackLinearization(benchmark::State& state) {
  const Inputs& in = inputs();
  const ArmParameters p;
  const auto model = static_cast<CoriolisModel>(state.range(0));
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t k = i++ & (count - 1);
    if constexpr (fast) {
      benchmark::DoNotOptimize(feedback_linearization_torque_fast(p, in.theta[k], in.theta_dot[k], in.v[k], model));
    } else {
      benchmark::DoNotOptimize(feedback_linearization_torque<double>(p, in.theta[k], in.theta_dot[k], in.v[k], model));
    }
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_FeedbackLinearizationReference(benchmark::State& state) {
  const Inputs& in = inputs();
  const ArmParameters p;
  std::vector<Eigen::VectorXd> q(in.theta.begin(), in.theta.end()), qd(in.theta_dot.begin(), in.theta_dot.end()),
      v(in.v.begin(), in.v.end());
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t k = i++ & (count - 1);
    benchmark::DoNotOptimize(reference_torque(p, q[k], qd[k], v[k]));
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_ObserverStep(benchmark::State& state) {
  const Inputs& in = inputs();
  const double ts = 1e-3;
  JointObserver observer(kalman_design(ts, 0.03 * 0.03 / 3.0, 1.0).gain, ts);
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t k = i++ & (count - 1);
    benchmark::DoNotOptimize(observer.update(in.x1[k], in.v[k](0)));
  }
  state.SetItemsProcessed(state.iterations());
}

// The whole controller for both joints: each joint's observer update from its measured angle and
// last control, the law on the estimates, then the torque (4) from the estimates.
class ArmController {
 public:
  ArmController() : observers_{JointObserver(gain(), ts), JointObserver(gain(), ts)} {}
  Eigen::Vector2d step(const Eigen::Vector2d& measured) {
    const Eigen::Vector2d& e1 = observers_[0].update(measured(0) - target_(0), v_(0));
    const Eigen::Vector2d& e2 = observers_[1].update(measured(1) - target_(1), v_(1));
    v_ = Eigen::Vector2d(law_(e1), law_(e2));
    const Eigen::Vector2d theta(e1(0) + target_(0), e2(0) + target_(1)), theta_dot(e1(1), e2(1));
    return feedback_linearization_torque_fast(arm_, theta, theta_dot, v_, CoriolisModel::EulerLagrange);
  }

 private:
  static constexpr double ts = 1e-3;
  static ObserverGain gain() { return kalman_design(ts, 0.03 * 0.03 / 3.0, 1.0).gain; }
  ArmParameters arm_;
  SwitchingCurveLaw law_{ControlBounds{}};
  std::array<JointObserver, 2> observers_;
  Eigen::Vector2d target_{std::numbers::pi / 2, -std::numbers::pi / 2};
  Eigen::Vector2d v_ = Eigen::Vector2d::Zero();
};

// Throughput: the steps' inputs are independent, so consecutive steps may overlap.
void BM_ControllerStepWithObserver(benchmark::State& state) {
  const Inputs& in = inputs();
  ArmController controller;
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(controller.step(in.theta[i++ & (count - 1)]));
  state.SetItemsProcessed(state.iterations());
}

// The same step as a latency: the next measured angle depends on the last torque (through
// + 0·τ, which the compiler may not fold), so steps cannot overlap in the pipeline and the time
// per step is the time from a measurement to its torque.
void BM_ControllerStepWithObserverLatency(benchmark::State& state) {
  const Inputs& in = inputs();
  ArmController controller;
  Eigen::Vector2d tau = Eigen::Vector2d::Zero();
  std::size_t i = 0;
  for (auto _ : state) {
    tau = controller.step(in.theta[i++ & (count - 1)] + 0.0 * tau);
    benchmark::DoNotOptimize(tau);
  }
  state.SetItemsProcessed(state.iterations());
}

// The previous solution as a guess for the problem one sample later: times shifted by Ts, the
// part already flown dropped, the current state at t = 0.
TrajectoryGuess shifted_guess(const SolveResult& last, const Eigen::Vector2d& x, double ts) {
  std::vector<Eigen::Index> kept;
  for (Eigen::Index k = 0; k < last.times.size(); ++k)
    if (last.times(k) > ts) kept.push_back(k);
  const auto rows = static_cast<Eigen::Index>(kept.size()) + 1;
  TrajectoryGuess g{last.final_time - ts, Eigen::VectorXd(rows), Eigen::MatrixXd(rows, 2),
                    Eigen::MatrixXd(rows, 1)};
  g.times(0) = 0.0;
  g.states.row(0) = x.transpose();
  g.controls(0, 0) = last.controls(kept.empty() ? 0 : kept.front(), 0);
  for (Eigen::Index r = 1; r < rows; ++r) {
    const Eigen::Index k = kept[static_cast<std::size_t>(r - 1)];
    g.times(r) = last.times(k) - ts;
    g.states.row(r) = last.states.row(k);
    g.controls(r, 0) = last.controls(k, 0);
  }
  return g;
}

// The MPC alternative: at every control step, re-solve the remaining minimum-time problem of one
// joint from the current state (trapezoidal collocation, N intervals, Ipopt), warm-started from the
// previous solution shifted by Ts, and apply its first control for one sample. The loop flies the
// double integrator from (π, 0) and starts over when less than 0.5 s is left.
void BM_MpcStep(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const ControlBounds b;
  const double ts = 1e-3;
  const Eigen::Vector2d start(std::numbers::pi, 0.0);
  Eigen::Vector2d x = start;
  std::optional<SolveResult> last;
  double iterations = 0.0;
  for (auto _ : state) {
    DoubleIntegratorProblemOptions po;
    po.start = x;
    po.bounds = b;
    po.final_time_guess = last ? last->final_time - ts : time_to_go(x, b) * 1.5;
    const Transcription t(double_integrator_problem(po), MeshOptions{CollocationMethod::Trapezoidal, n, {}});
    SolveResult r = solve_with_ipopt(t, {}, last ? t.guess_from(shifted_guess(*last, x, ts)) : std::vector<double>{});
    if (!r.converged()) {
      state.SkipWithError(("Ipopt: " + r.solver_status).c_str());
      break;
    }
    iterations += r.iterations;
    x = propagate_constant_control(x, r.controls(0, 0), ts);
    last = std::move(r);
    if (time_to_go(x, b) < 0.5) {
      x = start;
      last.reset();
    }
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["ipopt_iterations"] =
      benchmark::Counter(iterations / static_cast<double>(std::max<benchmark::IterationCount>(1, state.iterations())));
}

// One controller step for both joints without an observer (noise-free state): the law on each
// joint's error, then the torque (4).
void BM_ControllerStep(benchmark::State& state) {
  const Inputs& in = inputs();
  const ArmParameters p;
  const SwitchingCurveLaw law{ControlBounds{}};
  const Eigen::Vector2d target(std::numbers::pi / 2, -std::numbers::pi / 2);
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t k = i++ & (count - 1);
    const Eigen::Vector2d& q = in.theta[k];
    const Eigen::Vector2d& qd = in.theta_dot[k];
    const Eigen::Vector2d v(law(Eigen::Vector2d(q(0) - target(0), qd(0))),
                            law(Eigen::Vector2d(q(1) - target(1), qd(1))));
    benchmark::DoNotOptimize(feedback_linearization_torque_fast(p, q, qd, v, CoriolisModel::EulerLagrange));
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_BatchedLaw(benchmark::State& state) {
  const Inputs& in = inputs();
  std::vector<double> v(count);
  for (auto _ : state) {
    switching_curve_law_batch(in.x1.data(), in.x2.data(), v.data(), count, ControlBounds{});
    benchmark::DoNotOptimize(v.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(count));
}

void BM_BatchedTimeToGo(benchmark::State& state) {
  const Inputs& in = inputs();
  std::vector<double> t(count);
  for (auto _ : state) {
    time_to_go_batch(in.x1.data(), in.x2.data(), t.data(), count, ControlBounds{});
    benchmark::DoNotOptimize(t.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(count));
}

}  // namespace

// sin and cos of one angle, as the torque (4) needs twice per step: glibc (std::sin and std::cos,
// which GCC merges into one sincos call), mintime's fast_sincos, and SLEEF's scalar functions
// with 1.0- and 3.5-ulp error bounds. Counter max_ulp: the largest difference from glibc over the
// 4096 angles, in units in the last place of glibc's value.
enum class SinCosImplementation { Glibc, Fast, SleefU10, SleefU35 };

SinCos sincos_by(SinCosImplementation which, double x) {
  switch (which) {
    case SinCosImplementation::Glibc:
      return {std::sin(x), std::cos(x)};
    case SinCosImplementation::Fast:
      return fast_sincos(x);
    case SinCosImplementation::SleefU10: {
      const Sleef_double2 r = Sleef_sincos_u10(x);
      return {r.x, r.y};
    }
    case SinCosImplementation::SleefU35: {
      const Sleef_double2 r = Sleef_sincos_u35(x);
      return {r.x, r.y};
    }
  }
  return {};
}

double ulps(double value, double reference) {
  const double ulp = std::nextafter(std::abs(reference), INFINITY) - std::abs(reference);
  return std::abs(value - reference) / ulp;
}

template <SinCosImplementation Which>
void BM_SinCos(benchmark::State& state) {
  const Inputs& in = inputs();
  double worst = 0.0;
  for (std::size_t i = 0; i < count; ++i) {
    const double x = in.theta[i](0);
    const SinCos r = sincos_by(Which, x);
    worst = std::max({worst, ulps(r.sin, std::sin(x)), ulps(r.cos, std::cos(x))});
  }
  std::size_t i = 0;
  for (auto _ : state) {
    const SinCos r = sincos_by(Which, in.theta[i++ & (count - 1)](0));
    benchmark::DoNotOptimize(r);
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["max_ulp"] = worst;
}

BENCHMARK(BM_Law);
BENCHMARK(BM_LawFunction);
BENCHMARK(BM_LawReference);
BENCHMARK(BM_TimeToGo);
BENCHMARK(BM_TimeToGoReference);
BENCHMARK(BM_FeedbackLinearization<true>)->Arg(0)->Arg(1)->ArgName("coriolis");
BENCHMARK(BM_FeedbackLinearization<false>)->Arg(0)->Arg(1)->ArgName("coriolis");
BENCHMARK(BM_FeedbackLinearizationReference);
BENCHMARK(BM_ControllerStep);
BENCHMARK(BM_ObserverStep);
BENCHMARK(BM_ControllerStepWithObserver);
BENCHMARK(BM_ControllerStepWithObserverLatency);
BENCHMARK(BM_MpcStep)->Arg(20)->Arg(50)->ArgName("N")->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BatchedLaw);
BENCHMARK(BM_BatchedTimeToGo);
BENCHMARK(BM_SinCos<SinCosImplementation::Glibc>);
BENCHMARK(BM_SinCos<SinCosImplementation::Fast>);
BENCHMARK(BM_SinCos<SinCosImplementation::SleefU10>);
BENCHMARK(BM_SinCos<SinCosImplementation::SleefU35>);
BENCHMARK_MAIN();
