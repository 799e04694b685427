// Collocation of the double integrator against its closed form: final time, switch, costates.

#include <gtest/gtest.h>
#include <stdlib.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <stdexcept>
#include <string>

#include "mintime/double_integrator.hpp"
#include "mintime/double_integrator_problem.hpp"
#include "mintime/error.hpp"
#include "mintime/ipopt_solver.hpp"
#include "mintime/random.hpp"

namespace mintime {
namespace {

constexpr double pi = std::numbers::pi;

SolveResult solve(const DoubleIntegratorProblemOptions& o, CollocationMethod method, int intervals) {
  const Transcription t(double_integrator_problem(o), MeshOptions{method, intervals, {}});
  return solve_with_ipopt(t);
}

DoubleIntegratorProblemOptions from(double x1, double x2) {
  DoubleIntegratorProblemOptions o;
  o.start = {x1, x2};
  return o;
}

TEST(DoubleIntegratorSolve, TrapezoidalFinalTimeWithinTwoTOverNSquared) {
  // From (π, 0) at |u| ≤ 1 the minimum time is 2√π. The trapezoidal rule cannot represent the
  // jump of u and overestimates tf by about T/N²; twice that is the bound asserted.
  const double exact = 2.0 * std::sqrt(pi);
  const int n = 100;
  const SolveResult r = solve(from(pi, 0.0), CollocationMethod::Trapezoidal, n);
  ASSERT_TRUE(r.converged()) << r.solver_status;
  EXPECT_NEAR(r.final_time, exact, 2.0 * exact / (n * n));
  EXPECT_GT(r.final_time, exact - 1e-8);  // an overestimate, up to the solver tolerance
  const std::vector<double> switches = control_switch_times(r, 0);
  ASSERT_EQ(switches.size(), 1u);
  EXPECT_NEAR(switches[0], std::sqrt(pi), r.final_time / n);  // within one interval
  EXPECT_LT(r.max_violation, 1e-8);
}

TEST(DoubleIntegratorSolve, HermiteSimpsonFinalTimeWithin1e5AtFiftyIntervals) {
  // With N even the switch at tf/2 falls on a node, where the separated Hermite–Simpson form
  // represents the piecewise-quadratic optimum exactly: tf is exact up to the NLP tolerances.
  const double exact = 2.0 * std::sqrt(pi);
  const SolveResult r = solve(from(pi, 0.0), CollocationMethod::HermiteSimpson, 50);
  ASSERT_TRUE(r.converged()) << r.solver_status;
  EXPECT_NEAR(r.final_time, exact, 1e-5);
  const std::vector<double> switches = control_switch_times(r, 0);
  ASSERT_EQ(switches.size(), 1u);
  EXPECT_NEAR(switches[0], std::sqrt(pi), r.final_time / 50);
}

TEST(DoubleIntegratorSolve, CostatesAreConstantAndAffineWithTheKnownValues) {
  // Pontryagin: λ̇1 = 0, λ̇2 = −λ1; H = 1 + λ1x2 + λ2u ≡ 0 with free tf. At t = 0, x2 = 0 and
  // u = −1, so λ2(0) = 1; λ2 vanishes at the switch √π, so λ1 = 1/√π and λ2(t) = 1 − t/√π.
  for (const CollocationMethod method : {CollocationMethod::Trapezoidal, CollocationMethod::HermiteSimpson}) {
    const SolveResult r = solve(from(pi, 0.0), method, 100);
    ASSERT_TRUE(r.converged()) << r.solver_status;
    const double lambda1 = 1.0 / std::sqrt(pi);
    // Discretization error in tf is ~T/N² ≈ 4e-4 (trapezoidal); λ inherits it.
    for (Eigen::Index k = 0; k < r.costates.rows(); ++k) {
      ASSERT_NEAR(r.costates(k, 0), lambda1, 1e-3) << to_string(method) << " interval " << k;
      ASSERT_NEAR(r.costates(k, 1), 1.0 - r.costate_times(k) / std::sqrt(pi), 2e-3)
          << to_string(method) << " interval " << k;
    }
    // λ1 is constant to the solver's precision, not merely close to 1/√π.
    EXPECT_LT(r.costates.col(0).maxCoeff() - r.costates.col(0).minCoeff(), 1e-8);
  }
}

TEST(DoubleIntegratorSolve, RandomStatesAndAsymmetricBoundsMatchTheClosedForm) {
  // Hermite–Simpson on N = 60 from random states: the switch generally falls inside an interval,
  // where the cubic cannot follow the kink; the error is then O(h²) in tf with h = T/60, ≲ 1e-3
  // here. The closed form is T(x0) from lib/. Guesses tf = 1, 3, 9 (the best converged is kept)
  // step around the local infeasibility some starts fall into.
  RandomEngine engine(41);
  for (int n = 0; n < 12; ++n) {
    DoubleIntegratorProblemOptions o;
    o.start = {uniform(engine, -3.0, 3.0), uniform(engine, -2.0, 2.0)};
    o.bounds = {-uniform(engine, 0.5, 2.0), uniform(engine, 0.5, 2.0)};
    const double exact = time_to_go(Eigen::Vector2d(o.start), o.bounds);
    const Transcription t(double_integrator_problem(o), MeshOptions{CollocationMethod::HermiteSimpson, 60, {}});
    const MultiStartResult m = solve_multistart(t, {1.0, 3.0, 9.0});
    const SolveResult& r = m.result();
    ASSERT_TRUE(r.converged()) << r.solver_status << " from " << o.start.transpose();
    // Not one-sided: midpoint states are free, so the discrete problem is no restriction of the
    // continuous one and may come out slightly below T.
    EXPECT_NEAR(r.final_time, exact, 1e-3) << o.start.transpose();
  }
}

TEST(DoubleIntegratorSolve, TooShortAFinalTimeIsInfeasibleNotAnOptimum) {
  DoubleIntegratorProblemOptions o = from(pi, 0.0);
  o.final_time_max = 2.0;  // the minimum is 3.545
  const SolveResult r = solve(o, CollocationMethod::Trapezoidal, 50);
  EXPECT_FALSE(r.converged());
  EXPECT_EQ(r.status, SolveStatus::Infeasible) << r.solver_status;
  EXPECT_EQ(r.solver_status, "Infeasible_Problem_Detected");
  // The default start made every attempt it has, in order, and the scalars sum them.
  ASSERT_EQ(r.attempts.size(), 3u);
  EXPECT_EQ(r.attempts[0].kind, AttemptKind::Direct);
  EXPECT_EQ(r.attempts[1].kind, AttemptKind::DirectMonotone);
  EXPECT_EQ(r.attempts[2].kind, AttemptKind::FeasibleFirst);
  EXPECT_EQ(r.attempts[0].solver_status, r.direct_attempt_status);
  EXPECT_EQ(r.attempts[2].solver_status, r.solver_status);
  int iterations = 0;
  for (const SolveAttempt& a : r.attempts) {
    EXPECT_FALSE(a.mumps);
    iterations += a.iterations;
  }
  EXPECT_EQ(iterations, r.iterations);
}

TEST(DoubleIntegratorSolve, NonUniformMeshAndSuppliedGuess) {
  // A mesh with a node at the switch time (fractions 0.3, 0.2, 0.5 scaled to 50 intervals puts
  // none there) still converges; a supplied trajectory guess converges to the same tf.
  const Problem p = double_integrator_problem(from(pi, 0.0));
  std::vector<double> fractions;
  for (int k = 0; k < 50; ++k) fractions.push_back(k < 25 ? 0.6 / 25 : 0.4 / 25);
  const Transcription t(p, MeshOptions{CollocationMethod::HermiteSimpson, 50, fractions});
  const SolveResult a = solve_with_ipopt(t);
  ASSERT_TRUE(a.converged()) << a.solver_status;
  EXPECT_NEAR(a.final_time, 2.0 * std::sqrt(pi), 2e-3);
  TrajectoryGuess g{3.0, Eigen::VectorXd::LinSpaced(3, 0.0, 3.0), Eigen::MatrixXd(3, 2), Eigen::MatrixXd(3, 1)};
  g.states << pi, 0.0, pi / 2, -1.0, 0.0, 0.0;
  g.controls << -1.0, 0.0, 1.0;
  const SolveResult b = solve_with_ipopt(t, IpoptOptions{}, g);  // one call: guess_from inside
  ASSERT_TRUE(b.converged()) << b.solver_status;
  EXPECT_NEAR(b.final_time, a.final_time, 1e-7);
  EXPECT_EQ(b.final_time,
            solve_with_ipopt(t, IpoptOptions{}, t.guess_from(g)).final_time);  // the same NLP, bit for bit
  // A multi-start from trajectories: each start is one, the best converged one is kept, and a
  // malformed one is refused by its index before any solve.
  TrajectoryGuess slow = g;
  slow.final_time = 6.0;
  slow.times *= 2.0;
  const std::vector<TrajectoryGuess> guesses{slow, g};
  const MultiStartResult m = solve_multistart(t, guesses);
  ASSERT_EQ(m.attempts.size(), 2u);
  EXPECT_EQ(m.final_time_guesses, (std::vector<double>{6.0, 3.0}));
  ASSERT_GE(m.best, 0);
  EXPECT_NEAR(m.result().final_time, a.final_time, 1e-7);
  TrajectoryGuess broken = g;
  broken.times.resize(1);
  try {
    (void)solve_multistart(t, std::vector<TrajectoryGuess>{g, broken});
    ADD_FAILURE() << "a one-point trajectory was accepted";
  } catch (const InvalidInput& e) {
    EXPECT_EQ(e.field(), "trajectories[1].guess.times.size()");
  }
}

}  // namespace
}  // namespace mintime

namespace mintime {
namespace {

TEST(MultiStart, TheFirstOfAttemptsEqualToRoundingIsKept) {
  // Objectives within multistart_tie (1e-13) relative are one optimum: the earlier attempt keeps
  // it; a later one lower by more replaces it; unconverged attempts never count, however low.
  const auto attempt = [](double objective, SolveStatus status = SolveStatus::Converged) {
    SolveResult r;
    r.objective = objective;
    r.status = status;
    return r;
  };
  const double t = 3.5471253487486476;
  EXPECT_EQ(kept_attempt({}), -1);
  EXPECT_EQ(kept_attempt({attempt(1.0, SolveStatus::Failed)}), -1);
  EXPECT_EQ(kept_attempt({attempt(t), attempt(std::nextafter(t, 0.0))}), 0);  // an ulp lower: a tie
  EXPECT_EQ(kept_attempt({attempt(t), attempt(t * (1.0 - 0.5e-13))}), 0);
  EXPECT_EQ(kept_attempt({attempt(t), attempt(t * (1.0 - 1e-11))}), 1);  // the acceleration arm's closest pair
  EXPECT_EQ(kept_attempt({attempt(t + 1.0), attempt(0.5, SolveStatus::Acceptable), attempt(t)}), 2);
  EXPECT_EQ(kept_attempt({attempt(0.5, SolveStatus::IterationLimit), attempt(t)}), 1);
  // Near zero the tie is absolute, 1e-13.
  EXPECT_EQ(kept_attempt({attempt(0.0), attempt(-0.5e-13)}), 0);
  EXPECT_EQ(kept_attempt({attempt(0.0), attempt(-2e-13)}), 1);
}

TEST(DoubleIntegratorSolve, LinearDynamicsCanTakeACappedMehrotraAttemptFirst) {
  // The double integrator is flagged linear, so with mehrotra_iterations > 0 the default start
  // tries Mehrotra's predictor–corrector first: 7 iterations from (π, 0) at N = 100 and 200 (both
  // methods), against 10 or 11 without it (adaptive mu, probing oracle); the optimum is the same
  // to the NLP tolerance.
  DoubleIntegratorProblemOptions o;
  o.start = {std::numbers::pi, 0.0};
  const Problem p = double_integrator_problem(o);
  EXPECT_TRUE(p.linear_dynamics);
  for (const CollocationMethod method : {CollocationMethod::Trapezoidal, CollocationMethod::HermiteSimpson})
    for (const int n : {100, 200}) {
      const Transcription t(p, MeshOptions{method, n, {}});
      IpoptOptions mehrotra;
      mehrotra.start.mehrotra_iterations = 15;
      const SolveResult with = solve_with_ipopt(t, mehrotra);
      const SolveResult without = solve_with_ipopt(t);
      ASSERT_TRUE(with.converged() && without.converged()) << with.solver_status << " " << without.solver_status;
      EXPECT_LE(with.iterations, 10) << to_string(method) << " N = " << n;
      ASSERT_EQ(with.attempts.size(), 1u);  // Mehrotra's converged: nothing else was tried
      EXPECT_EQ(with.attempts[0].kind, AttemptKind::Mehrotra);
      EXPECT_GT(without.iterations, with.iterations) << to_string(method) << " N = " << n;
      EXPECT_NEAR(with.final_time, without.final_time, 1e-8);
    }
}

TEST(DoubleIntegratorSolve, AutomaticMuOracleIsProbingForLinearDynamics) {
  // Automatic picks the probing oracle for problems flagged linear_dynamics: the same iterates as
  // asking for Probing, and fewer iterations than Ipopt's default quality function (from (π, 0):
  // 11 against 17 trapezoidal, 11 against 27 Hermite–Simpson at N = 200), to the same optimum.
  DoubleIntegratorProblemOptions o;
  o.start = {std::numbers::pi, 0.0};
  for (const CollocationMethod method : {CollocationMethod::Trapezoidal, CollocationMethod::HermiteSimpson}) {
    const Transcription t(double_integrator_problem(o), MeshOptions{method, 200, {}});
    IpoptOptions probing, quality;
    probing.mu_oracle = MuOracle::Probing;
    quality.mu_oracle = MuOracle::QualityFunction;
    const SolveResult automatic = solve_with_ipopt(t);
    const SolveResult p = solve_with_ipopt(t, probing);
    const SolveResult q = solve_with_ipopt(t, quality);
    ASSERT_TRUE(automatic.converged() && p.converged() && q.converged()) << to_string(method);
    EXPECT_EQ(automatic.iterations, p.iterations) << to_string(method);
    EXPECT_EQ(automatic.final_time, p.final_time) << to_string(method);
    EXPECT_LT(p.iterations, q.iterations) << to_string(method);
    EXPECT_NEAR(p.final_time, q.final_time, 1e-8) << to_string(method);
  }
}

// A file in a fresh temporary folder, removed with it.
struct TemporaryFolder {
  std::filesystem::path path;
  TemporaryFolder() {
    std::string name = (std::filesystem::temp_directory_path() / "mintime-ipopt-XXXXXX").string();
    if (mkdtemp(name.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
    path = name;
  }
  ~TemporaryFolder() { std::filesystem::remove_all(path); }
};

TEST(DoubleIntegratorSolve, AnOptionsFileIsReadAndItsValuesWin) {
  // max_iter 0 in the file overrides IpoptOptions::max_iterations: the solve stops at the guess.
  const TemporaryFolder folder;
  const std::filesystem::path file = folder.path / "options.txt";
  std::ofstream(file) << "max_iter 0\n";
  IpoptOptions o;
  o.start.strategy = StartStrategy::Direct;
  o.options_file = file.string();
  const Transcription t(double_integrator_problem(from(pi, 0.0)), MeshOptions{CollocationMethod::Trapezoidal, 20, {}});
  const SolveResult r = solve_with_ipopt(t, o);
  EXPECT_FALSE(r.converged());
  EXPECT_EQ(r.iterations, 0);
  o.options_file = (folder.path / "missing.txt").string();
  try {
    solve_with_ipopt(t, o);
    FAIL() << "a missing options file was accepted";
  } catch (const InvalidInput& e) {
    EXPECT_EQ(e.field(), "options_file") << e.what();
  }
}

TEST(DoubleIntegratorSolve, AnIpoptOptInTheWorkingFolderIsIgnored) {
  // Ipopt's own default reads ./ipopt.opt; a solve must not depend on the folder it runs in.
  const TemporaryFolder folder;
  std::ofstream(folder.path / "ipopt.opt") << "max_iter 0\n";
  const std::filesystem::path before = std::filesystem::current_path();
  std::filesystem::current_path(folder.path);
  const SolveResult r = solve(from(pi, 0.0), CollocationMethod::Trapezoidal, 20);
  std::filesystem::current_path(before);
  EXPECT_TRUE(r.converged()) << r.solver_status;
}

TEST(DoubleIntegratorSolve, LighterIterativeRefinementKeepsTheIteratesAndTheOptimum) {
  // IpoptOptions refines a KKT solve only while its residual ratio exceeds 1e-6 (Ipopt: at least
  // once, and down to 1e-10). The linear solver's first solve of these systems is far better than
  // 1e-6, so the iterates and the optimum must be those of Ipopt's defaults, to the NLP tolerance.
  IpoptOptions ipopt_defaults;
  ipopt_defaults.min_refinement_steps = 1;
  ipopt_defaults.residual_ratio_max = 1e-10;
  for (const CollocationMethod method : {CollocationMethod::Trapezoidal, CollocationMethod::HermiteSimpson}) {
    const Transcription t(double_integrator_problem(from(pi, 0.0)), MeshOptions{method, 100, {}});
    const SolveResult ours = solve_with_ipopt(t);
    const SolveResult theirs = solve_with_ipopt(t, ipopt_defaults);
    ASSERT_TRUE(ours.converged() && theirs.converged()) << to_string(method);
    EXPECT_EQ(ours.iterations, theirs.iterations) << to_string(method);
    EXPECT_NEAR(ours.final_time, theirs.final_time, 1e-10) << to_string(method);
  }
}

TEST(DoubleIntegratorSolve, EveryIpoptOptionOutOfRangeIsRefusedByItsName) {
  const Transcription t(double_integrator_problem(from(pi, 0.0)), MeshOptions{CollocationMethod::Trapezoidal, 10, {}});
  const auto expect_refused = [&](const char* field, auto&& spoil) {
    IpoptOptions bad;
    spoil(bad);
    try {
      solve_with_ipopt(t, bad);
      ADD_FAILURE() << field << ": accepted";
    } catch (const InvalidInput& e) {
      EXPECT_EQ(e.field(), field) << e.what();
    }
  };
  expect_refused("residual_ratio_max", [](IpoptOptions& o) { o.residual_ratio_max = 1.5; });
  expect_refused("min_refinement_steps", [](IpoptOptions& o) { o.min_refinement_steps = -1; });
  expect_refused("tolerance", [](IpoptOptions& o) { o.tolerance = std::nan(""); });
  expect_refused("max_iterations", [](IpoptOptions& o) { o.max_iterations = -1; });
  expect_refused("max_wall_seconds", [](IpoptOptions& o) { o.max_wall_seconds = -1.0; });
  expect_refused("max_wall_seconds", [](IpoptOptions& o) { o.max_wall_seconds = INFINITY; });
  expect_refused("print_level", [](IpoptOptions& o) { o.print_level = 13; });
  expect_refused("linear.pivot_tolerance_max", [](IpoptOptions& o) { o.linear.pivot_tolerance_max = 1e-9; });
  expect_refused("bound_relax_factor", [](IpoptOptions& o) { o.bound_relax_factor = 1.0; });
  expect_refused("start.final_time_growth", [](IpoptOptions& o) { o.start.final_time_growth = 1.0; });
  // A multi-start checks its guesses against the problem's final-time bounds (default [0, 100]).
  try {
    solve_multistart(t, {1.0, 200.0});
    ADD_FAILURE() << "a guess above final_time_max was accepted";
  } catch (const InvalidInput& e) {
    EXPECT_EQ(e.field(), "final_time_guesses[1]") << e.what();
  }
}

}  // namespace
}  // namespace mintime
