// What verification costs: the paper-case checks of one initial state (what `verify --sweep`
// repeats per state, so its inverse is the sweep's states per second per core), and a whole
// general verification (`verify --problem`) of each built-in problem.

#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "mintime/double_integrator_problem.hpp"
#include "mintime/joint_laws.hpp"
#include "mintime/problem_verification.hpp"
#include "mintime/sweep.hpp"
#include "mintime/torque_feasible_law.hpp"
#include "mintime/verification.hpp"

namespace {

using namespace mintime;

// The default sweep's 21 × 21 states but the target, in index order: one per iteration.
void BM_VerifyState(benchmark::State& state) {
  std::vector<Eigen::Vector2d> states;
  for (const Eigen::Vector2d& x : sweep_states(SweepGrid{}))
    if (!x.isZero(0.0)) states.push_back(x);
  const VerificationOptions options;
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(verify_state(states[k], options));
    k = (k + 1) % states.size();
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_VerifyState)->Unit(benchmark::kMillisecond)->MinTime(5.0);

// `mintime verify --problem double-integrator` as the command line runs it.
void BM_VerifyProblemDoubleIntegrator(benchmark::State& state) {
  DoubleIntegratorProblemOptions po;
  po.start = {-5.0 * M_PI / 6.0, 0.0};
  po.final_time_guess = time_to_go(po.start, po.bounds);
  const Problem problem = double_integrator_problem(po);
  const LawUnderTest law = joint_law_under_test("switching-curve", make_switching_curve_law({}));
  ProblemVerificationOptions o;
  o.sample_lower = Eigen::Vector2d(-4.0, -3.0);
  o.sample_upper = Eigen::Vector2d(4.0, 3.0);
  for (auto _ : state) benchmark::DoNotOptimize(verify_problem(problem, law, o));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_VerifyProblemDoubleIntegrator)->Unit(benchmark::kMillisecond);

// `mintime verify --problem arm-torque`: the law fitted to the torque limits, then verified.
void BM_VerifyProblemArmTorque(benchmark::State& state) {
  ArmCase arm;
  const Eigen::Vector2d limit(30.0, 30.0);
  arm.final_time_guess = 2.0 * std::sqrt((arm.start - arm.target).cwiseAbs().maxCoeff());
  ProblemVerificationOptions o;
  o.sample_lower.resize(4);
  o.sample_upper.resize(4);
  o.sample_lower << arm.target.array() - 0.5, -0.5, -0.5;
  o.sample_upper << arm.target.array() + 0.5, 0.5, 0.5;
  for (auto _ : state) {
    const TorqueFeasibleLaw fitted = torque_feasible_law(
        arm, limit, [](const ControlBounds& b) { return joint_law_under_test("switching-curve", make_switching_curve_law(b)); },
        o.closed_loop.sample_period);
    benchmark::DoNotOptimize(verify_problem(arm_torque_problem(arm, limit), fitted.law, o));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_VerifyProblemArmTorque)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
