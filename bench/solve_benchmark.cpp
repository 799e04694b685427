// Solve time and Ipopt iterations of the collocation problems, N ∈ {50, 100, 200, 400, 800},
// both transcriptions. Each iteration of the benchmark loop is one full solve from the default
// guess; a solve that does not converge stops the benchmark with an error instead of a time.
// Also the same solves through MUMPS at N = 200 and 800 (Mumps/…), the cost of one collocation
// point's derivatives (Point/…), which every solve evaluates at each point and iteration, the same
// solves with Ipopt's timers answered as the `mintime` executable answers them (CommandLine/…), and a
// formulation experiment (Variant/…, below). Refine/… times the switching-time refinement of a
// converged collocation solve (solved once, outside the loop), beside the solve it refines.
// Guess/… solves a problem whose zero guess degenerates from three guesses (clock_gain below).

#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "benchmark_getrusage.hpp"  // this executable's getrusage: counted, glibc's or the command line's
#include "cached_getrusage.hpp"      // verify/app: the command line's getrusage
#include "mintime/arm_dynamics.hpp"
#include "mintime/arm_problems.hpp"
#include "mintime/autodiff_point_functions.hpp"
#include "mintime/double_integrator_problem.hpp"
#include "mintime/ipopt_solver.hpp"
#include "mintime/second_order_dual.hpp"
#include "mintime/switching_time_refinement.hpp"
#include "problem_factory.hpp"  // tests/solvers: the problems the tests state the optima of

namespace {

using namespace mintime;

// A formulation experiment, not a shipped problem: the acceleration-bounded arm with θ̈ as two
// more controls (|θ̈ᵢ| ≤ 1 as bounds) and the inverse dynamics M(θ)θ̈ + C + G − τ = 0 as path
// equalities, instead of θ̈ = M⁻¹(τ − C − G) bounded as a path constraint (the form the CasADi anchors were measured with).
struct ArmInverseDynamicsModel {
  static constexpr int state_count = 4;
  static constexpr int control_count = 4;  // τ1, τ2, θ̈1, θ̈2
  static constexpr int path_count = 2;
  ArmParameters arm;
  CoriolisModel coriolis = CoriolisModel::EulerLagrange;
  /// (θ̇, θ̈).
  template <class S>
  Eigen::Matrix<S, 4, 1> dynamics(const Eigen::Matrix<S, 4, 1>& x, const Eigen::Matrix<S, 4, 1>& u) const {
    Eigen::Matrix<S, 4, 1> dx;
    dx << x(2), x(3), u(2), u(3);
    return dx;
  }
  /// M(θ)θ̈ + C(θ, θ̇) + G(θ) − τ.
  template <class S>
  Eigen::Matrix<S, 2, 1> path(const Eigen::Matrix<S, 4, 1>& x, const Eigen::Matrix<S, 4, 1>& u) const {
    return inverse_dynamics<S>(arm, x.template head<2>(), x.template tail<2>(), u.template tail<2>(), coriolis) -
           u.template head<2>();
  }
};

Problem arm_inverse_dynamics_problem() {
  const ArmCase c;
  const Problem shipped = arm_acceleration_problem(c);
  ProblemBounds b = shipped.bounds;
  b.controls = {Bound{}, Bound{}, Bound{-1.0, 1.0}, Bound{-1.0, 1.0}};
  b.path = {Bound{0.0, 0.0}, Bound{0.0, 0.0}};
  Problem p = make_problem("arm-acceleration-inverse-dynamics", ArmInverseDynamicsModel{c.arm, c.coriolis}, b,
                           shipped.initial_guess);
  p.guess = [guess = shipped.guess](double tf) {  // the shipped guess, with θ̈ = 0
    TrajectoryGuess g = guess(tf);
    Eigen::MatrixXd u = Eigen::MatrixXd::Zero(g.controls.rows(), 4);
    u.leftCols(2) = g.controls;
    g.controls = u;
    return g;
  };
  return p;
}

Problem make(const std::string& name) {
  if (name == "double-integrator") {
    DoubleIntegratorProblemOptions o;
    o.start = {3.14159265358979323846, 0.0};
    return double_integrator_problem(o);
  }
  if (name == "arm-acceleration") return arm_acceleration_problem(ArmCase{});
  if (name == "arm-acceleration-inverse-dynamics") return arm_inverse_dynamics_problem();
  return arm_torque_problem(ArmCase{}, Eigen::Vector2d(30.0, 30.0));
}

// Full solves of `t` from `start` (empty: the default guess) as long as the benchmark runs; the
// last one's result, or an error instead of a time when one does not converge.
SolveResult timed_solves(benchmark::State& state, const Transcription& t, const IpoptOptions& options,
                         const std::vector<double>& start) {
  SolveResult r;
  for (auto _ : state) {
    r = solve_with_ipopt(t, options, start);
    if (!r.converged()) {
      state.SkipWithError(("not converged: " + r.solver_status).c_str());
      break;
    }
    // The const overload: Debian's benchmark 1.7.1 writes through the non-const one's "+m,r"
    // constraint, which GCC 12 turned into garbage for this double.
    const double final_time = r.final_time;
    benchmark::DoNotOptimize(final_time);
  }
  return r;
}

// Where Ipopt's timer calls go: glibc's system call, as in the libraries and the Python module,
// or the cached answer of the `mintime` executable (verify/app/cached_getrusage.hpp).
enum class Timers { SystemCall, CommandLine };

void solve(benchmark::State& state, const std::string& problem, CollocationMethod method,
           LinearSolver linear_solver = LinearSolver::Multifrontal, Timers timers = Timers::SystemCall) {
  const Transcription t(make(problem), MeshOptions{method, static_cast<int>(state.range(0)), {}});
  IpoptOptions options;
  options.linear.solver = linear_solver;
  const long calls_before = benchmark_getrusage::calls.load(), system_calls_before = cached_getrusage_system_calls();
  SolveResult r;
  {
    const benchmark_getrusage::AsCommandLine scope(timers == Timers::CommandLine);
    r = timed_solves(state, t, options, {});
  }
  // Per solve, over the timed ones: the same count at every solve of one transcription.
  const auto per_solve = [&](long count) {
    return static_cast<double>(count) / static_cast<double>(state.iterations());
  };
  state.counters["getrusage_calls"] = per_solve(benchmark_getrusage::calls.load() - calls_before);
  // Of them, the system calls the cached answer made (at most one per millisecond; + 1e-300: an
  // all-zero counter's CV is written as NaN).
  if (timers == Timers::CommandLine)
    state.counters["getrusage_system_calls"] =
        per_solve(cached_getrusage_system_calls() - system_calls_before) + 1e-300;
  state.counters["ipopt_iterations"] = r.iterations;
  // The last solve's: its analyses are copies of an earlier solve's when the pattern repeats.
  state.counters["analyses"] = r.analyses;
  state.counters["reused_analyses"] = r.reused_analyses;
  state.counters["factorizations"] = r.factorizations;
  state.counters["final_time"] = r.final_time;
  // 1 multifrontal, 2 MUMPS, 3 multifrontal redone with MUMPS (never 0: Google Benchmark writes
  // the coefficient of variation of an all-zero counter as NaN, which is not JSON).
  state.counters["linear_solver"] = linear_solver == LinearSolver::Mumps ? 2.0 : r.linear_solver_fallback ? 3.0 : 1.0;
}

// The refinement of the default-guess solve of `problem` on N intervals; the solve itself is the
// Solve/… row of the same N.
void refine(benchmark::State& state, const std::string& problem, CollocationMethod method) {
  const Problem p = make(problem);
  const SolveResult collocation = solve_with_ipopt(Transcription(p, MeshOptions{method, static_cast<int>(state.range(0)), {}}));
  if (!collocation.converged()) {
    state.SkipWithError(("collocation not converged: " + collocation.solver_status).c_str());
    return;
  }
  RefinementResult r;
  for (auto _ : state) {
    r = refine_switching_times(p, collocation);
    if (!r.certified()) {
      state.SkipWithError(("not refined and certified: " + r.reason).c_str());
      break;
    }
    const double final_time = r.final_time;
    benchmark::DoNotOptimize(final_time);
  }
  state.counters["ipopt_iterations"] = r.iterations;
  state.counters["final_time"] = r.final_time;
  // |tf change| + 1e-300 keeps the counter non-zero (an all-zero counter's CV is written as NaN).
  state.counters["final_time_change"] = std::abs(r.final_time - collocation.final_time) + 1e-300;
  state.counters["final_time_error"] = r.final_time_error + 1e-300;
}

// One collocation point's derivatives, as the transcription asks for them at every point: the
// model's Jacobian (Eigen AutoDiff) and the weighted Hessian (second-order adjoints, taped_dual.hpp).
void point_derivatives(benchmark::State& state, const std::string& problem, bool hessian) {
  const Problem p = make(problem);
  const PointFunctions& f = *p.functions;
  const int nz = f.state_count() + f.control_count();
  std::vector<double> z(static_cast<std::size_t>(nz), 0.3), wf(static_cast<std::size_t>(f.state_count()), 0.5),
      wc(static_cast<std::size_t>(f.path_count()) + 1, 0.25), fv(z.size()), jf(z.size() * z.size()),
      c(wc.size()), jc(wc.size() * z.size()), gcost(z.size()), h(z.size() * (z.size() + 1) / 2);
  double cost = 0.0;
  for (int i = 0; i < nz; ++i) z[static_cast<std::size_t>(i)] += 0.1 * i;
  for (auto _ : state) {
    z[0] += 1e-12;  // a new point each call
    if (hessian)
      f.weighted_hessian(z.data(), wf.data(), wc.data(), 0.0, h.data(), jf.data(), gcost.data());
    else
      f.first_derivatives(z.data(), fv.data(), jf.data(), c.data(), jc.data(), &cost, gcost.data());
    benchmark::DoNotOptimize(h.data());
    benchmark::DoNotOptimize(jf.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations());
}

// The largest difference of a point's weighted Hessian h and Jacobian jf (computed another way)
// from the shipped AutoDiffPointFunctions' at the same z and weights wf (dynamics only).
double largest_difference_from_shipped(const Problem& p, const std::vector<double>& z, const std::vector<double>& wf,
                                       const std::vector<double>& h, const std::vector<double>& jf) {
  std::vector<double> h_ad(h.size()), jf_ad(jf.size()), g(z.size());
  p.functions->weighted_hessian(z.data(), wf.data(), nullptr, 0.0, h_ad.data(), jf_ad.data(), g.data());
  double difference = 0.0;
  for (std::size_t k = 0; k < h.size(); ++k) difference = std::max(difference, std::abs(h[k] - h_ad[k]));
  for (std::size_t k = 0; k < jf.size(); ++k) difference = std::max(difference, std::abs(jf[k] - jf_ad[k]));
  return difference;
}

// An experiment toward a cheaper per-point Hessian (docs/solvers.md, "Performance"): the weighted
// Hessian Σ w_i ∇²f_i of a model affine in u, f = a(x) + B(x)u, from one SecondOrderDual pass over
// x alone (u constant) for the x × x block, one first-order AutoDiff pass over x per control at
// u + e_j for the u_j × x row, ∇_x wᵀf(x, u + e_j) − ∇_x wᵀf(x, u), and 0 for u × u; jf's control
// columns are f(x, u + e_j) − f(x, u). Exact for affine f up to the rounding of that difference.
template <class M>
void control_affine_hessian(const M& model, const double* z, const double* wf, double* hessian, double* jf) {
  constexpr int n = M::state_count, m = M::control_count, nz = n + m;
  using Dual = SecondOrderDual<n>;
  Eigen::Matrix<Dual, n, 1> x;
  for (int i = 0; i < n; ++i) x(i) = Dual::variable(z[i], i);
  Eigen::Matrix<Dual, m, 1> u;
  for (int j = 0; j < m; ++j) u(j) = Dual(z[n + j]);
  const Eigen::Matrix<Dual, n, 1> f = model.template dynamics<Dual>(x, u);
  Dual sum = f(0) * wf[0];
  for (int i = 1; i < n; ++i) sum += f(i) * wf[i];
  for (int k = 0; k < Dual::packed_size; ++k) hessian[k] = sum.packed_hessian()(k);  // rows r < n coincide
  for (int i = 0; i < n; ++i)
    for (int c = 0; c < n; ++c) jf[i * nz + c] = f(i).gradient()(c);
  using AD = Eigen::AutoDiffScalar<Eigen::Matrix<double, n, 1>>;
  Eigen::Matrix<AD, n, 1> xa;
  for (int i = 0; i < n; ++i) xa(i) = AD(z[i], n, i);
  for (int j = 0; j < m; ++j) {
    Eigen::Matrix<AD, m, 1> ua;
    for (int l = 0; l < m; ++l) ua(l) = AD(z[n + l] + (l == j ? 1.0 : 0.0));
    const Eigen::Matrix<AD, n, 1> fa = model.template dynamics<AD>(xa, ua);
    const int r = n + j;
    for (int i = 0; i < n; ++i) jf[i * nz + r] = fa(i).value() - f(i).value();
    for (int c = 0; c < n; ++c) {
      double cross = 0.0;
      for (int i = 0; i < n; ++i) cross += wf[i] * (detail::derivative(fa(i), c) - f(i).gradient()(c));
      hessian[r * (r + 1) / 2 + c] = cross;
    }
    for (int c = n; c <= r; ++c) hessian[r * (r + 1) / 2 + c] = 0.0;
  }
}

// The torque-limited arm's point Hessian by control_affine_hessian; its largest difference from
// AutoDiffPointFunctions' (second-order adjoints over all of z) at the benchmark's point is a counter.
void control_affine_point_hessian(benchmark::State& state) {
  const ArmModel model{ArmCase{}.arm, ArmCase{}.coriolis};
  const Problem p = make("arm-torque");
  constexpr int nz = 6;
  std::vector<double> z(nz, 0.3), wf(4, 0.5), h(nz * (nz + 1) / 2), jf(4 * nz);
  for (int i = 0; i < nz; ++i) z[static_cast<std::size_t>(i)] += 0.1 * i;
  control_affine_hessian(model, z.data(), wf.data(), h.data(), jf.data());
  const double difference = largest_difference_from_shipped(p, z, wf, h, jf);
  for (auto _ : state) {
    z[0] += 1e-12;  // a new point each call
    control_affine_hessian(model, z.data(), wf.data(), h.data(), jf.data());
    benchmark::DoNotOptimize(h.data());
    benchmark::DoNotOptimize(jf.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["max_difference"] = difference + 1e-300;
}

// The torque-limited arm's point Hessian by one SecondOrderDual pass over all of z, the method
// AutoDiffPointFunctions used before second-order adjoints (taped_dual.hpp): measured beside the
// shipped pass; its largest difference from it at the benchmark's point is a counter.
void second_order_dual_point_hessian(benchmark::State& state) {
  constexpr int nz = 6;
  using Dual = SecondOrderDual<nz>;
  const ArmModel model{ArmCase{}.arm, ArmCase{}.coriolis};
  const Problem p = make("arm-torque");
  std::vector<double> z(nz, 0.3), wf(4, 0.5), h(nz * (nz + 1) / 2), jf(4 * nz);
  for (int i = 0; i < nz; ++i) z[static_cast<std::size_t>(i)] += 0.1 * i;
  const auto evaluate = [&] {
    Eigen::Matrix<Dual, 4, 1> x;
    for (int i = 0; i < 4; ++i) x(i) = Dual::variable(z[static_cast<std::size_t>(i)], i);
    Eigen::Matrix<Dual, 2, 1> u;
    for (int j = 0; j < 2; ++j) u(j) = Dual::variable(z[static_cast<std::size_t>(4 + j)], 4 + j);
    const Eigen::Matrix<Dual, 4, 1> f = model.dynamics<Dual>(x, u);
    Dual sum = f(0) * wf[0];
    for (int i = 1; i < 4; ++i) sum += f(i) * wf[static_cast<std::size_t>(i)];
    for (int k = 0; k < Dual::packed_size; ++k) h[static_cast<std::size_t>(k)] = sum.packed_hessian()(k);
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < nz; ++j) jf[static_cast<std::size_t>(i * nz + j)] = f(i).gradient()(j);
  };
  evaluate();
  const double difference = largest_difference_from_shipped(p, z, wf, h, jf);
  for (auto _ : state) {
    z[0] += 1e-12;  // a new point each call
    evaluate();
    benchmark::DoNotOptimize(h.data());
    benchmark::DoNotOptimize(jf.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["max_difference"] = difference + 1e-300;
}

// The tests' clock-gain problem (problem_factory.hpp: a zero clock makes ∂f/∂u vanish at every
// point), solved from the default guess (the clock rolled out along the dynamics), from a plain
// user guess (x linear, the clock t, u = 0), and from the zero clock the default guess used to give.
enum class ClockGuess { Default, User, ZeroClock };

void clock_gain(benchmark::State& state, CollocationMethod method, ClockGuess kind) {
  const Transcription t(testing::clock_gain_problem(), MeshOptions{method, static_cast<int>(state.range(0)), {}});
  TrajectoryGuess g{1.5, Eigen::Vector2d(0.0, 1.5), Eigen::MatrixXd::Zero(2, 3), Eigen::MatrixXd::Zero(2, 1)};
  g.states(1, 0) = 1.0;                                // x from 0 to 1
  if (kind == ClockGuess::User) g.states(1, 2) = 1.5;  // the clock is t
  const std::vector<double> start = kind == ClockGuess::Default ? t.default_guess() : t.guess_from(g);
  const SolveResult r = timed_solves(state, t, IpoptOptions{}, start);
  state.counters["ipopt_iterations"] = r.iterations;
  state.counters["regularized_iterations"] = r.regularized_iterations;
  state.counters["final_time"] = r.final_time;
  state.counters["linear_solver"] = r.linear_solver_fallback ? 3.0 : 1.0;  // as solve()'s
}

// One getrusage(RUSAGE_SELF), the call Ipopt 3.11's CpuTime() and SysTime() make at every start
// and end of its always-on timers (docs/solvers.md, "Ipopt's timers, and the command line's getrusage"), through this executable's
// getrusage (benchmark_getrusage.hpp) as Ipopt's calls go: glibc's system call or the command line's.
void getrusage_call(benchmark::State& state, Timers timers) {
  rusage usage{};
  const benchmark_getrusage::AsCommandLine scope(timers == Timers::CommandLine);
  for (auto _ : state) {
    getrusage(RUSAGE_SELF, &usage);
    benchmark::DoNotOptimize(usage.ru_utime.tv_usec);
  }
  state.SetItemsProcessed(state.iterations());
}

// Overhead/…, Guess/…, Refine/… and Variant/…: the rows beside the solves.
void register_overheads_guesses_refinements() {
  benchmark::RegisterBenchmark("Overhead/getrusage",
                               [](benchmark::State& s) { getrusage_call(s, Timers::SystemCall); });
  benchmark::RegisterBenchmark("Overhead/getrusage-command-line",
                               [](benchmark::State& s) { getrusage_call(s, Timers::CommandLine); });
  for (const CollocationMethod method : {CollocationMethod::Trapezoidal, CollocationMethod::HermiteSimpson})
    for (const auto& [kind, label] : {std::pair{ClockGuess::Default, "default"}, std::pair{ClockGuess::User, "user"},
                                      std::pair{ClockGuess::ZeroClock, "zero-clock"}}) {
      const std::string name = "Guess/clock-gain/" + std::string(to_string(method)) + "/" + label;
      benchmark::RegisterBenchmark(name.c_str(),
                                   [method, kind = kind](benchmark::State& s) { clock_gain(s, method, kind); })
          ->ArgName("N")
          ->Arg(400)
          ->Unit(benchmark::kMillisecond)
          ->UseRealTime();
    }
  for (const char* problem : {"double-integrator", "arm-torque"})
    for (const CollocationMethod method : {CollocationMethod::Trapezoidal, CollocationMethod::HermiteSimpson}) {
      const std::string name = std::string("Refine/") + problem + "/" + std::string(to_string(method));
      benchmark::RegisterBenchmark(name.c_str(), [problem, method](benchmark::State& s) { refine(s, problem, method); })
          ->ArgName("N")
          ->Arg(50)->Arg(200)->Arg(800)
          ->Unit(benchmark::kMillisecond)
          ->UseRealTime();
    }
  for (const CollocationMethod method : {CollocationMethod::Trapezoidal, CollocationMethod::HermiteSimpson}) {
    const std::string name = "Variant/arm-acceleration-inverse-dynamics/" + std::string(to_string(method));
    benchmark::RegisterBenchmark(name.c_str(), [method](benchmark::State& s) {
      solve(s, "arm-acceleration-inverse-dynamics", method);
    })
        ->ArgName("N")
        ->Arg(200)
        ->Arg(800)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
  }
}

// Point/…: one collocation point's derivatives by each method.
void register_points() {
  benchmark::RegisterBenchmark("Point/arm-torque/weighted-hessian-control-affine", control_affine_point_hessian);
  benchmark::RegisterBenchmark("Point/arm-torque/weighted-hessian-second-order-dual", second_order_dual_point_hessian);
  for (const char* problem : {"double-integrator", "arm-acceleration", "arm-torque"})
    for (const bool hessian : {false, true}) {
      const std::string name =
          std::string("Point/") + problem + (hessian ? "/weighted-hessian" : "/first-derivatives");
      benchmark::RegisterBenchmark(name.c_str(), [problem, hessian](benchmark::State& s) {
        point_derivatives(s, problem, hessian);
      });
    }
}

// Solve/…, and beside each the same solves as the command line makes them and through MUMPS.
void register_solves() {
  for (const char* problem : {"double-integrator", "arm-acceleration", "arm-torque"})
    for (const CollocationMethod method : {CollocationMethod::Trapezoidal, CollocationMethod::HermiteSimpson}) {
      const std::string name = std::string("Solve/") + problem + "/" + std::string(to_string(method));
      benchmark::RegisterBenchmark(name.c_str(), [problem, method](benchmark::State& s) { solve(s, problem, method); })
          ->ArgName("N")
          ->Arg(50)->Arg(100)->Arg(200)->Arg(400)->Arg(800)
          ->Unit(benchmark::kMillisecond)
          ->UseRealTime();
      // The same solves with Ipopt's timers answered as in the `mintime` executable, in the same run.
      const std::string command_line = std::string("CommandLine/") + problem + "/" + std::string(to_string(method));
      benchmark::RegisterBenchmark(command_line.c_str(),
                                   [problem, method](benchmark::State& s) {
                                     solve(s, problem, method, LinearSolver::Multifrontal, Timers::CommandLine);
                                   })
          ->ArgName("N")
          ->Arg(200)
          ->Arg(800)
          ->Unit(benchmark::kMillisecond)
          ->UseRealTime();
      // The same solves through MUMPS, in the same run, for the ratio.
      const std::string mumps = std::string("Mumps/") + problem + "/" + std::string(to_string(method));
      benchmark::RegisterBenchmark(mumps.c_str(), [problem, method](benchmark::State& s) {
        solve(s, problem, method, LinearSolver::Mumps);
      })
          ->ArgName("N")
          ->Arg(200)->Arg(800)
          ->Unit(benchmark::kMillisecond)
          ->UseRealTime();
    }
}

void register_all() {
  register_overheads_guesses_refinements();
  register_points();
  register_solves();
}

}  // namespace

int main(int argc, char** argv) {
  register_all();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 2;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
