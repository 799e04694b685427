// What verification costs: the paper-case checks of one initial state (what `verify --sweep`
// repeats per state, so its inverse is the sweep's states per second per core), a whole
// general verification (`verify --problem`) of each built-in problem, and its coverage sample
// on one and on two worker processes.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "benchmark_getrusage.hpp"  // this executable's getrusage: glibc's or the command line's
#include "mintime/double_integrator.hpp"
#include "mintime/double_integrator_problem.hpp"
#include "mintime/harmonic_oscillator_problem.hpp"
#include "mintime/ipopt_solver.hpp"
#include "mintime/joint_laws.hpp"
#include "mintime/law_library.hpp"
#include "mintime/problem_verification.hpp"
#include "mintime/sweep.hpp"
#include "mintime/switch_aligned_mesh.hpp"
#include "mintime/torque_feasible_law.hpp"
#include "mintime/verification.hpp"
#include "mintime/verify_request.hpp"
#include "mintime/warm_start.hpp"
#include "process_pool.hpp"

namespace {

using namespace mintime;

// The default sweep's 21 × 21 states but the target, in index order: one per iteration; with
// Ipopt's timers answered as in the libraries (glibc's getrusage) or as in `mintime verify --sweep`.
void verify_states(benchmark::State& state, bool as_command_line) {
  std::vector<Eigen::Vector2d> states;
  for (const Eigen::Vector2d& x : sweep_states(SweepGrid{}))
    if (!x.isZero(0.0)) states.push_back(x);
  const VerificationOptions options;
  std::size_t k = 0;
  const benchmark_getrusage::AsCommandLine scope(as_command_line);
  for (auto _ : state) {
    benchmark::DoNotOptimize(verify_state(states[k], options));
    k = (k + 1) % states.size();
  }
  state.SetItemsProcessed(state.iterations());
}
void BM_VerifyState(benchmark::State& state) { verify_states(state, false); }
BENCHMARK(BM_VerifyState)->Unit(benchmark::kMillisecond)->MinTime(5.0);
void BM_VerifyStateAsCommandLine(benchmark::State& state) { verify_states(state, true); }
BENCHMARK(BM_VerifyStateAsCommandLine)->Unit(benchmark::kMillisecond)->MinTime(5.0);

// Where a sweep state's first collocation mesh could start (BM_SweepStart).
enum class SweepStart { OwnArcs, NeighbourPrimalDual, NeighbourWithFallback, NeighbourPrimal, NeighbourTimeOnly };

// One state of the default sweep grid with a left neighbour (one x1 step lower, the same x2),
// both with one switch strictly inside (0, T): its first trapezoidal mesh (a node on its own
// switch, as verify_state aligns it), the neighbour's optimum on the neighbour's own mesh, and
// the state's optimum from its own start, the reference for tf.
struct SweepStartCase {
  std::unique_ptr<Transcription> mesh;
  PrimalDualPoint own;
  SolveResult neighbour;
  TrajectoryGuess neighbour_trajectory;  ///< the same optimum as a primal start, made once
  double own_final_time = 0.0;
  bool same_sequence = false;  ///< the neighbour's arcs have the same controls in the same order
};

// The exact arcs from x0 sampled 100 times per arc, and Pontryagin's costates of them
// (λ1 = c, λ2 = c (t_s − t), c = −1/x2(t_s)): the start verify_state builds from the independent
// method's arcs, here from the closed form, which NLopt's shooting matches to rounding.
PrimalDualPoint own_arcs_start(const Transcription& mesh, const Eigen::Vector2d& x0, const ControlBounds& b) {
  const BangBangPlan<double> plan = bang_bang_plan(x0, b);
  const int per_arc = 100, samples = 2 * per_arc + 1;
  TrajectoryGuess g{plan.total(), Eigen::VectorXd(samples), Eigen::MatrixXd(samples, 2), Eigen::MatrixXd(samples, 1)};
  const double durations[] = {plan.first_duration, plan.total() - plan.first_duration};
  const double controls[] = {plan.first_control, plan.second_control};
  for (int arc = 0, k = 0; arc < 2; ++arc)
    for (int q = 0; q < per_arc; ++q, ++k) {
      g.times(k) = (arc == 0 ? 0.0 : plan.first_duration) + durations[arc] * q / per_arc;
      g.controls(k, 0) = controls[arc];  // each arc's own control from its first sample on
    }
  g.times(samples - 1) = plan.total();
  g.controls(samples - 1, 0) = plan.second_control;
  const double c = -1.0 / (x0(1) + plan.first_duration * plan.first_control);
  Eigen::MatrixXd costates(samples, 2);
  for (int k = 0; k < samples; ++k) {
    g.states.row(k) = optimal_state_at(x0, g.times(k), b).transpose();
    costates.row(k) << c, c * (plan.first_duration - g.times(k));
  }
  return warm_start_point(mesh, g, g.times, costates);
}

const std::vector<SweepStartCase>& sweep_start_cases() {
  static const std::vector<SweepStartCase> cases = [] {
    const VerificationOptions o;
    const SweepGrid grid;
    const std::vector<Eigen::Vector2d> states = sweep_states(grid);
    const int n = o.trapezoidal_meshes.front();
    auto one_switch = [&](const Eigen::Vector2d& x) {
      const BangBangPlan<double> plan = bang_bang_plan(x, o.bounds);
      const double f = plan.first_duration / plan.total();
      return plan.total() > 0.0 && f > 1e-9 && f < 1.0 - 1e-9 &&
             std::abs(x(1) + plan.first_duration * plan.first_control) > 1e-9;
    };
    auto mesh_for = [&](const Eigen::Vector2d& x) {
      const BangBangPlan<double> plan = bang_bang_plan(x, o.bounds);
      DoubleIntegratorProblemOptions po;
      po.start = x;
      po.bounds = o.bounds;
      po.final_time_guess = plan.total();
      const std::vector<double> fractions = switch_aligned_fractions(plan.first_duration / plan.total(), n);
      return std::make_unique<Transcription>(
          double_integrator_problem(po),
          MeshOptions{CollocationMethod::Trapezoidal, static_cast<int>(fractions.size()), fractions});
    };
    std::vector<SweepStartCase> out;
    for (int j = 0; j < grid.x2_points; ++j)
      for (int i = 1; i < grid.x1_points; ++i) {
        const Eigen::Vector2d& x = states[static_cast<std::size_t>(j * grid.x1_points + i)];
        const Eigen::Vector2d& left = states[static_cast<std::size_t>(j * grid.x1_points + i - 1)];
        if (!one_switch(x) || !one_switch(left)) continue;
        const std::unique_ptr<Transcription> left_mesh = mesh_for(left);
        SweepStartCase c{
            mesh_for(x), {}, solve_with_ipopt(*left_mesh, {}, own_arcs_start(*left_mesh, left, o.bounds)), {}};
        const SolveResult& n = c.neighbour;
        c.neighbour_trajectory = {n.final_time, n.times, n.states, n.controls, n.parameters};
        c.own = own_arcs_start(*c.mesh, x, o.bounds);
        const SolveResult own = solve_with_ipopt(*c.mesh, {}, c.own);
        if (!own.converged() || !c.neighbour.converged()) continue;
        c.own_final_time = own.final_time;
        c.same_sequence = bang_bang_plan(x, o.bounds).first_control == bang_bang_plan(left, o.bounds).first_control;
        out.push_back(std::move(c));
      }
    return out;
  }();
  return cases;
}

// One sweep state's first mesh (trapezoidal N = 50, a node on the switch) solved from each start
// a sweep could give it (docs/verification.md, "Sweep throughput"): 0 its own arcs with
// Pontryagin's costates (what verify_state does), 1 its grid neighbour's optimum with
// multipliers (warm_start_point of that solution), 2 the same, then without multipliers where
// that does not converge (the fallback verify_state uses), 3 the neighbour's optimum without
// multipliers, 4 the default guess at the neighbour's tf. One iteration solves every state once,
// so each start is measured on the same states. Counters: Ipopt iterations per state (a fallback's
// included), the share of states that converged (overall and among those whose neighbour's arcs
// have the same control sequence), the largest |tf − tf from the state's own start|.
void BM_SweepStart(benchmark::State& state) {
  const auto start = static_cast<SweepStart>(state.range(0));
  const std::vector<SweepStartCase>& cases = sweep_start_cases();
  double iterations = 0.0, converged = 0.0, solves = 0.0, worst = 0.0, same = 0.0, same_converged = 0.0;
  for (auto _ : state) {
    for (const SweepStartCase& c : cases) {
      const Transcription& t = *c.mesh;
      const SolveResult& n = c.neighbour;
      SolveResult r;
      int spent = 0;
      switch (start) {
        case SweepStart::OwnArcs:
          r = solve_with_ipopt(t, {}, c.own);
          break;
        case SweepStart::NeighbourPrimalDual:
          r = solve_with_ipopt(t, {}, warm_start_point(t, n));
          break;
        case SweepStart::NeighbourWithFallback:
          r = solve_with_ipopt(t, {}, warm_start_point(t, n));
          if (!r.converged()) {
            spent = r.iterations;
            r = solve_with_ipopt(t, {}, c.neighbour_trajectory);
          }
          break;
        case SweepStart::NeighbourPrimal:
          r = solve_with_ipopt(t, {}, c.neighbour_trajectory);
          break;
        case SweepStart::NeighbourTimeOnly:
          r = solve_with_ipopt(t, {}, t.default_guess(n.final_time));
          break;
      }
      iterations += spent + r.iterations;
      solves += 1.0;
      same += c.same_sequence ? 1.0 : 0.0;
      if (r.converged()) {
        converged += 1.0;
        same_converged += c.same_sequence ? 1.0 : 0.0;
        worst = std::max(worst, std::abs(r.final_time - c.own_final_time));
      }
    }
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * cases.size()));
  state.counters["iterations"] = iterations / solves;
  state.counters["converged"] = converged / solves;
  state.counters["same_sequence"] = same / solves;  // of the states, those whose neighbour switches the same way
  state.counters["converged_same_sequence"] = same_converged / std::max(1.0, same);
  state.counters["worst_tf_difference"] = worst;
  state.counters["states"] = static_cast<double>(cases.size());
}
BENCHMARK(BM_SweepStart)->ArgName("start")->DenseRange(0, 4)->Unit(benchmark::kMillisecond);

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
  o.workers = 1;  // one core, so that the CPU time measured is all of it (BM_Coverage… for more)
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
  o.workers = 1;  // as above
  for (auto _ : state) {
    const TorqueFeasibleLaw fitted = torque_feasible_law(
        arm, limit, [](const ControlBounds& b) { return joint_law_under_test("switching-curve", make_switching_curve_law(b)); },
        o.closed_loop.sample_period);
    benchmark::DoNotOptimize(verify_problem(arm_torque_problem(arm, limit), fitted.law, o));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_VerifyProblemArmTorque)->Unit(benchmark::kMillisecond);

// A whole verification at default options, whose 64 coverage states dominate it, on a 2-state
// problem, in state.range(0) worker processes, Ipopt's timers answered as the command line does:
// the oscillator from (−1, √5) under its semicircle law, and the double integrator with
// −2 ≤ u ≤ 1 from (2, 0) under its switching curve (docs/examples/03 and 09).
void coverage_sample(benchmark::State& state, const Problem& problem, const LawUnderTest& law) {
  ProblemVerificationOptions o;
  o.workers = static_cast<unsigned>(state.range(0));
  const benchmark_getrusage::AsCommandLine scope(true);
  for (auto _ : state) benchmark::DoNotOptimize(verify_problem(problem, law, o));
  state.SetItemsProcessed(state.iterations() * o.coverage_samples);
  state.counters["coverage_states"] = o.coverage_samples;
}
void BM_CoverageOscillator(benchmark::State& state) {
  coverage_sample(state, harmonic_oscillator_problem(Eigen::Vector2d(-1.0, std::sqrt(5.0))),
                  joint_law_under_test("semicircle", make_semicircle_law(1.0)));
}
BENCHMARK(BM_CoverageOscillator)->ArgName("workers")->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
void BM_CoverageAsymmetricDoubleIntegrator(benchmark::State& state) {
  DoubleIntegratorProblemOptions po;
  po.start = {2.0, 0.0};
  po.bounds = {-2.0, 1.0};
  po.final_time_guess = time_to_go(po.start, po.bounds);
  coverage_sample(state, double_integrator_problem(po),
                  joint_law_under_test("switching-curve", make_switching_curve_law(po.bounds)));
}
BENCHMARK(BM_CoverageAsymmetricDoubleIntegrator)
    ->ArgName("workers")
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// What isolating a law library costs (docs/verification.md, "A law of your own"): one closed-loop
// run of law (22) on the double integrator from the paper's first start, Ts = 1 ms (3236 law
// calls), by the built-in law (0), by the same law compiled in C and loaded in this process (1:
// each call through the library's guards), and by that library in a host process of its own, as
// `verify --law-library` runs it (2: a fork, the library loaded there, the result sent back).
void BM_LawLibraryClosedLoop(benchmark::State& state) {
  DoubleIntegratorProblemOptions po;
  po.start = {-5.0 * M_PI / 6.0, 0.0};
  const Problem problem = double_integrator_problem(po);
  ClosedLoopOptions loop;
  loop.horizon = 3.0 * time_to_go(po.start, po.bounds) + 1.0;
  loop.arrival_band = Eigen::Vector2d::Constant(2e-3);
  const int variant = static_cast<int>(state.range(0));
  LawLibraryOptions library;
  library.in_process = variant == 1;
  library.call_seconds = 1e-3;
  library.hang_seconds = variant == 2 ? 1.0 : 0.0;
  const LawUnderTest law = variant == 0 ? joint_law_under_test("switching-curve", make_switching_curve_law({}))
                                        : LawLibrary::open(MINTIME_BENCH_LAW, "law_library", library)->law(2, 1);
  const auto run = [&] {
    const std::unique_ptr<ControlLaw> instance = instantiate(law, 2, 1);
    return run_closed_loop(problem, *instance, po.start, loop);
  };
  JobBudget host;
  host.own_process = true;
  long samples = 0;
  for (auto _ : state) {
    if (variant < 2) {
      samples = run().samples;
    } else {
      const auto job = [&](std::size_t) { return std::to_string(run().samples); };
      samples = std::stol(run_in_processes(1, 1, job, {}, host).at(0));
    }
  }
  state.counters["law_calls"] = static_cast<double>(samples);
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_LawLibraryClosedLoop)->ArgName("variant")->DenseRange(0, 2)->UseRealTime()->Unit(benchmark::kMillisecond);

// A whole `verify --problem double-integrator --coverage-samples 0 --law-library` of that law,
// in process (0, --law-in-process) and in its host process (1, the default), through the request.
void BM_VerifyLawLibrary(benchmark::State& state) {
  VerifyRequest request;
  set_verify_option(request, "problem", std::string("double-integrator"));
  set_verify_option(request, "law_library", std::string(MINTIME_BENCH_LAW));
  set_verify_option(request, "coverage_samples", 0LL);
  if (state.range(0) == 0) set_verify_option(request, "law_in_process", true);
  for (auto _ : state) benchmark::DoNotOptimize(run_verify(request));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_VerifyLawLibrary)->ArgName("hosted")->DenseRange(0, 1)->UseRealTime()->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
